#!/usr/bin/env bash
# Screenshot an objr MCAP in the prebuilt Foxglove Studio 1.48 web app (npm @foxglove/studio-base),
# in headless Debian chromium (docs/foxglove/README.md).
# usage: bash scripts/foxglove-shot/run.sh MCAP OUT.png [SEEK_SECONDS] [LAYOUT.json]
#   env WAIT_MS: how long the app gets to load and draw (default 60000; a Plot panel of a long
#   trial needs more on two cores). PROBLEMS=1 shows the data source's Problems tab.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
command -v chromium >/dev/null || { apt-get update -q && apt-get install -y -q chromium; }
if [ ! -d "$here/node_modules/@foxglove/studio-base/assets" ]; then
  (cd "$here" && npm install --no-audit --no-fund)
fi
WAIT_MS="${WAIT_MS:-60000}" node "$here/shot.js" "$@"
