#!/usr/bin/env bash
# Rebuild three.bundle.js, the part of three.js the viewer's page inlines (src/view.rs), from the
# versions package.json pins. Run from anywhere; needs node and npm (the registry only).
set -euo pipefail
cd "$(dirname "$0")"
npm ci --no-audit --no-fund --silent 2>/dev/null || npm install --no-audit --no-fund --silent
version=$(node -p 'JSON.parse(require("fs").readFileSync("node_modules/three/package.json", "utf8")).version')
{
  echo "/* three.js ${version} (threejs.org), MIT licence: see LICENSE-three. Bundled by src/viewer/bundle.sh. */"
  npx esbuild entry.js --bundle --format=iife --global-name=THREE --minify --legal-comments=none --target=es2020
} > three.bundle.js
cp node_modules/three/LICENSE LICENSE-three
wc -c three.bundle.js
