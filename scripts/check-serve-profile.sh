#!/usr/bin/env bash
# The serve profile (Cargo.toml, `[profile.serve]`: what `scripts/run.sh` builds) plans as the
# release build does: every deployer on the paper's five configurations, seed 0, gives the
# same plan from both binaries, the timings aside. Builds what is missing.
#   scripts/check-serve-profile.sh [SERVE_BINARY [RELEASE_BINARY]]
set -euo pipefail
cd "$(dirname "$0")/.."
target_dir=$(cargo metadata --format-version 1 --no-deps | python3 -c 'import json,sys; print(json.load(sys.stdin)["target_directory"])')
serve=${1:-$target_dir/serve/hdnf}
release=${2:-$target_dir/release/hdnf}
[ -x "$serve" ] || cargo build --profile serve --locked --bin hdnf --no-default-features
[ -x "$release" ] || cargo build --release --locked --bin hdnf
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
deployers=$("$release" deployers | cut -f1 | grep -v '^test_' || true)
[ -n "$deployers" ] || { echo "check-serve-profile: no deployers listed" >&2; exit 1; }
n=0
for cfg in 3000:15 3500:20 4000:25 4500:30 5000:35; do
  area=${cfg%:*}; bs=${cfg#*:}
  "$release" scenario --area "$area" --tasks 30 --max-bs "$bs" --seed 0 > "$tmp/s.json"
  for d in $deployers; do
    "$serve" plan --scenario "$tmp/s.json" --deployer "$d" > "$tmp/a.json" 2>/dev/null
    "$release" plan --scenario "$tmp/s.json" --deployer "$d" > "$tmp/b.json" 2>/dev/null
    python3 - "$tmp/a.json" "$tmp/b.json" "$area" "$d" <<'PY'
import json, sys
a, b = (json.load(open(p)) for p in sys.argv[1:3])
ms = [r.pop("timings_ms", {}).get("total", 0.0) for r in (a, b)]
with open(sys.argv[1] + ".ms", "a") as f:
    f.write(f"{ms[0]} {ms[1]}\n")
if a != b:
    sys.exit(f"check-serve-profile: {sys.argv[4]} at {sys.argv[3]} m plans differently in the serve profile")
PY
    n=$((n + 1))
  done
done
python3 - "$tmp/a.json.ms" <<'PY'
import statistics, sys
pairs = [tuple(map(float, l.split())) for l in open(sys.argv[1])]
ratio = statistics.median(a / b for a, b in pairs if b > 0)
print(f"check-serve-profile: plan time, serve / release build: median ratio {ratio:.2f} over {len(pairs)} plans "
      f"(total {sum(a for a, _ in pairs) / 1000:.1f} s against {sum(b for _, b in pairs) / 1000:.1f} s)")
PY
echo "check-serve-profile: $n plans (every deployer, five configurations, seed 0) identical in the serve and release builds, timings aside"
