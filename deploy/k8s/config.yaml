# Environment shared by every ttr server (each flag --foo_bar is TTR_FOO_BAR).
apiVersion: v1
kind: ConfigMap
metadata:
  name: ttr-common
  labels: {app.kubernetes.io/part-of: ttr}
data:
  TTR_ADDRESS: "0.0.0.0:50051"
  TTR_METRICS_ADDRESS: "0.0.0.0:9464"
  TTR_LOG_JSON: "true"
  TTR_LOG_LEVEL: "info"
  TTR_SHUTDOWN_DEADLINE: "10s"
  TTR_CAPTIONING_MODELS_DIR: "/opt/ttr/models"
  TTR_LANGUAGE_MODELS_DIR: "/opt/ttr/models"
  TTR_SESSION_MAP: "/opt/ttr/data/maps/home.json"
