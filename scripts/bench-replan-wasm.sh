#!/usr/bin/env bash
# Interactive re-planning in WASM, timed on node: replays the browser test's 5000 m session
# (wasm-core/bench/session.mjs; SESSION_ONLY=1 stops there), then plans the 5000 m / 35-station /
# 30-task scenario of seeds 0, 1, 2 with the native CLI and drags every station
# (wasm-core/bench/replan.mjs).
set -euo pipefail
cd "$(dirname "$0")/.."
export CARGO_TARGET_WASM32_UNKNOWN_UNKNOWN_RUSTFLAGS="--remap-path-prefix=${CARGO_HOME:-${HOME:-/root}/.cargo}=/cargo"
wasm_bin=$(scripts/setup-wasm.sh)
cargo build --release --locked -p hdnf-wasm --target wasm32-unknown-unknown
[ -x "$(cargo metadata --format-version 1 --no-deps | python3 -c 'import json,sys; print(json.load(sys.stdin)["target_directory"])')/release/hdnf" ] || cargo build --release --locked --bin hdnf
target_dir=$(cargo metadata --format-version 1 --no-deps | python3 -c 'import json,sys; print(json.load(sys.stdin)["target_directory"])')
out="$target_dir/wasm-node"
rm -rf "$out"
"$wasm_bin/wasm-bindgen" --target nodejs --out-dir "$out" --out-name hdnf_wasm "$target_dir/wasm32-unknown-unknown/release/hdnf_wasm.wasm"
"$target_dir/release/hdnf" scenario --area 5000 --tasks 30 --max-bs 35 --seed 0 > "$out/session.json"
# The session's own deployer (the browser test plans it with greedy3d), so the moves move the same stations.
session_deployer=$(python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["deployer"])' crates/hdnf-core/benches/replan_session_5000m.json)
"$target_dir/release/hdnf" plan --scenario "$out/session.json" --deployer "$session_deployer" --out "$out/session-plan.json" >/dev/null 2>&1
echo "== the browser's 5000 m session"
node wasm-core/bench/session.mjs "$out" "$out/session.json" "$out/session-plan.json" crates/hdnf-core/benches/replan_session_5000m.json
[ "${SESSION_ONLY:-0}" = 1 ] && exit 0
for seed in ${SEEDS:-0 1 2}; do
  "$target_dir/release/hdnf" scenario --area 5000 --tasks 30 --max-bs 35 --seed "$seed" > "$out/s$seed.json"
  "$target_dir/release/hdnf" plan --scenario "$out/s$seed.json" --out "$out/r$seed.json" >/dev/null 2>&1
  echo "== seed $seed"
  node wasm-core/bench/replan.mjs "$out" "$out/s$seed.json" "$out/r$seed.json"
done
