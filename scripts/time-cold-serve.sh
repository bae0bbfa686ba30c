#!/usr/bin/env bash
# How long a newcomer waits: `scripts/run.sh` on a fresh machine, measured here with an empty
# cargo home (no registry, no downloaded crates) and an empty target dir, until the page answers.
# The toolchain itself (rustup) is kept. Prints the seconds; the README quotes the result.
#   scripts/time-cold-serve.sh [PORT]
# With HDNF_KEEP_BIN=FILE the serve-only binary it built is copied to FILE (to compare its plans
# with a release build's: scripts/check-serve-profile.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
port=${1:-18099}
scratch=$(mktemp -d)
cleanup() {
  [ -n "${pid:-}" ] && kill "$pid" 2>/dev/null || true
  pkill -f "$scratch/target/serve/hdnf" 2>/dev/null || true
  rm -rf "$scratch"
}
trap cleanup EXIT
mkdir -p "$scratch/cargo-home"
# The cargo and rustc proxies of the toolchain; nothing else of the warm cargo home.
ln -s "${CARGO_HOME:-$HOME/.cargo}/bin" "$scratch/cargo-home/bin"
export CARGO_HOME="$scratch/cargo-home" CARGO_TARGET_DIR="$scratch/target"
t0=$(date +%s)
# The build first, with cargo's timings (which crates the wait is spent on), then run.sh, which
# finds it built; the time is counted from the first step to the page's answer.
cargo build --profile serve --locked --quiet --bin hdnf --no-default-features --timings > "$scratch/build.log" 2>&1 \
  || { tail -20 "$scratch/build.log" >&2; exit 1; }
scripts/run.sh --addr "127.0.0.1:$port" --data "$scratch/data" > "$scratch/serve.log" 2>&1 &
pid=$!
until curl -sf "http://127.0.0.1:$port/" > /dev/null; do
  if ! kill -0 "$pid" 2>/dev/null; then
    tail -20 "$scratch/serve.log" >&2
    echo "time-cold-serve.sh: scripts/run.sh exited before the page answered" >&2
    exit 1
  fi
  sleep 2
done
t1=$(date +%s)
if [ -n "${HDNF_KEEP_BIN:-}" ]; then cp "$scratch/target/serve/hdnf" "$HDNF_KEEP_BIN"; fi
python3 - "$scratch/target/cargo-timings/cargo-timing.html" <<'PY'
import json, re, sys
html = open(sys.argv[1]).read()
units = json.loads(re.search(r"const UNIT_DATA = (\[.*?\]);", html, re.S).group(1))
total = sum(u["duration"] for u in units)
print(f"compile time summed over {len(units)} units: {total:.0f} s (on parallel cores); the longest:")
by = {}
for u in units:
    by[u["name"]] = by.get(u["name"], 0.0) + u["duration"]
for name, d in sorted(by.items(), key=lambda kv: -kv[1])[:10]:
    print(f"  {name:28s} {d:6.1f} s  {100 * d / total:4.1f} %")
PY
echo "scripts/run.sh on empty caches: the page answered after $((t1 - t0)) s ($(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//'))"
