# Sharded map precomputation into the shared Redis map store: a Kubernetes Indexed
# Job whose pod k computes the jobs j of the list with j mod 4 == k. The list comes
# from a ConfigMap; the replicas serving requests use the same --redis.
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
      containers:
        - name: precompute
          image: microdex-server:latest
          args: ["--precompute", "/etc/microdex/precompute.json",
                 "--shard", "$(JOB_COMPLETION_INDEX)/4",
                 "--redis", "microdex-redis:6379",
                 "--redis-password-file", "/etc/microdex/redis/password",
                 "--cache-dir", "/tmp/microdex"]
          volumeMounts:
            - {name: list, mountPath: /etc/microdex}
            - {name: redis-password, mountPath: /etc/microdex/redis}
      volumes:
        - name: list
          configMap: {name: microdex-precompute}
        - name: redis-password
          secret: {secretName: microdex-redis}
