#!/usr/bin/env bash
# Trains the five learned deployers as shipped in models/ (docs/LEARNED.md), on one thread each:
# hdnf and hdnf_no_per together, then maddpg, matd3_2d and hdnf_no_backbone together (how the
# shipped runs shared this 2-core machine); each run's CPU time goes to models/NAME.time. Then it
# draws the training figures into docs/results/training/.
# Usage: scripts/train-all.sh [EPISODES]   (default 400, the shipped count)
set -euo pipefail
cd "$(dirname "$0")/.."
episodes=${1:-400}
cargo build --release --locked --bin hdnf
bin=target/release/hdnf
# Copy the binary: the runs read the embedded models of the build they started with.
cp "$bin" target/release/hdnf-train-run
run() {
  RAYON_NUM_THREADS=1 /usr/bin/time -f "$1 cpu %U user %S sys %e wall" -o "models/$1.time" \
    target/release/hdnf-train-run train --deployer "$1" --episodes "$episodes" --seed 0 --out "models/$1.onnx" --quiet
}
for pair in "hdnf hdnf_no_per" "maddpg matd3_2d hdnf_no_backbone"; do
  pids=()
  for d in $pair; do run "$d" & pids+=($!); done
  for p in "${pids[@]}"; do wait "$p"; done
done
"$bin" train-figures --logs models --out docs/results/training
