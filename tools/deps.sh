#!/bin/sh
# deps.sh [play|test] — makes sure the Debian/Ubuntu packages the build
# needs are installed. As root it installs what is missing; otherwise it
# prints the exact command and fails.
set -eu
# Building and playing: compiler, SDL2, GL/EGL headers, Mesa (llvmpipe where
# there is no GPU), xz for the packer, stb for PNG writing in the dev build,
# ffmpeg to film the intro where there is no display.
PLAY_PACKAGES="gcc make pkgconf libc6-dev libsdl2-dev libgl-dev libegl-dev libegl-mesa0 libgl1-mesa-dri xz-utils libstb-dev ffmpeg"
# Testing adds the unit-test library, a virtual X server for the release's
# window, the GLSL reference validator, dash, GIMP's gradients and unshare;
# Xlib lets the quit test press keys and close the window.
TEST_PACKAGES="$PLAY_PACKAGES libcmocka-dev xvfb xauth glslang-tools dash gimp-data util-linux libx11-dev"
# The Windows release and its tests: the cross compiler, Wine to run it,
# UPX (from bookworm-backports) to pack it, and xdotool to type into its
# window (ffmpeg, already here, takes its screenshots).
WINDOWS_PACKAGES="mingw-w64 wine wine64 upx-ucl xdotool"
TEST_PACKAGES="$TEST_PACKAGES $WINDOWS_PACKAGES"
# The web release and its tests: Emscripten, zopfli for its data file,
# Chromium's headless shell (software WebGL2); Node and npm come with it
# or were there already (a machine with another Node keeps its own).
WEB_PACKAGES="emscripten zopfli terser chromium-headless-shell"
TEST_PACKAGES="$TEST_PACKAGES $WEB_PACKAGES"

case "${1:-play}" in
play) wanted=$PLAY_PACKAGES ;;
test) wanted=$TEST_PACKAGES ;;
*) echo "usage: deps.sh [play|test]" >&2; exit 2 ;;
esac

missing=""
for package in $wanted; do
    status=$(dpkg-query -W -f='${Status}' "$package" 2>/dev/null || true)
    case "$status" in
    *" installed") ;;
    *) missing="$missing $package" ;;
    esac
done
command -v npm >/dev/null 2>&1 || [ "${1:-play}" = play ] || missing="$missing npm"

# The browser driver: puppeteer-core from npm into tools/web/node_modules
# (git-ignored), with Debian's Chromium instead of a downloaded one.
web_driver() {
    [ "${1:-play}" = test ] || return 0
    [ -d "$(dirname "$0")/web/node_modules/puppeteer-core" ] && return 0
    (cd "$(dirname "$0")/web" && PUPPETEER_SKIP_DOWNLOAD=1 npm install --no-audit --no-fund --no-package-lock)
}

[ -z "$missing" ] && { web_driver "${1:-play}"; exit 0; }

if [ "$(id -u)" = 0 ]; then
    echo "installing:$missing"
    # upx-ucl is only in the backports suite.
    case "$missing" in *upx-ucl*) sh "$(dirname "$0")/apt_backports.sh" ;; esac
    apt-get update
    DEBIAN_FRONTEND=noninteractive apt-get install -y $missing
    web_driver "${1:-play}"
else
    echo "missing packages; install them with:" >&2
    echo "  sudo apt-get install -y$missing" >&2
    exit 1
fi
