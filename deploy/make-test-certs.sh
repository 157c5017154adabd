#!/usr/bin/env bash
# Makes the secrets of a test deployment in DIR (default deploy/secrets, which git
# ignores), with openssl: a test CA (ca.crt, ca.key), a server certificate signed by it
# (server.crt, server.key) valid for localhost, 127.0.0.1, the compose services
# (server-a, server-b, dashboard) and the Kubernetes Service microdex-server (in
# namespace NAMESPACE, default "default"), a bearer token (token; the server's tokens
# file is the same line), a Redis password (redis-password) and the Redis
# configuration that requires it (redis.conf). A CA for tests only: a real deployment
# uses the lab's own. Usage: make-test-certs.sh [DIR] [NAMESPACE]
set -euo pipefail
dir="${1:-$(dirname "$0")/secrets}"
namespace="${2:-default}"
mkdir -p "$dir"
chmod 0700 "$dir"
cd "$dir"
umask 077

openssl req -x509 -newkey rsa:2048 -nodes -days 30 -subj "/CN=microdex test CA" \
  -keyout ca.key -out ca.crt 2> /dev/null
san="DNS:localhost,IP:127.0.0.1,DNS:server-a,DNS:server-b,DNS:dashboard"
san+=",DNS:microdex-server,DNS:microdex-server.$namespace.svc"
san+=",DNS:microdex-server.$namespace.svc.cluster.local"
openssl req -newkey rsa:2048 -nodes -subj "/CN=microdex-server" \
  -keyout server.key -out server.csr 2> /dev/null
printf 'subjectAltName=%s\nextendedKeyUsage=serverAuth\n' "$san" > server.ext
openssl x509 -req -in server.csr -CA ca.crt -CAkey ca.key -CAcreateserial -days 30 \
  -extfile server.ext -out server.crt 2> /dev/null
rm -f server.csr server.ext ca.srl

openssl rand -hex 24 > token
cp token tokens
openssl rand -hex 24 > redis-password
printf 'requirepass %s\n' "$(cat redis-password)" > redis.conf
# Readable by the containers' non-root users through the bind mounts of compose.yaml.
chmod 0644 ca.crt server.crt server.key token tokens redis-password redis.conf
echo "test secrets in $(pwd): ca.crt server.crt server.key token tokens redis-password redis.conf"
