# Sharded map precomputation into the shared Redis map store: an Indexed Job whose pod
# k computes the jobs j of the list with j mod 4 == k. The list is the ConfigMap below
# (deploy/precompute.example.json); the replicas serving requests use the same Redis.
apiVersion: v1
kind: ConfigMap
metadata:
  name: microdex-precompute
data:
  precompute.json: |
    [
      {"object": "builtin:arbitrary"},
      {"object": "builtin:polygon"},
      {"object": "builtin:arbitrary", "config": {"pull_off_uN": 0}},
      {"object": "builtin:polygon", "config": {"pull_off_uN": 0}},
      {"object": "builtin:polygon", "config": {"step_um": 2}}
    ]
---
apiVersion: batch/v1
kind: Job
metadata:
  name: microdex-precompute
spec:
  completionMode: Indexed
  completions: 4
  parallelism: 4
  template:
    spec:
      restartPolicy: OnFailure
      securityContext:
        runAsNonRoot: true
        runAsUser: 10001
      containers:
        - name: precompute
          image: microdex-server:latest
          imagePullPolicy: IfNotPresent
          args: ["--precompute", "/etc/microdex/precompute.json",
                 "--shard", "$(JOB_COMPLETION_INDEX)/4",
                 "--redis", "microdex-redis:6379",
                 "--redis-password-file", "/etc/microdex/redis/password",
                 "--cache-dir", "/tmp/microdex"]
          resources:
            requests: {cpu: "1", memory: 384Mi}
            limits: {cpu: "1", memory: 1536Mi}
          securityContext:
            allowPrivilegeEscalation: false
            readOnlyRootFilesystem: true
            capabilities: {drop: [ALL]}
          volumeMounts:
            - {name: list, mountPath: /etc/microdex}
            - {name: redis-password, mountPath: /etc/microdex/redis}
            - {name: tmp, mountPath: /tmp}
      volumes:
        - name: list
          configMap: {name: microdex-precompute}
        - name: redis-password
          secret: {secretName: microdex-redis, items: [{key: password, path: password}]}
        - name: tmp
          emptyDir: {}
