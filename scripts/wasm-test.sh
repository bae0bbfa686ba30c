#!/usr/bin/env bash
# wasm-bindgen-test tests of the WASM bindings, on node: the WASM coverage numbers must equal the
# native CLI's `hdnf evaluate` on every shared conformance vector. Usage: wasm-test.sh HDNF_BIN.
set -euo pipefail
cd "$(dirname "$0")/.."
# Registry paths end up in panic messages; keep the bundle the same wherever cargo lives.
export CARGO_TARGET_WASM32_UNKNOWN_UNKNOWN_RUSTFLAGS="--remap-path-prefix=${CARGO_HOME:-${HOME:-/root}/.cargo}=/cargo"
bin="${1:?usage: wasm-test.sh path/to/hdnf}"
shared="${HDNF_SHARED:-$(cd .. && pwd)/shared}"
wasm_bin=$(scripts/setup-wasm.sh)
command -v node >/dev/null || { echo "wasm-test.sh: node is required" >&2; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
python3 - "$bin" "$shared/conformance/vectors" "$work" <<'PY'
import json, os, subprocess, sys
bin, vectors, work = sys.argv[1:]
cases = []
for name in sorted(os.listdir(vectors)):
    d = os.path.join(vectors, name)
    if not os.path.isfile(os.path.join(d, "scenario.json")):
        continue
    out = os.path.join(work, name + ".native.json")
    with open(out, "w") as f:
        subprocess.run([bin, "evaluate", "--scenario", os.path.join(d, "scenario.json"),
                        "--deployment", os.path.join(d, "deployment.json")], stdout=f, check=True)
    cases.append({"name": name, "scenario": os.path.join(d, "scenario.json"),
                  "deployment": os.path.join(d, "deployment.json"), "native": out})
json.dump(cases, open(os.path.join(work, "manifest.json"), "w"))
print(f"wasm-test.sh: {len(cases)} vectors through the native CLI", file=sys.stderr)
PY
export HDNF_WASM_VECTORS="$work/manifest.json"
export CARGO_TARGET_WASM32_UNKNOWN_UNKNOWN_RUNNER="$wasm_bin/wasm-bindgen-test-runner"
cargo test --release --locked -p hdnf-wasm --target wasm32-unknown-unknown -- --nocapture
