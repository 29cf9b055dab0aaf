#!/bin/sh
# Missing Mesh: this script is followed by the LZMA-compressed program.
# It unpacks the program into a fresh temporary file and execs it: no shell
# is left behind to outlive it, and the program removes its own file as its
# first act (the file's name comes in MM_UNPACKED), so nothing stays in the
# temporary directory however the process ends. pack.sh strips these
# comments and fills in @SKIP@, the line where the compressed data starts.
# Written for any POSIX sh (dash).
u=lzcat
command -v lzcat >/dev/null || u="xz -dc"
command -v ${u%% *} >/dev/null || { echo "missing-mesh: xz is not installed (it unpacks the intro; Debian/Ubuntu: apt-get install xz-utils)" >&2; exit 1; }
# Directories that can be written may still forbid running programs (a
# noexec /tmp); the program answers a probe run, and a refusal to execute
# (status 126) moves on to the next candidate.
for d in "${XDG_RUNTIME_DIR:-/-}" "${TMPDIR:-/-}" /tmp /var/tmp /dev/shm "${HOME:-/-}" .; do
f=$(mktemp "$d/missing-mesh.XXXXXX" 2>/dev/null) || continue
# Until the exec the file is the stub's to remove, on a signal too.
trap 'rm -f "$f"' 0
trap 'exit 1' 1 2 3 15
if tail -n +@SKIP@ "$0" | $u >"$f" && chmod 700 "$f"; then
MM_PROBE=1 "$f" 2>/dev/null
s=$?
# 127: the dynamic loader found the program but not a library it needs.
if [ $s = 127 ]; then
echo "missing-mesh: the SDL2 library (libSDL2-2.0.so.0) is not installed (Debian/Ubuntu: apt-get install libsdl2-2.0-0)" >&2
exit 1
fi
if [ $s != 126 ]; then
trap - 0 1 2 3 15
MM_UNPACKED=$f exec "$f" "$@"
fi
fi
rm -f "$f"
done
echo "missing-mesh: no temporary directory to unpack into that allows running programs" >&2
exit 1
