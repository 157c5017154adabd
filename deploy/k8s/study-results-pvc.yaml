# The shared volume of a sharded study: every shard writes its
# experiment.shard-I-of-N.json here, the merge step reads them all and writes the
# study's experiment.json and CSV files. ReadWriteMany: the shards run on any node.
apiVersion: v1
kind: PersistentVolumeClaim
metadata:
  name: microdex-study-results
spec:
  accessModes: [ReadWriteMany]
  resources: {requests: {storage: 1Gi}}
