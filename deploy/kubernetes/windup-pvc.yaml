# The shards' folder, shared by every pod of the Job and by the merge (ReadWriteMany: NFS, CephFS, EFS, …).
apiVersion: v1
kind: PersistentVolumeClaim
metadata:
  name: windup-shards
spec:
  accessModes: [ReadWriteMany]
  resources:
    requests: { storage: 1Gi }
