#!/usr/bin/env bash
# The invariants of ARCHITECTURE.md that a machine can check.
set -euo pipefail
cd "$(dirname "$0")/.."
fail=0

# 1. The domain crate stays light and pure: no async runtime, no HTTP, no ONNX, no recording,
#    no WASM bindings anywhere in its normal dependency graph.
heavy='^(tokio|axum|hyper|tower|tower-http|tract-onnx|tract-core|rerun|re_sdk|wasm-bindgen|candle-core|utoipa|rusqlite|redb) '
for crate in hdnf-core hdnf-vrp hdnf-astar; do
  found=$(cargo tree -p "$crate" -e normal --prefix none --format '{p}' --locked 2>/dev/null | sort -u | grep -E "$heavy" || true)
  if [ -n "$found" ]; then
    echo "invariant broken: $crate depends on $(echo "$found" | tr '\n' ' ')" >&2
    fail=1
  fi
done

# 1b. Inference does not pull in training: the ONNX deployers (hdnf-policy) run on tract alone.
found=$(cargo tree -p hdnf-policy -e normal --prefix none --format '{p}' --locked 2>/dev/null | sort -u | grep -E '^candle-' || true)
if [ -n "$found" ]; then
  echo "invariant broken: hdnf-policy depends on $(echo "$found" | tr '\n' ' ')" >&2
  fail=1
fi

# 2. The domain crates do no IO: no files, sockets, processes or stdout in their sources.
io=$(grep -rnE 'std::(fs|net|process)|println!|eprintln!|std::io::(stdin|stdout|stderr)' \
       crates/hdnf-core/src crates/hdnf-vrp/src crates/hdnf-astar/src | grep -vE '^\S+:\s*//' | grep -v '#\[cfg(test)\]' || true)
# Test modules may print; keep only hits outside `mod tests`.
if [ -n "$io" ]; then
  bad=""
  while IFS= read -r hit; do
    file=${hit%%:*}; line=$(echo "$hit" | cut -d: -f2)
    tests_at=$(grep -n '^mod tests\|^#\[cfg(test)\]' "$file" | head -1 | cut -d: -f1 || true)
    if [ -z "$tests_at" ] || [ "$line" -lt "$tests_at" ]; then bad="$bad$hit"$'\n'; fi
  done <<< "$io"
  if [ -n "$bad" ]; then
    echo "invariant broken: IO in a domain crate:" >&2
    printf '%s' "$bad" >&2
    fail=1
  fi
fi

# 3. The binary and the WASM shim are thin: they never implement a model equation (no path
#    loss or SINR maths), and the shim has no loops of its own (types in, domain call, out).
if grep -rnE 'log10|powf|asin|exp\(' server/src wasm-core/src >/dev/null; then
  echo "invariant broken: model maths in server/src or wasm-core/src (it belongs in hdnf-core):" >&2
  grep -rnE 'log10|powf|asin|exp\(' server/src wasm-core/src >&2
  fail=1
fi
if grep -nE '^\s*(for|while|loop)\b' wasm-core/src/*.rs >/dev/null; then
  echo "invariant broken: a loop in the WASM shim (wasm-core/src); the work belongs in hdnf-core:" >&2
  grep -nE '^\s*(for|while|loop)\b' wasm-core/src/*.rs >&2
  fail=1
fi

# 4. The WASM bindings use exactly the wasm-bindgen that scripts/setup-wasm.sh installs the CLI
#    of (pinned with `=` in wasm-core/Cargo.toml).
if ! grep -qE '^wasm-bindgen = "=[0-9.]+"' wasm-core/Cargo.toml; then
  echo "invariant broken: wasm-bindgen is not pinned with = in wasm-core/Cargo.toml" >&2
  fail=1
fi

if [ "$fail" -ne 0 ]; then exit 1; fi
echo "invariants hold: domain crates free of runtime/HTTP/ONNX/recording/WASM deps and of IO; thin binary and WASM shim; wasm-bindgen pinned"
