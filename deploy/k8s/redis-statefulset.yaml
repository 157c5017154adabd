# The replicas' shared map store: one Redis with a password (AUTH) and an append-only
# file on its volume. redis.conf comes from the Secret microdex-redis ("requirepass
# ..."), so the password is in no command line.
apiVersion: v1
kind: Service
metadata:
  name: microdex-redis
spec:
  selector: {app: microdex-redis}
  ports:
    - {name: redis, port: 6379}
---
apiVersion: apps/v1
kind: StatefulSet
metadata:
  name: microdex-redis
spec:
  serviceName: microdex-redis
  replicas: 1
  selector:
    matchLabels: {app: microdex-redis}
  template:
    metadata:
      labels: {app: microdex-redis}
    spec:
      securityContext:
        runAsNonRoot: true
        runAsUser: 10001
        fsGroup: 10001
      containers:
        - name: redis
          image: microdex-redis:latest
          imagePullPolicy: IfNotPresent
          args: ["/etc/redis/secret/redis.conf", "--dir", "/data", "--appendonly", "yes",
                 "--maxmemory", "1gb", "--maxmemory-policy", "noeviction"]
          ports:
            - {name: redis, containerPort: 6379}
          readinessProbe:
            tcpSocket: {port: redis}
            periodSeconds: 5
          resources:
            requests: {cpu: 100m, memory: 256Mi}
            limits: {cpu: "1", memory: 1536Mi}
          securityContext:
            allowPrivilegeEscalation: false
            readOnlyRootFilesystem: true
            capabilities: {drop: [ALL]}
          volumeMounts:
            - {name: data, mountPath: /data}
            - {name: config, mountPath: /etc/redis/secret, readOnly: true}
      volumes:
        - name: config
          secret: {secretName: microdex-redis, items: [{key: redis.conf, path: redis.conf}]}
  volumeClaimTemplates:
    - metadata: {name: data}
      spec:
        accessModes: [ReadWriteOnce]
        resources: {requests: {storage: 4Gi}}
