#!/usr/bin/env bash
# The project's test command (README, .ci/run): the architecture invariants, rustfmt and
# clippy, every Rust test in release mode (the service's against both job stores, redb and a
# throwaway PostgreSQL), the shared conformance vectors through the CLI, API fuzzing, the WASM
# bindings on node, a check that static/ is what web/ and wasm-core/ build, the re-planner's
# instruction budget under callgrind, and the browser tests in headless Chromium against the
# real server (their time bounds scaled by this machine's speed).
set -euo pipefail
cd "$(dirname "$0")/.."

export HDNF_SHARED="${HDNF_SHARED:-$(cd .. && pwd)/shared}"
if [ ! -f "$HDNF_SHARED/conformance/check.py" ]; then
  echo "test.sh: the shared data (SPEC, conformance vectors, Solomon instances) is not at $HDNF_SHARED; set HDNF_SHARED" >&2
  exit 1
fi
command -v python3 >/dev/null || { echo "test.sh: python3 is required for the conformance check" >&2; exit 1; }
command -v node >/dev/null && command -v npm >/dev/null || { echo "test.sh: node and npm are required for the WASM and browser tests" >&2; exit 1; }

echo "== test tools (schemathesis, rerun CLI, prometheus-client)"
tools_bin=$(scripts/setup-tools.sh)
export PATH="$tools_bin:$PATH"
export HDNF_REQUIRE_RERUN_CLI=1   # the .rrd checks must run, not skip
export HDNF_REQUIRE_PY_TOOLS=1    # and the Prometheus parser check
command -v curl >/dev/null || { echo "test.sh: curl is required" >&2; exit 1; }

echo "== architecture invariants"
scripts/check-invariants.sh

echo "== format and lints (rustfmt, clippy -D warnings)"
cargo fmt --all --check
cargo clippy --release --workspace --all-targets --locked -- -D warnings

echo "== cargo test (release), beside a throwaway PostgreSQL for the replica tests"
HDNF_REQUIRE_POSTGRES=1 scripts/with-postgres.sh cargo test --release --workspace --locked

echo "== the API tests again, on the PostgreSQL job store"
HDNF_TEST_API_STORE=postgres scripts/with-postgres.sh cargo test --release --workspace --locked --test api

echo "== conformance (../shared/conformance/check.py)"
target_dir=$(cargo metadata --format-version 1 --no-deps | python3 -c 'import json,sys; print(json.load(sys.stdin)["target_directory"])')
# `cargo test` above built the binary (the CLI tests run it); a separate `cargo build` would
# unify features differently and rebuild half the dependency tree.
[ -x "$target_dir/release/hdnf" ] || cargo build --release --locked --bin hdnf
python3 "$HDNF_SHARED/conformance/check.py" --bin "$target_dir/release/hdnf"

echo "== GeoJSON export against geojson, shapely and pyproj (scripts/check-geojson.py)"
python3 scripts/check-geojson.py "$target_dir/release/hdnf"

echo "== QGroundControl missions against the Plan file format and pyproj (scripts/check-qgc.py)"
python3 scripts/check-qgc.py "$target_dir/release/hdnf"

echo "== schemathesis against the served OpenAPI document"
scripts/schemathesis.sh "$target_dir/release/hdnf"

echo "== WASM bindings on node (wasm-bindgen-test)"
scripts/wasm-test.sh "$target_dir/release/hdnf"

echo "== static/ is what web/ and wasm-core/ build"
scripts/build-web.sh --check

# The re-planner's speed in instructions, the same on every machine (`cargo test` built the
# example); the browser test's time bounds below scale with the machine, so they cannot see it.
echo "== the re-planner's instruction budget: the recorded 5000 m session under callgrind (scripts/replan-instructions.sh)"
[ -x "$target_dir/release/examples/replan_profile" ] || cargo build --release --locked -p hdnf-core --example replan_profile
scripts/replan-instructions.sh "$target_dir/release/examples/replan_profile"

# The browser test's time bounds were set on the development machine; they scale with this
# machine's own speed, measured here on the same recorded session (tests/browser/run.mjs).
echo "== this machine's re-plan speed: the browser's 5000 m session in WASM on node (scripts/bench-replan-wasm.sh)"
bench_out=$(SESSION_ONLY=1 scripts/bench-replan-wasm.sh)
printf '%s\n' "$bench_out"
bench_max=$(printf '%s\n' "$bench_out" | sed -n 's/.*in WASM on node .*: median [0-9.]* ms, max \([0-9.]*\) ms.*/\1/p')
[ -n "$bench_max" ] || { echo "test.sh: the WASM session bench printed no maximum" >&2; exit 1; }

echo "== browser tests (headless Chromium, real server)"
HDNF_REPLAN_BENCH_MS="$bench_max" HDNF_BIN="$target_dir/release/hdnf" node tests/browser/run.mjs
