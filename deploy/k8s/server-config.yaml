# The server's configuration (every key is a microdex-server flag, '_' for '-'), mounted
# at /etc/microdex. The gRPC port listens on the pod network with TLS and tokens (the
# server refuses otherwise); the health service alone listens plaintext on loopback for
# the exec probes; metrics listen on the pod network for the scraper (--expose-metrics:
# no authentication, see deploy/README.md).
apiVersion: v1
kind: ConfigMap
metadata:
  name: microdex-server
data:
  server.json: |
    {
      "listen": "0.0.0.0:50051",
      "health_listen": "127.0.0.1:50052",
      "metrics": "0.0.0.0:9464",
      "expose_metrics": "yes",
      "cache_dir": "/var/cache/microdex",
      "cache_memory_mb": 1024,
      "workers": 2,
      "queue_capacity": 64,
      "tokens_file": "/etc/microdex/tokens/tokens",
      "tls_cert": "/etc/microdex/tls/tls.crt",
      "tls_key": "/etc/microdex/tls/tls.key",
      "redis": "microdex-redis:6379",
      "redis_password_file": "/etc/microdex/redis/password"
    }
