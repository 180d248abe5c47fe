#!/usr/bin/env bash
# Rewrites python/ffs/replay/vendor/three.min.js, the viewer library that every replay page
# inlines (docs/replay.md): three.js from npm, pinned, bundled with all its exports into one
# classic script (global THREE) and minified by esbuild, pinned too. Needs node and npm; the
# project's setup does not, since the bundle is checked in.
#
#     bash scripts/vendor_three.sh
set -euo pipefail
cd "$(dirname "$0")/.."
THREE_VERSION=0.188.0
ESBUILD_VERSION=0.28.2
out=python/ffs/replay/vendor
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
(
  cd "$work"
  npm init -y >/dev/null
  npm install --no-audit --no-fund --silent "three@$THREE_VERSION" "esbuild@$ESBUILD_VERSION"
  echo "export * from 'three';" > entry.js
  npx esbuild entry.js --bundle --minify --format=iife --global-name=THREE --legal-comments=none \
    --banner:js="/* three.js $THREE_VERSION (MIT licence: LICENSE.three), all exports, bundled by esbuild $ESBUILD_VERSION: global THREE */" \
    --outfile=three.min.js
)
cp "$work/three.min.js" "$out/three.min.js"
cp "$work/node_modules/three/LICENSE" "$out/LICENSE.three"
sha256sum "$out/three.min.js"
