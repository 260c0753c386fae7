# ttr on Kubernetes: kubectl apply -k deploy/k8s
# Five Deployments (gRPC readiness/liveness probes, requests and limits), headless
# Services for the four stateless tiers (the session service's channels use
# client-side round_robin over every pod address), a ClusterIP Service for the
# session entry point, HorizontalPodAutoscalers, and Redis for sessions.
# Scaling each tier: docs/operations.md.
apiVersion: kustomize.config.k8s.io/v1beta1
kind: Kustomization
namespace: ttr
resources:
  - namespace.yaml
  - config.yaml
  - redis.yaml
  - captioning.yaml
  - language.yaml
  - grounding.yaml
  - dialogue.yaml
  - session.yaml
images:
  - name: ttr
    newName: ttr
    newTag: latest
