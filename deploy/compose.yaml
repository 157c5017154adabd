# The lab stack on one host: two server replicas sharing a Redis map store (with a
# password), the simulated device daemon in the network namespace of server-a (DDS on
# loopback; server-a bridges it) and the dashboard. Ports are published on 127.0.0.1
# only. First: deploy/make-test-certs.sh (writes deploy/secrets/) and the images
# (deploy/containers/make-base.sh, build-images.sh). Then, in deploy/:
#   podman-compose up -d            (the dashboard too: --profile dashboard)
# Clients reach the replicas at 127.0.0.1:50051 (server-a, which also serves the
# Device service) and 127.0.0.1:50052 (server-b), with TLS and a token:
#   microdex plan --server localhost:50051 --ca-file secrets/ca.crt --token-file secrets/token
# Both serve every map (the shared store), so a client may use either; see
# deploy/README.md for spreading calls over both.
name: microdex

services:
  redis:
    image: localhost/microdex-redis:latest
    command: ["/run/secrets/redis.conf", "--bind", "0.0.0.0", "--port", "6379",
              "--dir", "/data", "--appendonly", "yes"]
    secrets: [redis.conf]
    volumes: ["redis-data:/data"]

  server-a:
    image: localhost/microdex-server:latest
    command: ["--config", "/etc/microdex/server.json", "--device-domain", "0"]
    environment:
      CYCLONEDDS_URI: file:///etc/microdex/cyclonedds.xml
    secrets: [tokens, server.crt, server.key, redis-password]
    volumes:
      - "./compose/server.json:/etc/microdex/server.json:ro"
      - "cache-a:/var/cache/microdex"
    ports: ["127.0.0.1:50051:50051"]
    depends_on: [redis]

  server-b:
    image: localhost/microdex-server:latest
    command: ["--config", "/etc/microdex/server.json"]
    secrets: [tokens, server.crt, server.key, redis-password]
    volumes:
      - "./compose/server.json:/etc/microdex/server.json:ro"
      - "cache-b:/var/cache/microdex"
    ports: ["127.0.0.1:50052:50051"]
    depends_on: [redis]

  # In server-a's network namespace: DDS never leaves its loopback.
  device:
    image: localhost/microdex-device:latest
    network_mode: "service:server-a"
    command: ["--domain", "0", "--stage", "sim", "--ready-file", "/run/microdex/device.ready"]
    environment:
      CYCLONEDDS_URI: file:///etc/microdex/cyclonedds.xml
    depends_on: [server-a]

  # A gRPC client of server-a. Its --http is not loopback inside its container, so it
  # serves HTTPS (the test certificate names "dashboard" and localhost) and asks the
  # viewers for a token of the same tokens file as the servers.
  dashboard:
    image: localhost/microdex-dashboard:latest
    profiles: [dashboard]
    command: ["--server", "server-a:50051", "--ca-file", "/run/secrets/ca.crt",
              "--token-file", "/run/secrets/token", "--http", "0.0.0.0:8080",
              "--tls-cert", "/run/secrets/server.crt", "--tls-key", "/run/secrets/server.key",
              "--tokens-file", "/run/secrets/tokens",
              "--ready-file", "/run/microdex/dashboard.ready"]
    secrets: [ca.crt, token, tokens, server.crt, server.key]
    ports: ["127.0.0.1:8080:8080"]
    depends_on: [server-a]

secrets:
  tokens: {file: ./secrets/tokens}
  token: {file: ./secrets/token}
  ca.crt: {file: ./secrets/ca.crt}
  server.crt: {file: ./secrets/server.crt}
  server.key: {file: ./secrets/server.key}
  redis-password: {file: ./secrets/redis-password}
  redis.conf: {file: ./secrets/redis.conf}

volumes:
  redis-data: {}
  cache-a: {}
  cache-b: {}
