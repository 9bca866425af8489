# Three stateless rollres replicas on one PostgreSQL, behind HAProxy (Debian's package).
# From the repository root:
#   docker compose -f deploy/compose.yaml up -d --build --wait
#   curl -s localhost:8080/readyz
# Any replica accepts, runs, cancels and serves any job; HAProxy sends requests only to
# replicas whose /readyz is 200 (not draining, store reachable). The password below is for
# this local setup only: deploy/k8s takes the store URI from a Secret.
name: rollres

x-replica: &replica
  build: {context: .., dockerfile: Dockerfile}
  image: rollres:latest
  restart: unless-stopped
  depends_on:
    postgres: {condition: service_healthy}
  environment: &replica-env
    ROLLRES_STORE: postgresql://rollres:rollres@postgres:5432/rollres
    ROLLRES_HOST: 0.0.0.0
    ROLLRES_PORT: "8080"
    ROLLRES_DRAIN_TIMEOUT_S: "30"
  # The image has no curl: bash's /dev/tcp asks /readyz.
  healthcheck:
    test: ["CMD", "bash", "-c", "exec 3<>/dev/tcp/127.0.0.1/8080 && printf 'GET /readyz HTTP/1.0\\r\\n\\r\\n' >&3 && head -n 1 <&3 | grep -q ' 200 '"]
    interval: 5s
    timeout: 3s
    retries: 3
    start_period: 10s
  stop_grace_period: 40s   # past --drain-timeout-s: SIGTERM drains, checkpoints and exits 0

services:
  postgres:
    image: postgres:15-bookworm
    environment:
      POSTGRES_USER: rollres
      POSTGRES_PASSWORD: rollres
      POSTGRES_DB: rollres
    volumes: [pgdata:/var/lib/postgresql/data]
    healthcheck:
      test: ["CMD-SHELL", "pg_isready -U rollres -d rollres"]
      interval: 2s
      timeout: 3s
      retries: 30

  rollres-1:
    <<: *replica
    environment: {<<: *replica-env, ROLLRES_REPLICA_ID: rollres-1}
  rollres-2:
    <<: *replica
    environment: {<<: *replica-env, ROLLRES_REPLICA_ID: rollres-2}
  rollres-3:
    <<: *replica
    environment: {<<: *replica-env, ROLLRES_REPLICA_ID: rollres-3}

  haproxy:
    build:
      context: .
      dockerfile_inline: |
        FROM debian:bookworm-slim
        RUN apt-get update && apt-get install -y --no-install-recommends haproxy && rm -rf /var/lib/apt/lists/*
        COPY haproxy.cfg /etc/haproxy/haproxy.cfg
        CMD ["haproxy", "-W", "-db", "-f", "/etc/haproxy/haproxy.cfg"]
    environment:
      LISTEN: ":8080"
      REPLICA_1: rollres-1:8080
      REPLICA_2: rollres-2:8080
      REPLICA_3: rollres-3:8080
    ports: ["8080:8080"]
    depends_on: [rollres-1, rollres-2, rollres-3]
    healthcheck:
      test: ["CMD", "bash", "-c", "exec 3<>/dev/tcp/127.0.0.1/8080"]
      interval: 5s
      timeout: 3s
      retries: 3

volumes:
  pgdata:
