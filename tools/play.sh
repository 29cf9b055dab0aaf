#!/bin/sh
# play.sh — the README's play command: installs missing build packages (as
# root; otherwise prints the command), builds, and plays the release. On a
# machine without a display it renders a still instead and says how to make
# more.
set -eu
cd "$(dirname "$0")/.."
sh tools/deps.sh play
make -s all >/dev/null
if [ -n "${DISPLAY:-}" ] || [ -n "${WAYLAND_DISPLAY:-}" ]; then
    exec build/missing-mesh
fi
build/missing-mesh-dev --still 86 --out build/missing-mesh-still.png
echo "no display here: wrote a still to build/missing-mesh-still.png; render others with build/missing-mesh-dev --still SECONDS --out FILE.png (build/missing-mesh-dev --timeline lists the beats)"
