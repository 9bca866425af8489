# The store URI, with its password. Replace the value (or create the Secret from your own
# tooling: kubectl create secret generic rollres-store --from-literal=uri=postgresql://...).
apiVersion: v1
kind: Secret
metadata:
  name: rollres-store
type: Opaque
stringData:
  uri: postgresql://rollres:CHANGE-ME@postgres.rollres.svc:5432/rollres
