#!/usr/bin/env bash
# CLI contract: exit codes, messages, and that a failed run writes nothing. TAP output.
# Usage: test_cli.sh TLDROPT_EXE SOURCE_ROOT
set -u
exe=$(realpath "$1")
root=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
n=0
fails=0
msg() { head -c 200 "$1" | tr '\n' ' '; }
ok() { n=$((n + 1)); if [ "$1" -eq 0 ]; then echo "ok $n - $2"; else echo "not ok $n - $2"; fails=$((fails + 1)); fi; }

"$exe" --help >"$tmp/help" 2>&1; rc=$?
ok $(( rc != 0 )) "--help exits 0"
grep -q "exit status" "$tmp/help"; ok $? "--help documents the exit codes"
"$exe" --version | grep -q "^tldropt [0-9]"; ok $? "--version prints the version"
"$exe" frobnicate >/dev/null 2>&1; rc=$?; ok $(( rc != 2 )) "unknown command exits 2 (got $rc)"
"$exe" solve >/dev/null 2>&1; rc=$?; ok $(( rc != 2 )) "solve without FILE exits 2 (got $rc)"

# A bad file: FILE:LINE:COL on stderr, exit 2, nothing written.
cat >"$tmp/bad.yaml" <<'YAML'
name: bad
robot:
  radius: 0.4
  mass: -3
  inertia: 1.6
task:
  type: roll
  distance: 1.0
limits:
  max_force: 10.0
YAML
"$exe" solve "$tmp/bad.yaml" -o "$tmp/out-bad" >"$tmp/stdout" 2>"$tmp/stderr"; rc=$?
ok $(( rc != 2 )) "bad mass exits 2 (got $rc)"
grep -q "bad.yaml:4:[0-9]*: .*mass" "$tmp/stderr"; ok $? "message is FILE:LINE:COL and names the key: $(msg "$tmp/stderr")"
[ ! -e "$tmp/out-bad" ]; ok $? "a refused file writes nothing"

"$exe" solve "$tmp/does-not-exist.yaml" >/dev/null 2>&1; rc=$?; ok $(( rc != 3 )) "missing file exits 3 (got $rc)"

# check prints the defaulted problem, which loads back.
"$exe" check "$root/problems/roll-ideal.yaml" >"$tmp/checked.yaml" 2>"$tmp/stderr"; rc=$?
ok $(( rc != 0 )) "check problems/roll-ideal.yaml exits 0 (got $rc)"
grep -q "gravity" "$tmp/checked.yaml"; ok $? "check prints defaulted keys"
"$exe" check "$tmp/checked.yaml" >/dev/null 2>&1; ok $? "check's output is itself a valid problem file"
# a scheduled climb: check prints the statics and the derived contact order, rolling then pivoting, one phase each
"$exe" check "$root/problems/climb-scheduled.yaml" >"$tmp/checked-climb.yaml" 2>"$tmp/stderr"; rc=$?
ok $(( rc != 0 )) "check problems/climb-scheduled.yaml exits 0 (got $rc)"
grep -q "^# contact schedule (derived), one phase each: none (roll) | 0 (roll) | 9 (roll) | none (roll) | none (pivot) | 9 (pivot) | none (pivot)$" "$tmp/checked-climb.yaml"
ok $? "check prints the derived climb schedule: $(grep '^# contact schedule' "$tmp/checked-climb.yaml")"
grep -q "^#   at onset" "$tmp/checked-climb.yaml"; ok $? "check prints the climb statics"
"$exe" check "$tmp/checked-climb.yaml" >/dev/null 2>&1; ok $? "check's output of a scheduled climb is itself a valid problem file"

# A good solve writes both files atomically (no temporaries left).
"$exe" solve "$root/problems/roll-ideal.yaml" -o "$tmp/out" >"$tmp/stdout" 2>"$tmp/stderr"; rc=$?
ok $(( rc != 0 )) "solve problems/roll-ideal.yaml exits 0 (got $rc; $(msg "$tmp/stderr"))"
[ -s "$tmp/out/schedule.csv" ] && [ -s "$tmp/out/summary.json" ]; ok $? "schedule.csv and summary.json written"
grep -q "</svg>" "$tmp/out/schedule.svg"; ok $? "schedule.svg written and complete"
head -1 "$tmp/out/schedule.csv" | grep -q "^t \[s\],phase,x \[m\],v \[m/s\],F \[N\]"; ok $? "CSV header has units"
grep -q '"status": "solved"' "$tmp/out/summary.json"; ok $? "summary.json says solved"
for key in objective final_time iterations intervals solve_seconds; do
    grep -q "\"$key\": " "$tmp/out/summary.json"; ok $? "summary.json has $key"
done
[ -z "$(ls "$tmp/out" | grep tmp)" ]; ok $? "no temporary files left"
rows=$(( $(wc -l <"$tmp/out/schedule.csv") - 1 )); ok $(( rows != 101 )) "101 schedule rows for N = 100 trapezoid (got $rows)"

# A solve that cannot converge (max_iter 1) exits 1 and writes nothing.
sed 's/^transcription:/solver:\n  max_iter: 1\ntranscription:/' "$root/problems/roll-ideal.yaml" >"$tmp/short.yaml"
"$exe" solve "$tmp/short.yaml" -o "$tmp/out-short" >/dev/null 2>"$tmp/stderr"; rc=$?
ok $(( rc != 1 )) "iteration limit exits 1 (got $rc; $(msg "$tmp/stderr"))"
[ ! -e "$tmp/out-short" ]; ok $? "a failed solve writes nothing"

# An ipopt.opt in the working directory must not change results.
mkdir "$tmp/cwd" && printf 'max_iter 0\ntol 1e-1\n' >"$tmp/cwd/ipopt.opt"
(cd "$tmp/cwd" && "$exe" solve "$root/problems/roll-ideal.yaml" -o "$tmp/out-opt" >/dev/null 2>&1); rc=$?
ok $(( rc != 0 )) "an ipopt.opt in the cwd is ignored (exit $rc)"
a=$(grep '^  "objective":' "$tmp/out/summary.json"); b=$(grep '^  "objective":' "$tmp/out-opt/summary.json" 2>/dev/null)
[ "$a" = "$b" ]; ok $? "same objective with and without ipopt.opt ($a / $b)"

# The limited-memory Hessian stays selectable and reaches the same optimum; --progress prints iteration lines.
sed 's/^transcription:/solver:\n  hessian: limited-memory\ntranscription:/' "$root/problems/roll-ideal.yaml" >"$tmp/lbfgs.yaml"
"$exe" solve "$tmp/lbfgs.yaml" -o "$tmp/out-lbfgs" --progress >/dev/null 2>"$tmp/progress"; rc=$?
ok $(( rc != 0 )) "solver.hessian: limited-memory solves roll.yaml (exit $rc)"
c=$(grep '^  "objective":' "$tmp/out-lbfgs/summary.json" 2>/dev/null | tr -dc '0-9.')
awk -v c="$c" 'BEGIN { exit !(c > 3.7419 && c < 3.7422) }'; ok $? "limited-memory optimum matches the exact-Hessian one (3.74203 s; got $c)"
grep -q "^iter .*objective .*inf_pr .*inf_du" "$tmp/progress"; ok $? "--progress prints one line per iteration on stderr"

# A rod problem writes the rod report and its plots (leverage.yaml solves in about a second).
"$exe" solve "$root/problems/leverage.yaml" -o "$tmp/lev" >/dev/null 2>"$tmp/stderr"; rc=$?
ok $(( rc != 0 )) "solve problems/leverage.yaml exits 0 (got $rc; $(msg "$tmp/stderr"))"
for f in roll.svg rods.svg support.svg motion.svg reference.json; do
    [ -s "$tmp/lev/$f" ]; ok $? "rod results include $f"
done
grep -q '"constraint_margins"' "$tmp/lev/summary.json" && grep -q '"contacts_s"' "$tmp/lev/summary.json"
ok $? "summary.json has constraint margins and per-rod contact intervals"
if grep -q '"solve_seconds"' "$tmp/lev/reference.json"; then ok 1 "reference.json has no timings"; else ok 0 "reference.json has no timings"; fi

# Where the CPU time went: summary.json's timing parts are each >= 0 and add up to no more than the process's CPU
# time; --timing prints them with the result files' writing, which summary.json (written by it) cannot hold.
/usr/bin/python3 - "$tmp/lev/summary.json" <<'PY'
import json, sys
t = json.load(open(sys.argv[1]))["timing"]
parts = ["startup_cpu_s", "load_cpu_s", "task_cpu_s", "solve_cpu_s", "pipeline_other_cpu_s", "export_cpu_s",
         "verification_cpu_s"]
assert all(t[k] >= 0 for k in parts + ["callbacks_cpu_s", "tool_cpu_s"]), t
assert t["solve_cpu_s"] > 0 and t["verification_cpu_s"] > 0 and t["export_cpu_s"] > 0 and t["startup_cpu_s"] > 0, t
assert sum(t[k] for k in parts) <= t["process_cpu_s"] + 1e-3, t
assert abs(t["tool_cpu_s"] - (t["process_cpu_s"] - t["solve_cpu_s"] - t["verification_cpu_s"])) < 1e-6, t
PY
ok $? "summary.json timing: start-up, problem file, task, solves, rest of the pipeline, export, verification"
"$exe" solve "$root/problems/roll-ideal.yaml" -o "$tmp/timed" --timing >"$tmp/timed.out" 2>&1; rc=$?
grep -q "^timing (CPU s): start-up [0-9.]* .*Ipopt [0-9.]* (of which our callbacks [0-9.]*).*result files [0-9.]*; process [0-9.]*$" "$tmp/timed.out"
ok $(( rc != 0 || $? != 0 )) "solve --timing prints the split of the process's CPU time (exit $rc)"

# Between the points: every quantity above refine_tol is named (the CLI's lines) and summary.json lists the violated
# quantities worst first. leverage.yaml unrefined has three above 5e-5 (clear_9, eom_theta on both sides) and more than
# 12 above 1e-8 (rod extensions and speeds, 5e-8 to 9e-8 beyond their bounds).
sed -e 's/^  refine_passes: .*/  refine_passes: 0\n  refine_tol: 1e-8/' "$root/problems/leverage.yaml" >"$tmp/lev0.yaml"
"$exe" solve "$tmp/lev0.yaml" -o "$tmp/lev0" --no-verify >"$tmp/lev0.out" 2>"$tmp/stderr"; rc=$?
ok $(( rc != 0 )) "unrefined leverage.yaml exits 0 (got $rc; $(msg "$tmp/stderr"))"
grep -q "^between the points .*output clear_9 below its lower bound" "$tmp/lev0.out" &&
    grep -q "^  also above refine_tol = 1e-08: output eom_theta above its upper bound .* at .* s; output eom_theta below its lower bound .*; and at least 7 more (summary.json between_points.quantities)$" "$tmp/lev0.out"
ok $? "the worst and the other quantities above refine_tol are printed: $(grep -A1 '^between the points' "$tmp/lev0.out" | tr '\n' ' ')"
/usr/bin/python3 - "$tmp/lev0/summary.json" <<'PY'
import json, sys
b = json.load(open(sys.argv[1]))["between_points"]
q = b["quantities"]
assert q and q[0]["what"] == b["where"] and q[0]["worst"] == b["worst"], (q[:1], b["where"], b["worst"])
assert all(q[i]["worst"] >= q[i + 1]["worst"] for i in range(len(q) - 1)), q
assert len({e["what"] for e in q}) == len(q) <= 12, q
assert sum(e["worst"] > 5e-5 for e in q) == 3 and len(q) == 12 and q[-1]["worst"] > 1e-8, q
PY
ok $? "summary.json between_points.quantities: the worst first, sorted, distinct, three above 5e-5, 12 in all"

# Results are one set: a folder that held another problem's results holds no stale file afterwards (V5), and a run
# that fails leaves the old set exactly as it was.
"$exe" solve "$root/problems/roll-ideal.yaml" -o "$tmp/set" >/dev/null 2>&1
"$exe" solve "$root/problems/leverage.yaml" -o "$tmp/set" >/dev/null 2>&1; rc=$?
[ "$rc" -eq 0 ] && [ ! -e "$tmp/set/schedule.svg" ] && [ -s "$tmp/set/rods.svg" ]
ok $? "solving leverage into roll-ideal's folder leaves no stale schedule.svg (exit $rc)"
before=$(cd "$tmp/set" && ls -A | sort | tr '\n' ' '; cat reference.json)
"$exe" solve "$tmp/short.yaml" -o "$tmp/set" >/dev/null 2>&1; rc=$?
after=$(cd "$tmp/set" && ls -A | sort | tr '\n' ' '; cat reference.json)
[ "$rc" -eq 1 ] && [ "$before" = "$after" ]; ok $? "a failed solve leaves the old set untouched (exit $rc)"
[ -z "$(ls -A "$tmp" | grep '\.tmp-\|\.old-')" ]; ok $? "no temporary directories left beside the sets"

# A folder that is not a result set is never replaced; an over-long -o is refused before anything is created (V4).
mkdir "$tmp/mine" && echo keep >"$tmp/mine/notes.txt"
"$exe" solve "$root/problems/roll-ideal.yaml" -o "$tmp/mine" >/dev/null 2>"$tmp/stderr"; rc=$?
[ "$rc" -eq 2 ] && [ "$(cat "$tmp/mine/notes.txt")" = keep ]; ok $? "a non-result folder as -o is refused, exit 2: $(msg "$tmp/stderr")"
long="$tmp/$(printf 'd%.0s' $(seq 1 200))/$(printf 'e%.0s' $(seq 1 4000))"
"$exe" solve "$root/problems/roll-ideal.yaml" -o "$long" >/dev/null 2>"$tmp/stderr"; rc=$?
[ "$rc" -eq 2 ] && [ ! -e "$tmp/$(printf 'd%.0s' $(seq 1 200))" ]; ok $? "-o of 4200 characters: exit 2, nothing created ($(msg "$tmp/stderr"))"

# Two solves into one folder at once: the folder ends as one complete solo result.
"$exe" solve "$root/problems/roll-ideal.yaml" -o "$tmp/solo" >/dev/null 2>&1
"$exe" solve "$root/problems/roll-ideal.yaml" -o "$tmp/race" >/dev/null 2>&1 &
pid=$!
"$exe" solve "$root/problems/roll-ideal.yaml" -o "$tmp/race" >/dev/null 2>&1; rc1=$?
wait "$pid"; rc2=$?
[ "$rc1" -eq 0 ] && [ "$rc2" -eq 0 ] && [ "$(cd "$tmp/race" && ls -A | sort)" = "$(cd "$tmp/solo" && ls -A | sort)" ] &&
    cmp -s "$tmp/race/reference.json" "$tmp/solo/reference.json" && cmp -s "$tmp/race/schedule.csv" "$tmp/solo/schedule.csv"
ok $? "two concurrent solves into one folder: it holds one complete solo result"

# The firmware export: solve writes it beside the schedule; `export` rebuilds it from the stored schedule.csv exactly.
for f in schedule_leverage.h setpoints.csv setpoints.json; do
    [ -s "$tmp/lev/$f" ]; ok $? "solve wrote $f"
done
"$exe" export "$root/problems/leverage.yaml" --schedule "$tmp/lev" -o "$tmp/fw" >/dev/null 2>"$tmp/stderr"; rc=$?
ok $(( rc != 0 )) "export from the stored schedule exits 0 ($(msg "$tmp/stderr"))"
cmp -s "$tmp/lev/setpoints.csv" "$tmp/fw/setpoints.csv" && cmp -s "$tmp/lev/schedule_leverage.h" "$tmp/fw/schedule_leverage.h"
ok $? "export from schedule.csv gives the solve's tables byte for byte"
"$exe" export "$root/problems/leverage.yaml" --schedule "$tmp/lev" -o "$tmp/fw3" --rate 3 >/dev/null 2>"$tmp/stderr"; rc=$?
[ "$rc" -eq 1 ] && grep -q "try a rate >=" "$tmp/stderr" && [ ! -e "$tmp/fw3" ]
ok $? "a rate too low for the schedule is refused, exit 1, nothing written ($(msg "$tmp/stderr"))"
"$exe" export "$root/problems/leverage.yaml" --schedule "$tmp/lev" --format xml >/dev/null 2>&1; rc=$?
ok $(( rc != 2 )) "an unknown --format exits 2 (got $rc)"
"$exe" export "$root/problems/roll-ideal.yaml" --schedule "$tmp/out" >/dev/null 2>&1; rc=$?
ok $(( rc != 2 )) "export of a rod-less problem exits 2 (got $rc)"

# The verification: solve replays the rod schedule through the plant and says so; simulate replays a stored schedule,
# and a spread gives byte-identical files for one or two worker processes.
grep -q '"verdict": "' "$tmp/lev/summary.json" && [ -s "$tmp/lev/simulation.csv" ] && grep -q "</svg>" "$tmp/lev/verify.svg"
ok $? "solve wrote the verification (summary.json verdict, simulation.csv, verify.svg)"
"$exe" simulate "$root/problems/leverage.yaml" --schedule "$tmp/lev" -o "$tmp/sim1" --spread friction=0.1,mass=0.05 --samples 4 --jobs 1 >"$tmp/simout" 2>&1; rc=$?
grep -q "spread: [0-9]* of 4 samples verified" "$tmp/simout"; ok $(( rc != 0 || $? != 0 )) "simulate with a spread of 4 samples exits 0 and reports it ($(msg "$tmp/simout"))"
"$exe" simulate "$root/problems/leverage.yaml" --schedule "$tmp/lev" -o "$tmp/sim2" --spread friction=0.1,mass=0.05 --samples 4 --jobs 2 >/dev/null 2>&1
cmp -s "$tmp/sim1/spread.csv" "$tmp/sim2/spread.csv" && cmp -s "$tmp/sim1/simulation.csv" "$tmp/sim2/simulation.csv" &&
    [ "$(grep -v cpu_s "$tmp/sim1/summary.json")" = "$(grep -v cpu_s "$tmp/sim2/summary.json")" ]
ok $? "the same seed gives byte-identical outputs with 1 and 2 jobs (summary.json: all but its CPU timings)"
"$exe" simulate "$root/problems/leverage.yaml" --schedule "$tmp/lev" --spread friction=2 >/dev/null 2>&1; rc=$?
ok $(( rc != 2 )) "a spread fraction of 2 exits 2 (got $rc)"

# Interrupted solves (roll.yaml takes many seconds): SIGINT stops Ipopt at its next iteration, exit 130 with a message,
# nothing written and no temporary folder left; SIGTERM the same with exit 143. An existing result set stays as it was.
mkdir -p "$tmp/sig" && cp -r "$tmp/lev" "$tmp/sig/kept"
for sig in INT TERM; do
    timeout --preserve-status -s "$sig" 2 "$exe" solve "$root/problems/roll.yaml" -o "$tmp/sig/kept" >/dev/null 2>"$tmp/stderr"; rc=$?
    want=$([ "$sig" = INT ] && echo 130 || echo 143)
    [ "$rc" -eq "$want" ] && grep -q "roll: .* (SIG$sig) during homotopy step .*, iteration [0-9]*; nothing written" "$tmp/stderr" &&
        diff -r "$tmp/lev" "$tmp/sig/kept" >/dev/null && [ "$(ls -A "$tmp/sig")" = kept ]
    ok $? "SIG$sig during a solve: exit $rc (want $want), the old set untouched, no temporaries ($(msg "$tmp/stderr"))"
done
# On a terminal a solve that takes more than a second shows where it is on one updating line; in scripts it does not.
script -qec "timeout --preserve-status -s INT 3 '$exe' solve '$root/problems/roll.yaml' -o '$tmp/sig/tty'" "$tmp/typescript" >/dev/null 2>&1
grep -q $'\r\033\[Kroll: homotopy step 1 of 5, iteration [0-9]* (constraint violation' "$tmp/typescript"
ok $? "on a terminal: a status line with the homotopy step and the iteration"
timeout --preserve-status -s INT 3 "$exe" solve "$root/problems/roll.yaml" -o "$tmp/sig/notty" >/dev/null 2>"$tmp/stderr"
! grep -q $'\r' "$tmp/stderr"; ok $? "not on a terminal: no status line"

# solver.ipopt: an option Ipopt does not know is refused at its FILE:LINE:COL by check and by solve; a good one is used.
sed 's/^transcription:/solver:\n  ipopt:\n    mu_strategy: adaptive\n    no_such_option: 3\ntranscription:/' "$root/problems/roll-ideal.yaml" >"$tmp/ipopt_bad.yaml"
line=$(grep -n "no_such_option" "$tmp/ipopt_bad.yaml" | cut -d: -f1)
for cmd in check solve; do
    if [ "$cmd" = check ]; then "$exe" check "$tmp/ipopt_bad.yaml" >/dev/null 2>"$tmp/stderr"
    else "$exe" solve "$tmp/ipopt_bad.yaml" -o "$tmp/ipopt_out" >/dev/null 2>"$tmp/stderr"; fi
    grep -q "ipopt_bad.yaml:$line:21: solver.ipopt: .*no_such_option" "$tmp/stderr" && [ ! -e "$tmp/ipopt_out" ]
    ok $? "$cmd refuses an unknown Ipopt option at its position ($(msg "$tmp/stderr"))"
done
sed 's/^transcription:/solver:\n  ipopt:\n    mu_strategy: adaptive\ntranscription:/' "$root/problems/roll-ideal.yaml" >"$tmp/ipopt_good.yaml"
"$exe" solve "$tmp/ipopt_good.yaml" -o "$tmp/ipopt_good" >/dev/null 2>"$tmp/stderr"; rc=$?
ok $(( rc != 0 )) "a valid solver.ipopt option solves ($(msg "$tmp/stderr"))"

echo "1..$n"
[ "$fails" -eq 0 ]
