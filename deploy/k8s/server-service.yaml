# The gRPC port of the replicas (TLS, tokens). gRPC keeps one HTTP/2 connection, so a
# ClusterIP Service balances connections, not calls: clients that want calls spread
# use a headless Service (clusterIP: None) with `dns:///` and round_robin, or a proxy.
apiVersion: v1
kind: Service
metadata:
  name: microdex-server
  labels: {app: microdex-server}
spec:
  selector: {app: microdex-server}
  ports:
    - {name: grpc, port: 50051, targetPort: grpc}
