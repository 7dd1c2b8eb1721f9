# A Dask scheduler and workers for partsynth-dask on Kubernetes (docs/SCALE.md "On Kubernetes").
# IMAGE: an image with Debian 12's python3-distributed and the partsynth module of the client's
# version (tools/install-deps.sh all; make build; cmake --install build --prefix /usr/local).
# Workers run one thread each (each task is single-threaded); scale the worker Deployment to the
# cores you have:  kubectl scale deployment partsynth-dask-worker --replicas N
apiVersion: apps/v1
kind: Deployment
metadata:
  name: partsynth-dask-scheduler
spec:
  replicas: 1
  selector:
    matchLabels: {app: partsynth-dask-scheduler}
  template:
    metadata:
      labels: {app: partsynth-dask-scheduler}
    spec:
      containers:
        - name: scheduler
          image: IMAGE
          command: ["dask", "scheduler", "--port", "8786", "--no-dashboard"]
          ports:
            - containerPort: 8786
          resources:
            requests: {cpu: "1", memory: 2Gi}
---
apiVersion: v1
kind: Service
metadata:
  name: partsynth-dask-scheduler
spec:
  selector: {app: partsynth-dask-scheduler}
  ports:
    - port: 8786
      targetPort: 8786
---
apiVersion: apps/v1
kind: Deployment
metadata:
  name: partsynth-dask-worker
spec:
  replicas: 4
  selector:
    matchLabels: {app: partsynth-dask-worker}
  template:
    metadata:
      labels: {app: partsynth-dask-worker}
    spec:
      containers:
        - name: worker
          image: IMAGE
          command: ["dask", "worker", "tcp://partsynth-dask-scheduler:8786", "--nthreads", "1",
                    "--memory-limit", "2GB", "--no-dashboard"]
          resources:
            requests: {cpu: "1", memory: 2Gi}
            limits: {memory: 2Gi}
