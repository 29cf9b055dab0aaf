#!/bin/sh
# Missing Mesh: this script is followed by the LZMA-compressed program.
# It unpacks the program into a fresh temporary file, opens it, removes its
# name and execs it through the open descriptor (/dev/fd/3): no shell is
# left behind to outlive the program, and nothing stays in the temporary
# directory however the process ends. pack.sh strips these comments and
# fills in @SKIP@, the line where the compressed data starts. Written for
# any POSIX sh (dash).
u=lzcat
command -v lzcat >/dev/null || u="xz -dc"
command -v ${u%% *} >/dev/null || { echo "missing-mesh: xz is not installed (it unpacks the intro; Debian/Ubuntu: apt-get install xz-utils)" >&2; exit 1; }
# Until the exec the unpacked file is the stub's to remove, on a signal too.
f=
trap 'rm -f "$f"' 0
for n in 1 2 3 15; do trap "exit $((128 + n))" $n; done
# Directories that can be written may still forbid running programs (a
# noexec /tmp); the program answers a probe run, and a refusal to execute
# (status 126) moves on to the next candidate.
for d in "${XDG_RUNTIME_DIR:-/-}" "${TMPDIR:-/-}" /tmp /var/tmp /dev/shm "${HOME:-/-}" .; do
f=$(mktemp "$d/missing-mesh.XXXXXX" 2>/dev/null) || continue
if tail -n +@SKIP@ "$0" | $u @XZ_FORMAT@ >"$f" && chmod 700 "$f" && exec 3<"$f"; then
# Without /dev/fd (no /proc) the program runs by its name, which then stays.
p=/dev/fd/3
[ -e $p ] || p="$f"
MM_PROBE=1 "$p" 2>/dev/null
s=$?
# 127: the dynamic loader found the program but not a library it needs.
if [ $s = 127 ]; then
echo "missing-mesh: the SDL2 library (libSDL2-2.0.so.0) is not installed (Debian/Ubuntu: apt-get install libsdl2-2.0-0)" >&2
exit 1
fi
if [ $s != 126 ]; then
[ "$p" = "$f" ] || rm -f "$f"
trap - 0 1 2 3 15
exec "$p" "$@"
fi
exec 3<&-
fi
rm -f "$f"
done
echo "missing-mesh: no temporary directory to unpack into that allows running programs" >&2
exit 1
