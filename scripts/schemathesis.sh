#!/usr/bin/env bash
# Fuzzes the running API from its own OpenAPI document with schemathesis's default checks (no
# 5xx; every response conforms to its documented status, content type and schema; requests
# that violate the schema are refused), the stateful phase following the document's links,
# except `positive_data_acceptance`: the schema states the fixed lengths and the limits of the
# arrays, seeds and ids, but not the range of every number nor the rules across fields (a
# depot inside the area, `a ≤ b` in a window), so a schema-valid scenario may still get its
# 422 with a pointer. Starts `hdnf serve` on a free loopback port with a fresh store and a
# bearer token (every request brings it, as a deployment's clients do), and stops it
# afterwards. The SSE route is excluded (an endless stream).
set -euo pipefail
cd "$(dirname "$0")/.."
hdnf="${1:?usage: scripts/schemathesis.sh PATH/TO/hdnf}"
bin=$(scripts/setup-tools.sh)
port=$(python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
data=$(mktemp -d)
token=$(python3 -c 'import secrets; print(secrets.token_hex(24))')
echo "$token" > "$data/token"
"$hdnf" serve --addr "127.0.0.1:$port" --data "$data" --workers 2 --max-queue 16 \
  --auth-token-file "$data/token" >"$data/serve.log" 2>&1 &
pid=$!
trap 'kill $pid 2>/dev/null || true; wait $pid 2>/dev/null || true; rm -rf "$data"' EXIT
for _ in $(seq 1 100); do
  curl -fs "http://127.0.0.1:$port/healthz" >/dev/null 2>&1 && break
  sleep 0.1
done
"$bin/schemathesis" run "http://127.0.0.1:$port/api/v1/openapi.json" \
  --header "Authorization: Bearer $token" \
  --exclude-checks positive_data_acceptance \
  --exclude-path '/api/v1/jobs/{id}/events' --max-examples 30 --workers 2 --seed 1
if grep -q "panicked" "$data/serve.log"; then
  echo "schemathesis.sh: the server panicked:" >&2
  grep -A3 panicked "$data/serve.log" >&2
  exit 1
fi
