# psoloc-server with a persistent map volume and a gRPC health check.
# Not run on the development machines (no Docker engine there).
services:
  psoloc-server:
    build:
      context: ..
      dockerfile: docker/Dockerfile
    image: psoloc-server:latest
    ports:
      - "127.0.0.1:50051:50051"
      - "127.0.0.1:8080:8080"  # the operator's web view and /metrics
    volumes:
      - psoloc-maps:/var/lib/psoloc
    healthcheck:
      # A real MapService round trip. (A grpc.health.v1 probe would not need the
      # token; the server serves that service too, for grpcurl or a k8s probe.)
      test: ["CMD", "psoloc", "map", "ls", "--server", "127.0.0.1:50051"]
      interval: 10s
      timeout: 3s
      retries: 3
    restart: unless-stopped
volumes:
  psoloc-maps:
