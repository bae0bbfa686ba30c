#!/usr/bin/env bash
# Wall time of `hdnf plan` (the whole process: start-up, model loading, planning) at 5000 m /
# 35 stations / 30 tasks, over seeds 100-109, for one deployer; prints every time and the median.
# Usage: scripts/time-plan.sh [DEPLOYER] [HDNF_BINARY]
set -euo pipefail
dep=${1:-hdnf}
bin=${2:-target/release/hdnf}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
times=()
for seed in $(seq 100 109); do
  "$bin" scenario --area 5000 --tasks 30 --max-bs 35 --seed "$seed" > "$tmp/s.json"
  start=$(date +%s.%N)
  "$bin" plan --scenario "$tmp/s.json" --deployer "$dep" > "$tmp/r.json"
  end=$(date +%s.%N)
  t=$(python3 -c "print(f'{$end - $start:.3f}')")
  times+=("$t")
  echo "seed $seed: $t s"
done
printf '%s\n' "${times[@]}" | sort -n | python3 -c "import sys,statistics; v=[float(x) for x in sys.stdin]; print(f'median {statistics.median(v):.3f} s over {len(v)} plans ($dep, 5000 m / 35 stations / 30 tasks)')"
