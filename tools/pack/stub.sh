#!/bin/sh
# Missing Mesh: this script is followed by the unpacker (a small program of
# its own, tools/pack/cm/cm_unpack.c) and the compressed program. It copies
# the unpacker and the stream behind it to a temporary file, which the
# unpacker reads on its standard input to write the program into a fresh
# temporary file; it opens that, removes its name and execs it through the
# open descriptor (/dev/fd/3): no shell is left behind to outlive the
# program, and nothing stays in the temporary directory however the process
# ends. pack.sh strips these comments and the indentation and fills in
# @SKIP@, the byte where the unpacker starts. Written for any POSIX sh (dash),
# and short: every byte here is a byte of the 64 KiB (no blank around | && ||
# ; where the shell needs none).
# e MESSAGE: the one line of a failure, and status 1; m WHAT PACKAGE: WHAT
# is missing.
e(){ echo "missing-mesh: $*" >&2;exit 1;}
m(){ e "$1 is not installed (Debian/Ubuntu: apt-get install $2)";}
# Until the exec the unpacked files are the stub's to remove, on a signal
# too (exec itself leaves no trap behind, and one that fails exits through
# the EXIT trap); the unpacker is "$f"u, beside the program. mktemp makes
# "$f" alone; noclobber (set -C) makes "$f"u fail where something, a link
# laid for it included, is already there (>| writes the program into "$f").
set -C
f=
trap 'rm -f "$f" "$f"u' 0
for n in 1 2 3 15;do trap "exit $((128+n))" $n;done
# Directories that can be written may still forbid running programs (a
# noexec /tmp): where the unpacker cannot run (status 126, its message
# silenced), the loop moves on to the next candidate. The program answers a
# probe run (a later exec 3< would replace the descriptor).
for d in "${XDG_RUNTIME_DIR:-/-}" "${TMPDIR:-/-}" /tmp /var/tmp /dev/shm "${HOME:-/-}" .;do
    f=$(mktemp "$d/missing-mesh.XXXXXX" 2>/dev/null)||continue
    if tail -c +@SKIP@ "$0">"$f"u&&chmod 700 "$f"u&&"$f"u<"$f"u>|"$f" 2>/dev/null&&chmod 700 "$f"&&exec 3<"$f";then
        rm -f "$f"u
        # Without /dev/fd (no /proc) the program runs by its name, which then stays.
        p=/dev/fd/3
        [ -e $p ]||p=$f
        MM_PROBE=1 "$p" 2>/dev/null
        # 127: the dynamic loader found the program but not a library it needs.
        case $? in
        127)m SDL2 libsdl2-2.0-0;;
        *)[ "$p" = "$f" ]||rm -f "$f"
        exec "$p" "$@"
        esac
    # 3: the unpacker found the stream cut short or grown (2 is the shell's
    # own, for a redirection that failed).
    else [ $? != 3 ]||e "the file is damaged (download it again)"
    fi
    rm -f "$f" "$f"u
done
e "no temporary directory to unpack into that allows running programs"
