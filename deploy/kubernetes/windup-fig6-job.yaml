# Fig. 6 with 100 runs per line as a Kubernetes Indexed Job: 64 pods, pod k = shard k of 64
# (JOB_COMPLETION_INDEX = k, N from WINDUP_SHARDS, which must equal completions). Each pod: one core,
# 1 GiB (one worker thread; measured peak resident memory below 300 MB, docs/cluster.md). The shards
# go to one ReadWriteMany volume (windup-pvc.yaml); windup-merge-job.yaml puts them together.
#   docker build -t REGISTRY/windup:0.1.0 . && docker push REGISTRY/windup:0.1.0   # then edit image: below
#   kubectl apply -f deploy/kubernetes/windup-pvc.yaml -f deploy/kubernetes/windup-fig6-job.yaml
#   kubectl wait --for=condition=complete --timeout=4h job/windup-fig6
# A pod that failed is retried by the Job itself (backoffLimitPerIndex); the merge lists any still missing.
apiVersion: batch/v1
kind: Job
metadata:
  name: windup-fig6
spec:
  completionMode: Indexed
  completions: 64
  parallelism: 64
  backoffLimitPerIndex: 2
  maxFailedIndexes: 64
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: windup
          image: REGISTRY/windup:0.1.0
          args: [experiment, fig6, --runs, "100", --workers, "1", --out, /shards/fig6]
          env:
            - name: WINDUP_SHARDS
              value: "64"
          resources:
            requests: { cpu: "1", memory: 1Gi }
            limits: { cpu: "1", memory: 1Gi }
          volumeMounts:
            - { name: shards, mountPath: /shards }
      volumes:
        - name: shards
          persistentVolumeClaim: { claimName: windup-shards }
