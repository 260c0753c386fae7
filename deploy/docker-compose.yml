# The multi-process stack: five services and Redis for sessions.
#   docker compose -f deploy/docker-compose.yml up --build
# The session service is the entry point (localhost:50051). Same variables as
# deploy/local/stack.sh. Health checks use the servers' grpc.health.v1 service.
x-ttr-service: &ttr-service
  build:
    context: ..
    dockerfile: Dockerfile
  image: ttr:latest
  restart: unless-stopped
  environment: &ttr-env
    TTR_ADDRESS: 0.0.0.0:50051
    TTR_LOG_JSON: "true"
    TTR_LOG_LEVEL: info
    TTR_METRICS_ADDRESS: 0.0.0.0:9464              # Prometheus text at :9464/metrics.
    TTR_CAPTIONING_MODELS_DIR: /opt/ttr/models     # Model artefacts baked into the image.
    TTR_LANGUAGE_MODELS_DIR: /opt/ttr/models
    TTR_SESSION_MAP: /opt/ttr/data/maps/home.json
  healthcheck: &ttr-health
    test: ["CMD", "/opt/ttr/bin/ttr-client", "wait", "--address=127.0.0.1:50051", "--timeout=3s"]
    interval: 10s
    timeout: 5s
    retries: 3
    start_period: 20s

services:
  captioning:
    <<: *ttr-service
    environment:
      <<: *ttr-env
      TTR_SERVER: captioning
  language:
    <<: *ttr-service
    environment:
      <<: *ttr-env
      TTR_SERVER: language
  grounding:
    <<: *ttr-service
    environment:
      <<: *ttr-env
      TTR_SERVER: grounding
  dialogue:
    <<: *ttr-service
    environment:
      <<: *ttr-env
      TTR_SERVER: dialogue
  session:
    <<: *ttr-service
    environment:
      <<: *ttr-env
      TTR_SERVER: session
      TTR_CAPTIONING_ADDRESS: captioning:50051
      TTR_LANGUAGE_ADDRESS: language:50051
      TTR_GROUNDING_ADDRESS: grounding:50051
      TTR_DIALOGUE_ADDRESS: dialogue:50051
      TTR_SESSION_STORE: redis
      TTR_SESSION_REDIS_ADDRESS: redis:6379
    ports:
      - "50051:50051"   # Resolve, the robots' entry point.
      - "9464:9464"     # The session service's metrics.
    depends_on:
      captioning: {condition: service_healthy}
      language: {condition: service_healthy}
      grounding: {condition: service_healthy}
      dialogue: {condition: service_healthy}
      redis: {condition: service_healthy}
  redis:
    image: redis:7-bookworm
    command: ["redis-server", "--appendonly", "yes"]
    healthcheck:
      test: ["CMD", "redis-cli", "ping"]
      interval: 5s
      timeout: 3s
      retries: 5
    volumes:
      - redis-data:/data

volumes:
  redis-data: {}
