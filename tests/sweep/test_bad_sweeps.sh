#!/usr/bin/env bash
# The bad-sweep catalogue (bad/expected.txt) through the built CLI: one TAP test per file, plus one that every
# bad/*.yaml is listed. Usage: test_bad_sweeps.sh TLDROPT
set -u
if [ $# -ne 1 ] || [ ! -x "$1" ]; then
    echo "not ok 1 - usage: test_bad_sweeps.sh TLDROPT (got '${1:-}')"
    echo "1..1"
    exit 1
fi
exe=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
here=$(cd "$(dirname "$0")" && pwd)
scratch=$(mktemp -d "${TMPDIR:-/tmp}/tldr-bad-sweeps-XXXXXX")
trap 'rm -rf "$scratch"' EXIT
cd "$scratch" || exit 1
# the messages name the files as given: bad/x.yaml, and bases as bad/../data/y.yaml
ln -s "$here/bad" bad
ln -s "$here/data" data
n=0
failed=0
while IFS= read -r line; do
    case "$line" in '' | '#'*) continue ;; esac
    path=${line%% *}
    rest=${line#* }
    code=${rest%% *}
    want=${rest#* }
    out_dir="$scratch/out-$n"
    out=$(timeout 20 "$exe" sweep run "$path" -o "$out_dir" 2>"$scratch/stderr")
    rc=$?
    first=$(head -n 1 "$scratch/stderr")
    got=${first#tldropt: }
    n=$((n + 1))
    if [ "$rc" = "$code" ] && [ -z "$out" ] && [ ! -e "$out_dir" ] && [ "${got:0:${#want}}" = "$want" ]; then
        echo "ok $n - $path: exit $code, ${want//#/}"
    else
        failed=$((failed + 1))
        echo "not ok $n - $path: exit $code, ${want//#/}"
        echo "# got exit $rc, stderr: ${first//#/}"
        [ -e "$out_dir" ] && echo "# $out_dir was created"
    fi
done <"$here/bad/expected.txt"
missing=0
for f in "$here"/bad/*.yaml; do
    b=bad/$(basename "$f")
    grep -q "^$b " "$here/bad/expected.txt" || { missing=1; echo "# $b is not listed"; }
done
n=$((n + 1))
if [ "$missing" = 0 ]; then
    echo "ok $n - every bad/*.yaml is listed in expected.txt"
else
    failed=$((failed + 1))
    echo "not ok $n - every bad/*.yaml is listed in expected.txt"
fi
echo "1..$n"
[ "$failed" = 0 ]
