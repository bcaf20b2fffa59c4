#!/usr/bin/env bash
# Development-time build of the console's page script (npm and network needed here only):
# bundles src/main.js with three.js into ../static/console.js, minified.  The bundle is
# committed; nothing is fetched at run time.  node_modules stays outside the repository.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
work="${CONSOLE_BUILD_DIR:-/tmp/uavgent-console-web}"
mkdir -p "$work"
cp "$here/package.json" "$here/package-lock.json" "$work/"
(cd "$work" && npm ci --no-audit --no-fund --silent)
rm -rf "$work/src" && cp -r "$here/src" "$work/src"
(cd "$work" && npx esbuild src/main.js --bundle --minify --format=iife --target=es2020 \
  --legal-comments=eof --outfile="$here/../static/console.js")
ls -l "$here/../static/console.js"
