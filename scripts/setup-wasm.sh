#!/usr/bin/env bash
# Installs what the WASM build needs, pinned, outside the clone: the wasm32 target (rustup) and
# wasm-bindgen-cli at exactly the version of the `wasm-bindgen` crate in Cargo.lock (the CLI and
# the crate must match). Built from crates.io with cargo; no prebuilt binaries are downloaded.
# Prints the directory holding `wasm-bindgen` and `wasm-bindgen-test-runner`.
set -euo pipefail
cd "$(dirname "$0")/.."
tools="${HDNF_TOOLS:-${HOME:-/root}/.cache/hdnf-tools}"
version=$(awk '/^name = "wasm-bindgen"$/{getline; gsub(/[" ]/, ""); sub("version=", ""); print; exit}' Cargo.lock)
[ -n "$version" ] || { echo "setup-wasm.sh: no wasm-bindgen in Cargo.lock" >&2; exit 1; }
root="$tools/wasm-bindgen-$version"
if ! rustup target list --installed 2>/dev/null | grep -qx wasm32-unknown-unknown; then
  rustup target add wasm32-unknown-unknown >&2
fi
if [ ! -x "$root/bin/wasm-bindgen" ] || ! "$root/bin/wasm-bindgen" --version 2>/dev/null | grep -q " $version"; then
  # Not --locked: the CLI's own lock names a release this registry lacks.
  # Its own target dir, so a cached CARGO_TARGET_DIR of the project is not disturbed.
  CARGO_TARGET_DIR="$tools/wasm-bindgen-build" cargo install --quiet wasm-bindgen-cli --version "$version" --root "$root" >&2
fi
echo "$root/bin"
