# Stateless rollres replicas sharing the PostgreSQL store named by the rollres-store Secret.
# Scale with `kubectl scale deployment/rollres --replicas=N`; any replica serves any job.
apiVersion: apps/v1
kind: Deployment
metadata:
  name: rollres
  labels: {app: rollres}
spec:
  replicas: 3
  selector:
    matchLabels: {app: rollres}
  strategy:
    type: RollingUpdate
    rollingUpdate: {maxUnavailable: 1, maxSurge: 1}
  template:
    metadata:
      labels: {app: rollres}
    spec:
      # SIGTERM drains within --drain-timeout-s (30 s): let it finish.
      terminationGracePeriodSeconds: 40
      containers:
        - name: rollres
          image: rollres:latest
          args: ["serve", "--host", "0.0.0.0", "--port", "8080"]
          ports:
            - {name: http, containerPort: 8080}
          env:
            - name: ROLLRES_STORE
              valueFrom:
                secretKeyRef: {name: rollres-store, key: uri}
            - name: ROLLRES_REPLICA_ID  # the pod name: /metrics labels and lease owners
              valueFrom:
                fieldRef: {fieldPath: metadata.name}
            - {name: ROLLRES_DRAIN_TIMEOUT_S, value: "30"}
          livenessProbe:
            httpGet: {path: /livez, port: http}
            periodSeconds: 10
            failureThreshold: 3
          readinessProbe:
            # 503 while draining or while the store cannot be reached: no traffic then.
            httpGet: {path: /readyz, port: http}
            periodSeconds: 2
            failureThreshold: 2
          startupProbe:
            httpGet: {path: /livez, port: http}
            periodSeconds: 1
            failureThreshold: 30
          resources:
            requests: {cpu: "1", memory: 512Mi}
            limits: {memory: 2Gi}
          securityContext:
            # The image's USER is numeric (10001:10001, created in the Dockerfile), which the
            # kubelet checks against runAsNonRoot; said here too. On PostgreSQL no file is written.
            runAsNonRoot: true
            runAsUser: 10001
            runAsGroup: 10001
            allowPrivilegeEscalation: false
            readOnlyRootFilesystem: true
