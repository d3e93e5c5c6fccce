#!/usr/bin/env bash
# The README's screenshot of the installed extension in a real Blender 4.x window: Debian 13's
# Blender 4.3 in its root (tools/debian_roots.txt: blender13), on a virtual X screen, with the
# extension zip from the build installed through Blender's extension machinery.
#   tools/extension_screenshot.sh [OUTPUT.png]       (default docs/extension.png)
set -euo pipefail
cd "$(dirname "$0")/.."
if [ "${1:-}" != --inside-root ]; then
  zip=$(cd build/extension && ls sphere_meshes-*-linux_x64.zip)
  exec bash tools/in_debian_root.sh blender13 --bind "$PWD:/spheremesh" -- \
    bash /spheremesh/tools/extension_screenshot.sh --inside-root "build/extension/$zip" "${1:-docs/extension.png}"
fi
zip=$2 output=$3
screen=$(mktemp -d)
exec 3>"$screen/display"
Xvfb -displayfd 3 -fbdir "$screen" -screen 0 1600x1000x24 -nolisten tcp >/dev/null 2>&1 &
xvfb=$!
trap 'kill $xvfb; rm -rf "$screen"' EXIT
for _ in $(seq 50); do [ -s "$screen/display" ] && break; sleep 0.1; done
DISPLAY=:$(cat "$screen/display") SPHEREMESH_XVFB_SCREEN="$screen/Xvfb_screen0" \
  blender --factory-startup --enable-event-simulate --window-geometry 0 0 1600 1000 \
  --python-exit-code 1 --python tools/addon_panel_screenshot.py -- "$output" --extension "$zip"
