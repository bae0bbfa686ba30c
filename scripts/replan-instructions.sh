#!/usr/bin/env bash
# The re-planner's speed, independent of the machine: replays the browser test's recorded 5000 m
# session (crates/hdnf-core/benches/replan_session_5000m.json) natively under callgrind and fails
# when it executes more instructions than the budget. The browser test's time bounds scale with
# the machine's speed, measured on the same re-planner, so they cannot see the core slow down;
# this count can, on any machine (the same binary and inputs give the same count).
#   scripts/replan-instructions.sh [PATH/TO/replan_profile]
# HDNF_REPLAN_INSTR_BUDGET (default 1 305 000 000): the session measured 1 185.6 million
# instructions when the budget was set (docs/UI.md), plus 10 %.
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${1:-target/release/examples/replan_profile}
budget=${HDNF_REPLAN_INSTR_BUDGET:-1305000000}
[ -x "$bin" ] || { echo "replan-instructions.sh: no $bin (cargo build --release -p hdnf-core --example replan_profile)" >&2; exit 1; }
if ! command -v valgrind >/dev/null; then
  echo "== installing valgrind (Debian's valgrind package)" >&2
  sudo=(); [ "$(id -u)" -eq 0 ] || sudo=(sudo)
  "${sudo[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo[@]}" apt-get install -y -qq valgrind > /dev/null
fi
out=$(mktemp -d "${TMPDIR:-/tmp}/hdnf-callgrind.XXXXXX")
trap 'rm -rf "$out"' EXIT
# Only the recorded steps count (the plan before them is not the re-planner's work). On one
# worker: callgrind counts a function's instructions only on the thread that called it, so
# the legs that rayon's workers plan would go uncounted; one worker does all of the work.
if ! RAYON_NUM_THREADS=1 valgrind --tool=callgrind --callgrind-out-file="$out/callgrind.out" \
    --toggle-collect='*replan_profile::session_step*' "$bin" session > "$out/log" 2>&1; then
  tail -30 "$out/log" >&2
  exit 1
fi
n=$(sed -n 's/.*Collected : \([0-9][0-9]*\).*/\1/p' "$out/log" | tail -1)
[ -n "$n" ] && [ "$n" -gt 0 ] || { tail -30 "$out/log" >&2; echo "replan-instructions.sh: callgrind counted nothing" >&2; exit 1; }
printf 'the recorded session: %s instructions, budget %s (%.1f %% of it)\n' "$n" "$budget" "$(python3 -c "print(100 * $n / $budget)")"
[ "$n" -le "$budget" ] || { echo "replan-instructions.sh: over the budget" >&2; exit 1; }
