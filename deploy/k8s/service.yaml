# One address for every replica; only ready ones (readinessProbe on /readyz) get traffic.
apiVersion: v1
kind: Service
metadata:
  name: rollres
  labels: {app: rollres}
spec:
  selector: {app: rollres}
  ports:
    - {name: http, port: 8080, targetPort: http}
