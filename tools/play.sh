#!/bin/sh
# play.sh — the README's play command: installs missing build packages (as
# root; otherwise prints the command), builds, and plays the release. On a
# machine without a display it films the intro instead: a 1280x720, 30 fps
# video with its sound and a contact sheet, and says where they are.
set -eu
cd "$(dirname "$0")/.."
sh tools/deps.sh play
make -s all >/dev/null
if [ -n "${DISPLAY:-}" ] || [ -n "${WAYLAND_DISPLAY:-}" ]; then
    exec build/missing-mesh
fi
echo "no display here: filming the intro instead (this takes a few minutes on a CPU)"
build/missing-mesh-dev --contact-sheet build/missing-mesh-contact-sheet.png
build/missing-mesh-dev --capture build/missing-mesh.mp4 --size 1280x720 --fps 30
echo "wrote build/missing-mesh.mp4 and build/missing-mesh-contact-sheet.png"
