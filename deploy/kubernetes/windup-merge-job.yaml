# After windup-fig6 completed: merge its 64 shards into /shards/result (fig6.csv, fig6.svg, fig6.json;
# the summary is the pod's log: kubectl logs job/windup-merge). One core, 2 GiB (a merge reads all shards).
apiVersion: batch/v1
kind: Job
metadata:
  name: windup-merge
spec:
  backoffLimit: 0
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: merge
          image: REGISTRY/windup:0.1.0
          args: [merge, /shards/fig6, --out, /shards/result]
          resources:
            requests: { cpu: "1", memory: 2Gi }
            limits: { cpu: "1", memory: 2Gi }
          volumeMounts:
            - { name: shards, mountPath: /shards }
      volumes:
        - name: shards
          persistentVolumeClaim: { claimName: windup-shards }
