# rollres service image: Debian 12, two stages.
#   docker build -t rollres .
#   docker run --rm -p 8080:8080 -v rollres-data:/data rollres
# The build stage installs only what building the rollres target needs
# (scripts/install-deps.sh --build: no test, benchmark or browser packages) and builds only
# that target; the runtime stage has only the runtime libraries (scripts/install-deps.sh
# --runtime), a non-root numeric user (10001), and a HEALTHCHECK on /livez through `rollres health`.
# Layers go from the least to the most often changed; docs/, tests/, bench/ and README.md are
# not copied (.dockerignore), so editing them rebuilds nothing.
# Checked without a Docker engine by tests/support/dockerfile_check.py (ctest dockerfile_check).

FROM debian:bookworm-slim AS build
WORKDIR /src
COPY scripts/install-deps.sh scripts/install-deps.sh
RUN scripts/install-deps.sh --build && rm -rf /var/lib/apt/lists/*
# The page's JS dependencies (uPlot), cached until the lock file changes.
COPY ui/package.json ui/package-lock.json ui/
RUN npm ci --prefix ui --no-audit --no-fund --ignore-scripts
COPY CMakeLists.txt CMakePresets.json ./
COPY cmake/ cmake/
COPY core/ core/
COPY import/ import/
COPY api/ api/
COPY examples/ examples/
COPY openapi.yaml ./
COPY ui/ ui/
COPY server/ server/
RUN cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DROLLRES_TESTS=OFF -DROLLRES_BENCH=OFF \
      -DROLLRES_UI_NODE_MODULES=/src/ui/node_modules \
 && cmake --build build --target rollres \
 && cmake --install build --prefix /opt/rollres --strip

FROM debian:bookworm-slim AS runtime
COPY scripts/install-deps.sh /tmp/install-deps.sh
# A numeric USER, so that Kubernetes' runAsNonRoot can verify it (a name it cannot).
RUN /tmp/install-deps.sh --runtime && rm -rf /var/lib/apt/lists/* /tmp/install-deps.sh \
 && groupadd --system --gid 10001 rollres \
 && useradd --system --uid 10001 --gid 10001 --home-dir /data --shell /usr/sbin/nologin rollres \
 && mkdir -p /data && chown 10001:10001 /data
COPY --from=build /opt/rollres/ /usr/local/
USER 10001:10001
WORKDIR /data
# The job store (SQLite, WAL) lives in the volume; jobs resume after a restart.
ENV ROLLRES_DATA_DIR=/data ROLLRES_PORT=8080
VOLUME ["/data"]
EXPOSE 8080
HEALTHCHECK --interval=30s --timeout=5s --start-period=10s --retries=3 CMD ["rollres", "health", "--timeout-s", "4"]
# SIGTERM drains: stop accepting, let running shards finish (up to 5 s) or checkpoint, exit 0.
STOPSIGNAL SIGTERM
ENTRYPOINT ["rollres"]
CMD ["serve", "--host", "0.0.0.0"]
