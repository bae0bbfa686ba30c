#!/usr/bin/env bash
# The main job: build and start the service (API + UI) on http://127.0.0.1:8080/, with its job
# store in ./data (redb, embedded) and the shipped policies. It builds the serve-only binary
# (`--no-default-features`: no trainer, no plotting, no experiments), which is what serving
# needs and the quickest build on a fresh machine. Extra arguments go to `hdnf serve`, for
# example `--addr 127.0.0.1:9000`. By default the service asks for no token: before you bind it
# to 0.0.0.0, give it one (`--auth-token-file FILE`, docs/SERVICE.md) or put it behind a proxy
# that authenticates.
set -euo pipefail
cd "$(dirname "$0")/.."
exec cargo run --profile serve --locked --quiet --bin hdnf --no-default-features -- serve "$@"
