#!/usr/bin/env bash
# The main job: build and start the service (API + UI) on http://127.0.0.1:8080/, with its job
# store in ./data. Extra arguments go to `hdnf serve` (e.g. --addr 0.0.0.0:8080).
set -euo pipefail
cd "$(dirname "$0")/.."
exec cargo run --release --locked --quiet --bin hdnf -- serve "$@"
