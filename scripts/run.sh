#!/usr/bin/env bash
# The main job: plan the embedded default scenario (3000 m, 30 tasks, 15 UAV-BSs, seed 0) with
# the default deployer and print a readable summary. Extra arguments go to `hdnf plan`.
set -euo pipefail
cd "$(dirname "$0")/.."
exec cargo run --release --locked --quiet --bin hdnf -- plan --example --summary "$@"
