# The planning server: replicas that share their maps through Redis
# (redis-statefulset.yaml). Secrets (deploy/README.md makes them from
# make-test-certs.sh's files): microdex-tls (tls.crt, tls.key), microdex-tokens
# (tokens), microdex-redis (password, redis.conf). Probes run `microdex-server
# --health-check` inside the container against the plaintext health-only port on
# loopback, so the kubelet needs neither the CA nor a token. Requests and limits: the
# figures measured in deploy/README.md ("Resources").
apiVersion: apps/v1
kind: Deployment
metadata:
  name: microdex-server
  labels: {app: microdex-server}
spec:
  replicas: 2
  selector:
    matchLabels: {app: microdex-server}
  template:
    metadata:
      labels: {app: microdex-server}
      annotations:
        prometheus.io/scrape: "true"
        prometheus.io/port: "9464"
    spec:
      # SIGTERM drains: health NOT_SERVING, in-flight calls get 5 s, then exit.
      terminationGracePeriodSeconds: 30
      securityContext:
        runAsNonRoot: true
        runAsUser: 10001
        runAsGroup: 10001
        fsGroup: 10001
      containers:
        - name: server
          image: microdex-server:latest
          imagePullPolicy: IfNotPresent
          args: ["--config", "/etc/microdex/server.json"]
          ports:
            - {name: grpc, containerPort: 50051}
            - {name: metrics, containerPort: 9464}
          startupProbe:
            exec:
              command: ["microdex-server", "--health-check", "127.0.0.1:50052"]
            periodSeconds: 2
            failureThreshold: 60
          readinessProbe:
            exec:
              command: ["microdex-server", "--health-check", "127.0.0.1:50052"]
            periodSeconds: 5
            timeoutSeconds: 3
          livenessProbe:
            exec:
              command: ["microdex-server", "--health-check", "127.0.0.1:50052"]
            periodSeconds: 10
            timeoutSeconds: 3
            failureThreshold: 3
          resources:
            # deploy/README.md "Resources": peak 321 MiB resident in a small study, idle
            # 21 MiB; the limit adds the config's 1024 MiB cache budget; 2 workers use at
            # most 2 cores.
            requests: {cpu: 500m, memory: 384Mi}
            limits: {cpu: "2", memory: 1536Mi}
          securityContext:
            allowPrivilegeEscalation: false
            readOnlyRootFilesystem: true
            capabilities: {drop: [ALL]}
          volumeMounts:
            - {name: config, mountPath: /etc/microdex/server.json, subPath: server.json}
            - {name: tls, mountPath: /etc/microdex/tls, readOnly: true}
            - {name: tokens, mountPath: /etc/microdex/tokens, readOnly: true}
            - {name: redis-password, mountPath: /etc/microdex/redis, readOnly: true}
            - {name: cache, mountPath: /var/cache/microdex}
      volumes:
        - name: config
          configMap: {name: microdex-server}
        - name: tls
          secret: {secretName: microdex-tls}
        - name: tokens
          secret: {secretName: microdex-tokens}
        - name: redis-password
          secret: {secretName: microdex-redis, items: [{key: password, path: password}]}
        # The disk store under the shared Redis: problems and temporaries only.
        - name: cache
          emptyDir: {sizeLimit: 2Gi}
