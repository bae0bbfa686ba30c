#!/usr/bin/env bash
# Vendors the Swagger UI assets (npm swagger-ui-dist, pinned) into static/vendor/swagger-ui so
# that /api/v1/docs works offline. The assets are committed; run this only to update them.
set -euo pipefail
cd "$(dirname "$0")/.."
version=5.36.0
tmp=$(mktemp -d)
(cd "$tmp" && npm pack "swagger-ui-dist@$version" >/dev/null && tar xzf "swagger-ui-dist-$version.tgz")
mkdir -p static/vendor/swagger-ui
cp "$tmp/package/swagger-ui-bundle.js" "$tmp/package/swagger-ui.css" "$tmp/package/LICENSE" static/vendor/swagger-ui/
echo "$version" > static/vendor/swagger-ui/VERSION
rm -rf "$tmp"
