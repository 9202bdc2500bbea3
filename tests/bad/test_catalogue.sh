#!/usr/bin/env bash
# The bad-input catalogue through the built CLI. For each line "PATH CODE MESSAGE-PREFIX" of expected.txt,
# `tldropt check PATH` must exit with CODE, print nothing on stdout, and print a first stderr line
# "tldropt: MESSAGE..." that starts with MESSAGE-PREFIX. Every bad/*.yaml must be listed. The gen/ inputs (fifo,
# devices, socket, huge file, missing file, directory) are made here, in a scratch directory, at test time.
# Usage: test_catalogue.sh TLDROPT      (TAP on stdout)
set -u
if [ $# -ne 1 ] || [ ! -x "$1" ]; then
    echo "not ok 1 - usage: test_catalogue.sh TLDROPT (got '${1:-}')"
    echo "1..1"
    exit 1
fi
exe=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
here=$(cd "$(dirname "$0")" && pwd)
scratch=$(mktemp -d "${TMPDIR:-/tmp}/tldr-bad-XXXXXX")
trap 'rm -rf "$scratch"' EXIT
cd "$scratch" || exit 1
ln -s "$here" bad
mkdir gen gen/directory.yaml
mkfifo gen/fifo.yaml
ln -s /dev/zero gen/dev-zero.yaml
ln -s /dev/null gen/dev-null.yaml
python3 -c 'import socket, sys; socket.socket(socket.AF_UNIX).bind(sys.argv[1])' gen/socket.yaml 2>/dev/null
# 17 MiB, one byte over the 16 MiB limit would do; a comment line so that only the size is wrong
{ printf '# '; head -c $((17 * 1024 * 1024)) /dev/zero | tr '\0' 'x'; printf '\n'; } > gen/huge.yaml

n=0
failed=0
report() { # PASS DESCRIPTION [DIAGNOSTIC...]
    local pass=$1 desc=${2//#/}
    shift 2
    n=$((n + 1))
    if [ "$pass" = 1 ]; then echo "ok $n - $desc"; else failed=$((failed + 1)); echo "not ok $n - $desc"; fi
    for d in "$@"; do [ "$pass" = 1 ] || echo "# $d"; done
}

while IFS= read -r line; do
    case "$line" in '' | '#'*) continue ;; esac
    path=${line%% *}
    rest=${line#* }
    code=${rest%% *}
    want=${rest#* }
    if [ "$path" != gen/missing.yaml ] && [ ! -e "$path" ]; then
        n=$((n + 1))
        echo "ok $n # SKIP $path could not be made on this machine"
        continue
    fi
    out=$(timeout 10 "$exe" check "$path" 2>"$scratch/stderr")
    rc=$?
    first=$(head -n 1 "$scratch/stderr")
    got=${first#tldropt: }
    pass=0
    [ "$rc" = "$code" ] && [ -z "$out" ] && [ "${got:0:${#want}}" = "$want" ] && pass=1
    report "$pass" "$path: exit $code, $want" "got exit $rc, stderr: $first" "stdout: ${out:0:200}"
done <"$here/expected.txt"

for f in "$here"/*.yaml; do
    b=bad/$(basename "$f")
    grep -q "^$b " "$here/expected.txt" && continue
    report 0 "$b is listed in expected.txt" "add a line: $b CODE MESSAGE-PREFIX"
done
listed=$(grep -c '^bad/' "$here/expected.txt")
report "$([ "$listed" -ge 60 ] && echo 1 || echo 0)" "the catalogue holds at least 60 files in bad/ ($listed)"
echo "1..$n"
[ "$failed" = 0 ]
