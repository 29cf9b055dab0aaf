#!/bin/sh
# Missing Mesh: this script is followed by the LZMA-compressed program.
# It unpacks the program into a fresh temporary file, runs it, removes it and
# exits with its status. pack.sh strips these comments and fills in @SKIP@,
# the line where the compressed data starts. Written for any POSIX sh (dash).
u=lzcat
command -v lzcat >/dev/null || u="xz -dc"
# Directories that can be written may still forbid running programs (a
# noexec /tmp); the program answers a probe run, and a refusal to execute
# (status 126) moves on to the next candidate.
for d in "${XDG_RUNTIME_DIR:-/-}" "${TMPDIR:-/-}" /tmp /var/tmp /dev/shm "${HOME:-/-}" .; do
f=$(mktemp "$d/missing-mesh.XXXXXX" 2>/dev/null) || continue
trap 'rm -f "$f"' 0
if tail -n +@SKIP@ "$0" | $u @XZ_FORMAT@ >"$f" && chmod 700 "$f"; then
MM_PROBE=1 "$f" 2>/dev/null
if [ $? != 126 ]; then
# Run in the background so a SIGTERM or SIGINT sent to this script reaches
# the program (a shell runs traps only after its foreground job ends).
"$f" "$@" &
p=$!
trap 'kill $p 2>/dev/null' 1 2 15
while :; do
wait $p
s=$?
kill -0 $p 2>/dev/null || break
done
rm -f "$f"
exit $s
fi
fi
rm -f "$f"
done
echo "missing-mesh: no temporary directory to unpack into that allows running programs" >&2
exit 1
