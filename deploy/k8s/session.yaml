# ttr session service: the entry point robots call (Resolve). Its state lives in
# Redis (TTR_SESSION_STORE=redis), so every replica can serve every robot and the
# HorizontalPodAutoscaler may add replicas. It reaches the four stateless tiers
# through their headless Services with client-side round_robin.
apiVersion: apps/v1
kind: Deployment
metadata:
  name: session
  labels: {app.kubernetes.io/name: session, app.kubernetes.io/part-of: ttr}
spec:
  replicas: 2
  selector:
    matchLabels: {app.kubernetes.io/name: session}
  template:
    metadata:
      labels: {app.kubernetes.io/name: session, app.kubernetes.io/part-of: ttr}
      annotations:
        prometheus.io/scrape: "true"
        prometheus.io/port: "9464"
        prometheus.io/path: /metrics
    spec:
      terminationGracePeriodSeconds: 20
      securityContext: {runAsNonRoot: true, runAsUser: 10001}
      containers:
        - name: session
          image: ttr
          env:
            - {name: TTR_SERVER, value: session}
            - {name: TTR_CAPTIONING_ADDRESS, value: "dns:///captioning:50051"}
            - {name: TTR_LANGUAGE_ADDRESS, value: "dns:///language:50051"}
            - {name: TTR_GROUNDING_ADDRESS, value: "dns:///grounding:50051"}
            - {name: TTR_DIALOGUE_ADDRESS, value: "dns:///dialogue:50051"}
            - {name: TTR_SESSION_STORE, value: redis}
            - {name: TTR_SESSION_REDIS_ADDRESS, value: "redis:6379"}
          envFrom:
            - configMapRef: {name: ttr-common}
          ports:
            - {name: grpc, containerPort: 50051}
            - {name: metrics, containerPort: 9464}
          readinessProbe:
            grpc: {port: 50051, service: ttr.v1.SessionService}
            periodSeconds: 5
            failureThreshold: 2
          livenessProbe:
            grpc: {port: 50051}
            initialDelaySeconds: 10
            periodSeconds: 10
            failureThreshold: 3
          resources:
            requests: {cpu: 200m, memory: 128Mi}
            limits: {cpu: "1", memory: 256Mi}
---
# Robots and operators connect here (kube-proxy balances connections; robots
# inside the cluster may also use dns:///session-headless:50051 with round_robin).
apiVersion: v1
kind: Service
metadata:
  name: session
  labels: {app.kubernetes.io/name: session, app.kubernetes.io/part-of: ttr}
spec:
  type: ClusterIP
  selector: {app.kubernetes.io/name: session}
  ports:
    - {name: grpc, port: 50051, targetPort: grpc}
---
apiVersion: v1
kind: Service
metadata:
  name: session-headless
  labels: {app.kubernetes.io/name: session, app.kubernetes.io/part-of: ttr}
spec:
  clusterIP: None
  selector: {app.kubernetes.io/name: session}
  ports:
    - {name: grpc, port: 50051, targetPort: grpc}
---
apiVersion: autoscaling/v2
kind: HorizontalPodAutoscaler
metadata:
  name: session
  labels: {app.kubernetes.io/name: session, app.kubernetes.io/part-of: ttr}
spec:
  scaleTargetRef: {apiVersion: apps/v1, kind: Deployment, name: session}
  minReplicas: 2
  maxReplicas: 10
  metrics:
    - type: Resource
      resource:
        name: cpu
        target: {type: Utilization, averageUtilization: 70}
  behavior:
    scaleDown:
      stabilizationWindowSeconds: 300
