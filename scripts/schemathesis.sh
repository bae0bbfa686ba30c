#!/usr/bin/env bash
# Fuzzes the running API from its own OpenAPI document: no 5xx, and every response conforms to
# its documented status, content type and schema. Starts `hdnf serve` on a free loopback port
# with a fresh store, and stops it afterwards. The SSE route is excluded (an endless stream).
set -euo pipefail
cd "$(dirname "$0")/.."
hdnf="${1:?usage: scripts/schemathesis.sh PATH/TO/hdnf}"
bin=$(scripts/setup-tools.sh)
port=$(python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
data=$(mktemp -d)
"$hdnf" serve --addr "127.0.0.1:$port" --data "$data" --workers 2 --max-queue 16 >"$data/serve.log" 2>&1 &
pid=$!
trap 'kill $pid 2>/dev/null || true; wait $pid 2>/dev/null || true; rm -rf "$data"' EXIT
for _ in $(seq 1 100); do
  curl -fs "http://127.0.0.1:$port/healthz" >/dev/null 2>&1 && break
  sleep 0.1
done
"$bin/schemathesis" run "http://127.0.0.1:$port/api/v1/openapi.json" \
  --checks not_a_server_error,response_schema_conformance,content_type_conformance,status_code_conformance \
  --exclude-path '/api/v1/jobs/{id}/events' --max-examples 30 --workers 2 --seed 1
if grep -q "panicked" "$data/serve.log"; then
  echo "schemathesis.sh: the server panicked:" >&2
  grep -A3 panicked "$data/serve.log" >&2
  exit 1
fi
