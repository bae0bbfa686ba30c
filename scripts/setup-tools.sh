#!/usr/bin/env bash
# Installs the test tools that are not Rust crates into a virtual environment outside the clone
# (pinned): schemathesis (API fuzzing against the OpenAPI document), rerun-sdk (its `rerun`
# CLI verifies the .rrd recordings), prometheus-client (its parser checks `/metrics`), and
# geojson, shapely and pyproj (they check the GeoJSON export). Prints the venv's bin directory.
set -euo pipefail
tools="${HDNF_TOOLS:-${HOME:-/root}/.cache/hdnf-tools}"
venv="$tools/venv"
want="schemathesis==4.32.5 rerun-sdk==0.36.3 prometheus-client==0.21.1 geojson==3.3.0 shapely==2.2.0 pyproj==3.7.2"
stamp="$venv/.installed"
if [ ! -x "$venv/bin/python" ]; then
  python3 -m venv "$venv" >&2
fi
if [ ! -f "$stamp" ] || [ "$(cat "$stamp")" != "$want" ]; then
  "$venv/bin/python" -m pip install --quiet --disable-pip-version-check $want >&2
  echo "$want" > "$stamp"
fi
echo "$venv/bin"
