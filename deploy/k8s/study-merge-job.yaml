# The merge step of study-job.yaml: start it once that Job is complete
# (kubectl wait --for=condition=complete job/microdex-study). Reads every shard file
# (all 4 parts exactly once, or it fails naming the missing one) and writes
# /results/experiment.json, trials.csv, results.csv, paired.csv and the cost figures.
apiVersion: batch/v1
kind: Job
metadata:
  name: microdex-study-merge
spec:
  completions: 1
  backoffLimit: 2
  template:
    spec:
      restartPolicy: OnFailure
      securityContext:
        runAsNonRoot: true
        runAsUser: 10001
        fsGroup: 10001
      containers:
        - name: merge
          image: microdex-server:latest
          imagePullPolicy: IfNotPresent
          command: ["microdex", "experiment", "merge", "--out", "/results",
                    "/results/experiment.shard-0-of-4.json",
                    "/results/experiment.shard-1-of-4.json",
                    "/results/experiment.shard-2-of-4.json",
                    "/results/experiment.shard-3-of-4.json"]
          resources:
            requests: {cpu: 100m, memory: 128Mi}
            limits: {cpu: "1", memory: 512Mi}
          securityContext:
            allowPrivilegeEscalation: false
            readOnlyRootFilesystem: true
            capabilities: {drop: [ALL]}
          volumeMounts:
            - {name: results, mountPath: /results}
      volumes:
        - name: results
          persistentVolumeClaim: {claimName: microdex-study-results}
