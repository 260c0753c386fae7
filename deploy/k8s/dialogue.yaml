# ttr dialogue service: stateless, scaled by the HorizontalPodAutoscaler below. The
# headless Service gives the session service one DNS record per ready pod; its
# round_robin channels spread calls over all of them (docs/operations.md).
apiVersion: apps/v1
kind: Deployment
metadata:
  name: dialogue
  labels: {app.kubernetes.io/name: dialogue, app.kubernetes.io/part-of: ttr}
spec:
  replicas: 2
  selector:
    matchLabels: {app.kubernetes.io/name: dialogue}
  template:
    metadata:
      labels: {app.kubernetes.io/name: dialogue, app.kubernetes.io/part-of: ttr}
      annotations:
        prometheus.io/scrape: "true"
        prometheus.io/port: "9464"
        prometheus.io/path: /metrics
    spec:
      terminationGracePeriodSeconds: 20
      securityContext: {runAsNonRoot: true, runAsUser: 10001}
      containers:
        - name: dialogue
          image: ttr
          env:
            - {name: TTR_SERVER, value: dialogue}
          envFrom:
            - configMapRef: {name: ttr-common}
          ports:
            - {name: grpc, containerPort: 50051}
            - {name: metrics, containerPort: 9464}
          readinessProbe:
            grpc: {port: 50051, service: ttr.v1.DialogueService}
            periodSeconds: 5
            failureThreshold: 2
          livenessProbe:
            grpc: {port: 50051}
            initialDelaySeconds: 10
            periodSeconds: 10
            failureThreshold: 3
          startupProbe:
            grpc: {port: 50051}
            periodSeconds: 2
            failureThreshold: 60
          resources:
            requests: {cpu: 100m, memory: 64Mi}
            limits: {cpu: 500m, memory: 128Mi}
---
apiVersion: v1
kind: Service
metadata:
  name: dialogue
  labels: {app.kubernetes.io/name: dialogue, app.kubernetes.io/part-of: ttr}
spec:
  clusterIP: None  # Headless: DNS returns every ready pod for client-side round_robin.
  selector: {app.kubernetes.io/name: dialogue}
  ports:
    - {name: grpc, port: 50051, targetPort: grpc}
---
apiVersion: autoscaling/v2
kind: HorizontalPodAutoscaler
metadata:
  name: dialogue
  labels: {app.kubernetes.io/name: dialogue, app.kubernetes.io/part-of: ttr}
spec:
  scaleTargetRef: {apiVersion: apps/v1, kind: Deployment, name: dialogue}
  minReplicas: 2
  maxReplicas: 6
  metrics:
    - type: Resource
      resource:
        name: cpu
        target: {type: Utilization, averageUtilization: 70}
  behavior:
    scaleDown:
      stabilizationWindowSeconds: 300
