#!/bin/sh
# Missing Mesh: this script is followed by the LZMA-compressed program.
# It unpacks the program into a fresh temporary file, opens it, removes its
# name and execs it through the open descriptor (/dev/fd/3): no shell is
# left behind to outlive the program, and nothing stays in the temporary
# directory however the process ends. pack.sh strips these comments and the
# indentation and fills in @SKIP@, the line where the compressed data starts,
# and @XZ_FORMAT@, the options that read it. Written for any POSIX sh (dash),
# and short: every byte here is a byte of the 64 KiB (no blank around | && ||
# ; where the shell needs none).
# e MESSAGE: the one line of a failure, and status 1; m WHAT PACKAGE: WHAT
# is missing.
e(){ echo "missing-mesh: $*" >&2;exit 1;}
m(){ e "$1 is not installed (Debian/Ubuntu: apt-get install $2)";}
# xz reads standard input and writes standard output when given no file.
command -v xz >/dev/null||m xz xz-utils
# Until the exec the unpacked file is the stub's to remove, on a signal too
# (exec itself leaves no trap behind, and one that fails exits through the
# EXIT trap).
f=
trap 'rm -f "$f"' 0
for n in 1 2 3 15;do trap "exit $((128+n))" $n;done
# Directories that can be written may still forbid running programs (a
# noexec /tmp); the program answers a probe run, and a refusal to execute
# (status 126) moves on to the next candidate (the next exec 3< replaces
# the descriptor).
for d in "${XDG_RUNTIME_DIR:-/-}" "${TMPDIR:-/-}" /tmp /var/tmp /dev/shm "${HOME:-/-}" .;do
    f=$(mktemp "$d/missing-mesh.XXXXXX" 2>/dev/null)||continue
    if tail -n +@SKIP@ "$0"|xz -d @XZ_FORMAT@ >"$f"&&chmod 700 "$f"&&exec 3<"$f";then
        # Without /dev/fd (no /proc) the program runs by its name, which then stays.
        p=/dev/fd/3
        [ -e $p ]||p=$f
        MM_PROBE=1 "$p" 2>/dev/null
        # 127: the dynamic loader found the program but not a library it needs.
        case $? in
        127)m SDL2 libsdl2-2.0-0;;
        126);;
        *)[ "$p" = "$f" ]||rm -f "$f"
        exec "$p" "$@"
        esac
    fi
    rm -f "$f"
done
e "no temporary directory to unpack into that allows running programs"
