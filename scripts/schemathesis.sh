#!/usr/bin/env bash
# Fuzzes the running API from its own OpenAPI document with every default check of
# schemathesis: no 5xx; every response conforms to its documented status, content type and
# schema; requests that violate the schema are refused (`negative_data_rejection`), and those
# that follow it are accepted (`positive_data_acceptance`); the stateful phase follows the
# document's links. The document states every rule on one field (scenario/bounds.rs); the
# rules across fields (a depot inside the area, `a <= b`, ...) are repaired in positive cases by
# scripts/schemathesis_hooks.py. Then scripts/schemathesis_routes.py shows, from the access log,
# that the stateful phase reached every job route with a job it created. Starts `hdnf serve` on
# a free loopback port with a fresh store and a bearer token (every request brings it, as a
# deployment's clients do), and stops it afterwards. Every operation is tested, the SSE route
# too (a stream ends with its job, and the hooks keep jobs small). HDNF_SCHEMATHESIS_EXAMPLES
# sets `--max-examples` (default 100).
set -euo pipefail
cd "$(dirname "$0")/.."
hdnf="${1:?usage: scripts/schemathesis.sh PATH/TO/hdnf}"
bin=$(scripts/setup-tools.sh)
port=$(python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
data=$(mktemp -d)
token=$(python3 -c 'import secrets; print(secrets.token_hex(24))')
echo "$token" > "$data/token"
RUST_LOG=info,tower_http=debug "$hdnf" serve --addr "127.0.0.1:$port" --data "$data" --workers 2 --max-queue 16 \
  --auth-token-file "$data/token" >"$data/serve.log" 2>&1 &
pid=$!
trap 'kill $pid 2>/dev/null || true; wait $pid 2>/dev/null || true; rm -rf "$data"' EXIT
for _ in $(seq 1 100); do
  curl -fs "http://127.0.0.1:$port/healthz" >/dev/null 2>&1 && break
  sleep 0.1
done
PYTHONPATH="$PWD/scripts${PYTHONPATH:+:$PYTHONPATH}" SCHEMATHESIS_HOOKS=schemathesis_hooks \
  "$bin/schemathesis" run "http://127.0.0.1:$port/api/v1/openapi.json" \
  --header "Authorization: Bearer $token" \
  --max-examples "${HDNF_SCHEMATHESIS_EXAMPLES:-100}" \
  --workers 2 --seed 1
# The stateful phase reaches every job route with a job it created: each answered 2xx at least
# once (from the access log of the served requests).
python3 scripts/schemathesis_routes.py "$data/serve.log"
if grep -q "panicked" "$data/serve.log"; then
  echo "schemathesis.sh: the server panicked:" >&2
  grep -A3 panicked "$data/serve.log" >&2
  exit 1
fi
