# Scales the replicas on the busy workers that each server exports
# (microdex_workers_busy, a gauge on its metrics port): 2 workers a pod, so 1.5 on
# average is 75 % busy. A Pods metric: it needs a custom-metrics adapter (e.g.
# prometheus-adapter) that serves microdex_workers_busy from the scraped series.
apiVersion: autoscaling/v2
kind: HorizontalPodAutoscaler
metadata:
  name: microdex-server
spec:
  scaleTargetRef: {apiVersion: apps/v1, kind: Deployment, name: microdex-server}
  minReplicas: 2
  maxReplicas: 8
  metrics:
    - type: Pods
      pods:
        metric: {name: microdex_workers_busy}
        target: {type: AverageValue, averageValue: 1500m}
  behavior:
    scaleDown:
      stabilizationWindowSeconds: 300
