#!/usr/bin/env bash
# Trains the five learned deployers as shipped in models/ (docs/LEARNED.md, "Training runs"):
# seed 0, 60 episodes, in the tethered environment with 50 steps and the plan reward, one thread
# per run and two runs at a time (this machine's two cores); each run's CPU time goes to
# models/NAME.time. Then it draws the training figures into docs/results/training/.
#
# Usage: scripts/train-all.sh [EPISODES]          (default 60, the shipped count)
#        SEEDS="1 2" scripts/train-all.sh          further training seeds, not shipped: into
#                                                  target/train-seeds/NAME_sS.onnx (with logs and
#                                                  untrained twins), for LEARNED.md's seed tables
set -euo pipefail
cd "$(dirname "$0")/.."
episodes=${1:-60}
seeds=${SEEDS:-0}
# The shipped recipe: every flag that departs from `hdnf train`'s defaults.
recipe="--tether --t-steps 50 --reward plan"
target=${CARGO_TARGET_DIR:-target}
cargo build --release --locked --bin hdnf
# Copy the binary: the runs read the embedded models of the build they started with.
cp "$target/release/hdnf" "$target/release/hdnf-train-run"
mkdir -p target/train-seeds
jobs=()
for s in $seeds; do
  for d in hdnf hdnf_no_per hdnf_no_backbone maddpg matd3_2d; do jobs+=("$d:$s"); done
done
run() {
  local d=${1%:*} s=${1#*:} out
  if [ "$s" = 0 ]; then out=models/$d; else out=target/train-seeds/${d}_s$s; fi
  RAYON_NUM_THREADS=1 /usr/bin/time -f "$d cpu %U user %S sys %e wall" -o "$out.time" \
    "$target/release/hdnf-train-run" train --deployer "$d" --episodes "$episodes" --seed "$s" \
    $recipe --out "$out.onnx" --quiet
}
export -f run
export episodes target recipe
printf '%s\n' "${jobs[@]}" | xargs -P 2 -I{} bash -c 'run "$1"' _ {}
if [[ " $seeds " == *" 0 "* ]]; then
  "$target/release/hdnf" train-figures --logs models --out docs/results/training
fi
