#!/usr/bin/env bash
# `tldropt sweep` through the built CLI, on the ideal pusher: shards 0/2 and 1/2 (run at the same time into one
# folder) plus collect give the unsharded run's sweep.csv (CPU seconds aside); usage errors exit 2; the progress line
# appears on a terminal only; collect refuses a folder that holds no sweep; `sweep slurm` prints where its scripts
# went. TAP output.
# Usage: test_sweep_cli.sh TLDROPT SOURCE_ROOT
set -u
exe=$(realpath "$1")
root=$(realpath "$2")
tmp=$(mktemp -d "${TMPDIR:-/tmp}/tldr-sweep-cli-XXXXXX")
trap 'rm -rf "$tmp"' EXIT
n=0
fails=0
ok() { n=$((n + 1)); if [ "$1" -eq 0 ]; then echo "ok $n - $2"; else echo "not ok $n - $2"; fails=$((fails + 1)); fi; }
msg() { head -c 300 "$1" | tr '\n' ' '; }
nocpu() { sed 's/,[^,]*$//' "$1"; }

cat >"$tmp/shards.yaml" <<YAML
name: shards
base: $root/problems/roll-ideal.yaml
overrides:
  horizon: 20
  transcription.intervals: 30
axes:
  robot.mass: [10, 20, 30]
  limits.max_force: [0.1, 10, 20]   # 0.1 N cannot roll 1 m within 20 s: those points do not converge
YAML

"$exe" sweep run "$tmp/shards.yaml" -j 2 -o "$tmp/whole" >"$tmp/out" 2>"$tmp/err"; rc=$?
ok $rc "sweep run exits 0 with failed points in it ($(msg "$tmp/err"))"
grep -q "9 points: 6 solved" "$tmp/out"; ok $? "it reports 6 of 9 solved: $(msg "$tmp/out")"
grep -q "points per minute at -j 2" "$tmp/out"; ok $? "it reports the points per minute"
[ -s "$tmp/whole/sweep.csv" ] && [ -s "$tmp/whole/summary.json" ] && grep -q "</svg>" "$tmp/whole/map.svg"
ok $? "an unsharded run writes sweep.csv, summary.json and map.svg"
[ "$(wc -l <"$tmp/whole/sweep.csv")" -eq 10 ]; ok $? "sweep.csv: a header and 9 rows"
! grep -q "points done" "$tmp/err"; ok $? "no progress line when stderr is not a terminal"

"$exe" sweep run "$tmp/shards.yaml" -j 1 -o "$tmp/sharded" --shard 0/2 >"$tmp/out0" 2>"$tmp/err0" &
p0=$!
"$exe" sweep run "$tmp/shards.yaml" -j 1 -o "$tmp/sharded" --shard 1/2 >"$tmp/out1" 2>"$tmp/err1" &
p1=$!
wait $p0; rc0=$?
wait $p1; rc1=$?
ok $((rc0 + rc1)) "shards 0/2 and 1/2 run at the same time into one folder ($(msg "$tmp/err0") $(msg "$tmp/err1"))"
grep -q "5 points in the shard" "$tmp/out0" && grep -q "4 points in the shard" "$tmp/out1"
ok $? "shard 0/2 has points 0, 2, 4, 6, 8 and shard 1/2 the other 4"
[ ! -e "$tmp/sharded/sweep.csv" ]; ok $? "a shard leaves sweep.csv to collect"
"$exe" sweep collect "$tmp/sharded" >"$tmp/outc" 2>"$tmp/errc"; rc=$?
ok $rc "sweep collect exits 0 ($(msg "$tmp/errc"))"
[ "$(nocpu "$tmp/whole/sweep.csv")" = "$(nocpu "$tmp/sharded/sweep.csv")" ]
ok $? "shards + collect give the unsharded sweep.csv (CPU seconds aside)"
cmp -s "$tmp/whole/points/plan.json" "$tmp/sharded/points/plan.json"; ok $? "and the same plan"
"$exe" sweep run "$tmp/shards.yaml" -o "$tmp/whole" >"$tmp/out" 2>&1
grep -q "9 done before; solved 0 now" "$tmp/out"; ok $? "a rerun of a finished sweep solves nothing: $(msg "$tmp/out")"

# the progress line, on a pseudo-terminal (script(1) from util-linux)
if command -v script >/dev/null 2>&1; then
    script -qec "'$exe' sweep run '$tmp/shards.yaml' -j 2 -o '$tmp/tty' >/dev/null" /dev/null >"$tmp/tty.txt" 2>&1
    grep -q "points done" "$tmp/tty.txt"; ok $? "on a terminal: a progress line (points done / total)"
else
    n=$((n + 1)); echo "ok $n # SKIP script(1) is not installed: no pseudo-terminal for the progress line"
fi

# usage
s=$tmp/shards.yaml
for args in "sweep" "sweep frobnicate x" "sweep run" "sweep run $s -j 0" "sweep run $s -j x" \
    "sweep run $tmp/shards.yaml --shard 2/2" "sweep run $tmp/shards.yaml --shard 1" "sweep collect" \
    "sweep collect $tmp/a $tmp/b" "sweep run $tmp/shards.yaml --tasks 3" "sweep slurm $tmp/shards.yaml --shard 0/2"; do
    # shellcheck disable=SC2086
    "$exe" $args >/dev/null 2>"$tmp/err"; rc=$?
    ok $((rc != 2)) "tldropt $args: exit 2 ($rc; $(msg "$tmp/err"))"
done
mkdir "$tmp/foreign" && echo mine >"$tmp/foreign/notes.txt"
"$exe" sweep collect "$tmp/foreign" >/dev/null 2>"$tmp/err"; rc=$?
ok $((rc != 2)) "collect of a folder without a sweep exits 2: $(msg "$tmp/err")"
"$exe" sweep run "$tmp/shards.yaml" -o "$tmp/foreign" >/dev/null 2>"$tmp/err"; rc=$?
[ $rc -eq 2 ] && [ ! -e "$tmp/foreign/points" ]; ok $? "run into a folder with other files exits 2, writes nothing"
"$exe" sweep run "$tmp/missing.yaml" >/dev/null 2>"$tmp/err"; rc=$?
ok $((rc != 3)) "a missing sweep file exits 3 ($rc)"

(cd "$tmp" && "$exe" sweep slurm shards.yaml --tasks 2 >"$tmp/out" 2>"$tmp/err"); rc=$?
[ $rc -eq 0 ] && [ -x "$tmp/results/shards/slurm/submit.sh" ] && grep -q "2 array tasks" "$tmp/out"
ok $? "sweep slurm writes results/<name>/slurm/ by default ($(msg "$tmp/err"))"
grep -q "^#SBATCH --output=$tmp/results/shards/slurm-logs/" "$tmp/results/shards/slurm/array.sbatch"
ok $? "with absolute paths in the scripts"
"$exe" --help | grep -q "sweep run SWEEP"; ok $? "--help documents sweep"

echo "1..$n"
[ "$fails" -eq 0 ]
