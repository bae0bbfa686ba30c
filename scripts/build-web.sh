#!/usr/bin/env bash
# Builds the browser UI into static/: the WASM bindings (wasm-core, for wasm32-unknown-unknown,
# then wasm-bindgen --target web into web/src/wasm/), then the TypeScript front-end with Vite.
# static/vendor/ (the vendored API docs UI) is kept. Installs what it needs (setup-wasm.sh,
# setup-web.sh). `--check` builds and fails if static/ then differs from what git has.
set -euo pipefail
cd "$(dirname "$0")/.."
# Registry paths end up in panic messages; keep the bundle the same wherever cargo lives.
export CARGO_TARGET_WASM32_UNKNOWN_UNKNOWN_RUSTFLAGS="--remap-path-prefix=${CARGO_HOME:-${HOME:-/root}/.cargo}=/cargo"
check=0
[ "${1:-}" = "--check" ] && check=1

wasm_bin=$(scripts/setup-wasm.sh)
scripts/setup-web.sh >&2

echo "== wasm-core (wasm32-unknown-unknown, release)" >&2
cargo build --release --locked -p hdnf-wasm --target wasm32-unknown-unknown
target_dir=$(cargo metadata --format-version 1 --no-deps | python3 -c 'import json,sys; print(json.load(sys.stdin)["target_directory"])')
rm -rf web/src/wasm
"$wasm_bin/wasm-bindgen" --target web --out-dir web/src/wasm --out-name hdnf_wasm \
  "$target_dir/wasm32-unknown-unknown/release/hdnf_wasm.wasm"

echo "== web (tsc --noEmit, then vite build into static/)" >&2
(cd web && npm run --silent typecheck)
rm -rf static/assets static/index.html
(cd web && npm run --silent build)

if [ "$check" = 1 ]; then
  git add -N static >/dev/null 2>&1 || true
  if ! git diff --quiet --exit-code -- static; then
    git diff --stat -- static >&2
    echo "build-web.sh --check: static/ is not what web/ and wasm-core/ build; run scripts/build-web.sh and commit static/" >&2
    exit 1
  fi
  echo "static/ matches the sources" >&2
fi
