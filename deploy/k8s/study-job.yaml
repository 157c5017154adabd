# A sharded Monte-Carlo study (the paper's: both scenario objects, 4 amplitudes x 50
# trials x 2 conditions): an Indexed Job whose pod k runs part k of 4 in-process
# (`microdex experiment --shard k/4`) and writes /results/experiment.shard-k-of-4.json
# on the shared volume (study-results-pvc.yaml). Results depend only on the flags, so
# the merge (study-merge-job.yaml, started once this Job is complete) gives the same
# study as one unsharded run.
apiVersion: batch/v1
kind: Job
metadata:
  name: microdex-study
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
        fsGroup: 10001
      containers:
        - name: shard
          image: microdex-server:latest
          imagePullPolicy: IfNotPresent
          command: ["microdex", "experiment",
                    "--object", "builtin:arbitrary,builtin:polygon",
                    "--rotations", "45,90,135,180", "--trials", "50", "--seed", "1",
                    "--threads", "2", "--shard", "$(JOB_COMPLETION_INDEX)/4",
                    "--out", "/results", "--no-images"]
          # deploy/README.md "Resources": one shard of this study took 9 CPU seconds and
          # 276 MiB resident at its peak.
          resources:
            requests: {cpu: "1", memory: 320Mi}
            limits: {cpu: "2", memory: 1Gi}
          securityContext:
            allowPrivilegeEscalation: false
            readOnlyRootFilesystem: true
            capabilities: {drop: [ALL]}
          volumeMounts:
            - {name: results, mountPath: /results}
      volumes:
        - name: results
          persistentVolumeClaim: {claimName: microdex-study-results}
