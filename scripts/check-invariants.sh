#!/usr/bin/env bash
# The invariants of ARCHITECTURE.md that a machine can check. Every check is a function over
# its inputs, and the script first shows each one failing on a planted violation (a check that
# cannot fail checks nothing), then runs them on the repository.
#   scripts/check-invariants.sh              the self-test, then the checks
#   scripts/check-invariants.sh --self-test  the self-test only
set -euo pipefail
cd "$(dirname "$0")/.."

domain_crates=(hdnf-core hdnf-vrp hdnf-astar)
domain_src=(crates/hdnf-core/src crates/hdnf-vrp/src crates/hdnf-astar/src)
# The one file of the domain that may read the wall clock (stage timings, never decisions).
clock_file=crates/hdnf-core/src/clock.rs

# The normal dependencies of a package, one name per line; a failing `cargo tree` fails the
# check (its error is printed), it never reads as "no dependencies".
deps_of() { # PACKAGE [cargo tree args...]
  local pkg=$1; shift
  local out
  if ! out=$(cargo tree -p "$pkg" -e normal --prefix none --format '{p}' --locked "$@" 2>&1); then
    echo "check-invariants: cargo tree -p $pkg failed:" >&2
    echo "$out" >&2
    return 2
  fi
  printf '%s\n' "$out" | awk '{print $1}' | sort -u
}

# Fails when PACKAGE depends on a crate matching the extended regex FORBIDDEN.
check_no_deps() { # WHAT PACKAGE FORBIDDEN [cargo tree args...]
  local what=$1 pkg=$2 forbidden=$3; shift 3
  local deps found
  deps=$(deps_of "$pkg" "$@") || return 1
  found=$(printf '%s\n' "$deps" | grep -E "$forbidden" || true)
  if [ -n "$found" ]; then
    echo "invariant broken ($what): $pkg depends on $(echo "$found" | tr '\n' ' ')" >&2
    return 1
  fi
}

# Drops the hits that lie in a file's test module (after its first `#[cfg(test)]` or
# `mod tests`) or in a file of tests (`tests.rs`, `*_tests.rs`, `tests/`).
outside_tests() {
  local hit file line tests_at
  while IFS= read -r hit; do
    [ -n "$hit" ] || continue
    file=${hit%%:*}; line=$(echo "$hit" | cut -d: -f2)
    case "$file" in */tests.rs|*_tests.rs|*/tests/*) continue ;; esac
    tests_at=$(grep -nE '^\s*(#\[cfg\(test\)\]|mod tests)' "$file" | head -1 | cut -d: -f1 || true)
    if [ -z "$tests_at" ] || [ "$line" -lt "$tests_at" ]; then echo "$hit"; fi
  done
}

# The domain does no IO: no files, sockets, processes, environment, printing or debug output,
# and reads the wall clock only in the clock file.
check_no_io() { # CLOCK_FILE DIR...
  local clock=$1; shift
  local io clock_hits bad
  io=$(grep -rnE 'std::(fs|net|process|env)\b|\b(e?print(ln)?|dbg)!|std::io::(stdin|stdout|stderr)' "$@" \
         | grep -vE '^[^:]+:[0-9]+:\s*//' || true)
  clock_hits=$(grep -rnE '\b(Instant|SystemTime)\b' "$@" | grep -vE '^[^:]+:[0-9]+:\s*//' \
                 | grep -v "^$clock:" || true)
  bad=$(printf '%s\n%s\n' "$io" "$clock_hits" | outside_tests)
  if [ -n "$bad" ]; then
    echo "invariant broken (no IO in the domain): IO, printing or a clock outside $clock:" >&2
    echo "$bad" >&2
    return 1
  fi
}

# The shells implement no model equation, and the WASM shim has no loop of its own.
check_thin_shells() { # WASM_SRC SHELL_SRC...
  local wasm=$1; shift
  local hits fail=0
  hits=$(grep -rnE 'log10|powf|asin|exp\(' "$wasm" "$@" || true)
  if [ -n "$hits" ]; then
    echo "invariant broken (thin shells): model maths outside hdnf-core:" >&2
    echo "$hits" >&2
    fail=1
  fi
  hits=$(grep -rnE '^\s*(for|while|loop)\b' "$wasm" || true)
  if [ -n "$hits" ]; then
    echo "invariant broken (thin shells): a loop in the WASM shim; the work belongs in hdnf-core:" >&2
    echo "$hits" >&2
    fail=1
  fi
  return $fail
}

# ARCHITECTURE.md's code map names every crate, every top-level folder, every script and every
# bench.
check_code_map() { # ARCHITECTURE.md NAME...
  local doc=$1; shift
  local missing=()
  for name in "$@"; do grep -qF "$name" "$doc" || missing+=("$name"); done
  if [ ${#missing[@]} -gt 0 ]; then
    echo "invariant broken (code map): $doc does not name: ${missing[*]}" >&2
    return 1
  fi
}

code_map_names() {
  local d
  for d in crates/*/; do basename "$d"; done
  git ls-files | awk -F/ 'NF > 1 {print $1 "/"}' | sort -u | grep -vE '^\.' || true
  for d in scripts/*.sh; do basename "$d"; done
  for d in crates/*/benches/*.rs; do echo "benches/$(basename "$d")"; done
  echo ".ci/run"
}

# No source file is over MAX_LINES lines, its test module aside (the lines from its first
# `#[cfg(test)]` or `mod tests`); files of tests (`tests/`, `tests.rs`) are not counted.
max_lines=800
check_file_sizes() { # DIR...
  local f n tests_at bad=()
  while IFS= read -r f; do
    case "$f" in */tests/*|*/tests.rs|*_tests.rs) continue ;; esac
    tests_at=$(grep -nE '^\s*(#\[cfg\(test\)\]|mod tests)' "$f" | head -1 | cut -d: -f1 || true)
    if [ -n "$tests_at" ]; then n=$((tests_at - 1)); else n=$(wc -l < "$f"); fi
    [ "$n" -le "$max_lines" ] || bad+=("$f ($n lines)")
  done < <(find "$@" -name '*.rs' -path '*/src/*' | sort)
  if [ ${#bad[@]} -gt 0 ]; then
    echo "invariant broken (files small enough to hold in one head): over $max_lines lines, tests aside: ${bad[*]}" >&2
    return 1
  fi
}

self_test() {
  local tmp; tmp=$(mktemp -d); trap 'rm -rf "$tmp"' RETURN
  local ok=1
  expect_fail() { # WHAT COMMAND...
    local what=$1; shift
    if "$@" 2>/dev/null; then echo "self-test: $what passed a planted violation" >&2; ok=0; fi
  }
  mkdir -p "$tmp/src"
  printf 'pub fn f() {\n    println!("hi");\n}\n' > "$tmp/src/a.rs"
  expect_fail "the IO check (println!)" check_no_io "$tmp/src/clock.rs" "$tmp/src"
  printf 'pub fn f() -> String {\n    std::env::var("X").unwrap_or_default()\n}\n' > "$tmp/src/a.rs"
  expect_fail "the IO check (std::env)" check_no_io "$tmp/src/clock.rs" "$tmp/src"
  printf 'pub fn f() -> f64 {\n    let t = std::time::Instant::now();\n    t.elapsed().as_secs_f64()\n}\n' > "$tmp/src/a.rs"
  expect_fail "the IO check (a clock)" check_no_io "$tmp/src/clock.rs" "$tmp/src"
  # ... and passes the same code in the clock file, and printing in a test module.
  mv "$tmp/src/a.rs" "$tmp/src/clock.rs"
  printf 'pub fn f() {}\n#[cfg(test)]\nmod tests {\n    fn g() { println!("ok"); }\n}\n' > "$tmp/src/b.rs"
  if ! check_no_io "$tmp/src/clock.rs" "$tmp/src"; then echo "self-test: the IO check refused allowed code" >&2; ok=0; fi
  expect_fail "the dependency check (a failing cargo tree)" check_no_deps "test" no-such-package-hdnf '^x$'
  expect_fail "the dependency check (a forbidden crate)" check_no_deps "test" hdnf-core '^serde$'
  printf 'pub fn f(x: f64) -> f64 { x.log10() }\n' > "$tmp/src/c.rs"
  expect_fail "the thin-shell check" check_thin_shells "$tmp/src/c.rs"
  seq 1 $((max_lines + 1)) | sed 's/^/\/\/ /' > "$tmp/src/long.rs"
  expect_fail "the file-size check" check_file_sizes "$tmp/src"
  { seq 1 10 | sed 's/^/\/\/ /'; echo '#[cfg(test)]'; seq 1 $((max_lines + 1)) | sed 's/^/\/\/ /'; } > "$tmp/src/long.rs"
  if ! check_file_sizes "$tmp/src"; then echo "self-test: the file-size check counted a test module" >&2; ok=0; fi
  rm "$tmp/src/long.rs"
  printf '# Architecture\ncrates/hdnf-core\n' > "$tmp/ARCH.md"
  expect_fail "the code-map check" check_code_map "$tmp/ARCH.md" hdnf-core hdnf-http
  if [ "$ok" -ne 1 ]; then exit 1; fi
  echo "check-invariants: self-test ok (every check fails on its planted violation)" >&2
}

self_test
if [ "${1:-}" = "--self-test" ]; then exit 0; fi

fail=0
# 1. The domain crates stay light: no async runtime, HTTP, ONNX, recording, WASM bindings,
#    training, plotting or store.
heavy='^(tokio|axum|hyper|tower|tower-http|tract-onnx|tract-core|rerun|re_sdk|wasm-bindgen|candle-core|utoipa|rusqlite|redb|plotters)$'
for crate in "${domain_crates[@]}"; do
  check_no_deps "a light domain" "$crate" "$heavy" || fail=1
done
# 1b. Inference does not pull in training.
check_no_deps "inference without training" hdnf-policy '^candle-' || fail=1
# 1c. The service links no research tooling (training, plotting, progress bars, experiments),
#     and neither does the serve-only binary (`--no-default-features`).
research='^(candle-core|candle-nn|plotters|indicatif|hdnf-train|hdnf-plot|hdnf-lab)$'
check_no_deps "a service without research tooling" hdnf-http "$research" || fail=1
check_no_deps "a serve-only binary" hdnf "$research" --no-default-features || fail=1
# 2. The domain crates do no IO.
check_no_io "$clock_file" "${domain_src[@]}" || fail=1
# 3. The shells are thin.
check_thin_shells wasm-core/src server/src crates/hdnf-http/src || fail=1
# 4. The WASM bindings use exactly the wasm-bindgen whose CLI scripts/setup-wasm.sh installs.
if ! grep -qE '^wasm-bindgen = "=[0-9.]+"' wasm-core/Cargo.toml; then
  echo "invariant broken: wasm-bindgen is not pinned with = in wasm-core/Cargo.toml" >&2
  fail=1
fi
# 5. No file is too big to hold in one head.
check_file_sizes crates server wasm-core || fail=1
# 6. The code map is complete.
mapfile -t names < <(code_map_names)
check_code_map ARCHITECTURE.md "${names[@]}" || fail=1

if [ "$fail" -ne 0 ]; then exit 1; fi
echo "invariants hold: light and IO-free domain crates, inference without training, a service and a serve-only binary without research tooling, thin shells, wasm-bindgen pinned, files of at most $max_lines lines (tests aside), a complete code map (${#names[@]} names)"
