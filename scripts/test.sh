#!/usr/bin/env bash
# The project's test command (README, .ci/run): every Rust test in release mode, the
# architecture invariants, and the shared conformance vectors through the CLI.
set -euo pipefail
cd "$(dirname "$0")/.."

export HDNF_SHARED="${HDNF_SHARED:-$(cd .. && pwd)/shared}"
if [ ! -f "$HDNF_SHARED/conformance/check.py" ]; then
  echo "test.sh: the shared data (SPEC, conformance vectors, Solomon instances) is not at $HDNF_SHARED; set HDNF_SHARED" >&2
  exit 1
fi
command -v python3 >/dev/null || { echo "test.sh: python3 is required for the conformance check" >&2; exit 1; }

echo "== test tools (schemathesis, rerun CLI)"
tools_bin=$(scripts/setup-tools.sh)
export PATH="$tools_bin:$PATH"
export HDNF_REQUIRE_RERUN_CLI=1   # the .rrd checks must run, not skip
command -v curl >/dev/null || { echo "test.sh: curl is required" >&2; exit 1; }

echo "== architecture invariants"
scripts/check-invariants.sh

echo "== cargo test (release)"
cargo test --release --workspace --locked

echo "== conformance (../shared/conformance/check.py)"
target_dir=$(cargo metadata --format-version 1 --no-deps | python3 -c 'import json,sys; print(json.load(sys.stdin)["target_directory"])')
# `cargo test` above built the binary (the CLI tests run it); a separate `cargo build` would
# unify features differently and rebuild half the dependency tree.
[ -x "$target_dir/release/hdnf" ] || cargo build --release --locked --bin hdnf
python3 "$HDNF_SHARED/conformance/check.py" --bin "$target_dir/release/hdnf"

echo "== schemathesis against the served OpenAPI document"
scripts/schemathesis.sh "$target_dir/release/hdnf"
