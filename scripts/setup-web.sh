#!/usr/bin/env bash
# Installs what the web front-end's build and browser tests need: the npm packages of web/
# (exactly as package-lock.json pins them) and, for tests/browser/, Debian's Chromium.
# Idempotent: does nothing when both are already there and up to date.
set -euo pipefail
cd "$(dirname "$0")/.."

if [ ! -x /usr/bin/chromium ]; then
  echo "setup-web.sh: installing chromium (apt)" >&2
  export DEBIAN_FRONTEND=noninteractive
  sudo_cmd=()
  [ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
  "${sudo_cmd[@]}" apt-get update -qq
  "${sudo_cmd[@]}" apt-get install -y -qq chromium fonts-dejavu-core >/dev/null
fi

# npm ci when node_modules is missing or older than the lock file.
if [ ! -d web/node_modules ] || [ web/package-lock.json -nt web/node_modules/.package-lock.json ] \
   || [ ! -f web/node_modules/.package-lock.json ]; then
  echo "setup-web.sh: npm ci in web/" >&2
  (cd web && npm ci --no-audit --no-fund --loglevel=error)
fi
