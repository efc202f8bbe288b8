# Scores a season on Kubernetes: an Indexed Job whose pod k (JOB_COMPLETION_INDEX, 0-based) runs
# shard k+1 of N. The season and the outputs live on a shared volume (ReadWriteMany).
#   kubectl apply -f examples/cluster/score-season-k8s.yaml
#   kubectl wait --for=condition=complete job/score-season --timeout=24h
#   kubectl run merge --rm -i --image=optiline:latest ... -- \
#     optiline batch merge /data/out/shard-*-of-8 -o /data/out/season   (or any pod on the volume)
# N must equal `completions`; a pod that is retried skips the flights it already scored.
apiVersion: batch/v1
kind: Job
metadata:
  name: score-season
spec:
  completionMode: Indexed
  completions: 8
  parallelism: 8
  backoffLimit: 16
  template:
    spec:
      restartPolicy: OnFailure
      containers:
        - name: optiline
          image: optiline:latest
          env:
            - name: SHARDS
              value: "8"
          command: ["/bin/sh", "-c"]
          args:
            - |
              i=$((JOB_COMPLETION_INDEX + 1))
              optiline batch xc /data/season -o /data/out/shard-$i-of-$SHARDS \
                --shard $i/$SHARDS --jobs 2
              rc=$?
              # 1: some flights failed (rows with their errors); the shard itself is done.
              [ $rc -le 1 ]
          resources:
            requests:
              cpu: "2"
              memory: 1Gi
          volumeMounts:
            - name: data
              mountPath: /data
      volumes:
        - name: data
          persistentVolumeClaim:
            claimName: league-data
