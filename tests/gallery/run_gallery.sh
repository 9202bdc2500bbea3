#!/usr/bin/env bash
# A climb gallery: every case of a case file solved from scratch, its outcome checked against the table. TAP output.
# Usage: run_gallery.sh TLDROPT_EXE SOURCE_ROOT CASE_FILE [NAME...]   (names: run only those cases)
# The case file's `template` line picks the robot's limits and the solve (problem_implicit, problem_scheduled below).
set -u
exe=$1
root=$2
cases=$3
shift 3
only=" $* "
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
n=0
fail=0
nsolved=0   # solved cases, and how many of them the plant's replay verifies (reported, not asserted: docs/simulation.md)
nverified=0
ok() { n=$((n + 1)); if [ "$1" -eq 0 ]; then echo "ok $n - $2"; else echo "not ok $n - $2"; fail=1; fi; }

# problem text for one case; $1 name, $2 gravity, $3 rods, $4 stroke, $5 step height, $6 max force, $7 distance to
# the edge (0: starting at rest against it), $8 rod speed, $9 rod acceleration
common() {
    cat <<YAML
name: $1
robot:
  radius: 0.4
  mass: 25.0
  inertia: 1.6
  rods: {count: $3, stroke: $4, max_force: $6, moving_mass: 0.1, max_speed: $8, max_accel: $9, phase: $phase}
world:
  gravity: $2
  friction: {sphere: 0.5, tip: 0.0, edge: 0.9}
task:
  type: climb
  step_height: $5
  step_distance: $7
objective: min_time
horizon: 60.0
YAML
}

# contact-implicit, every limit at its default, rods at phase 0, 20 intervals per phase
problem_implicit() {
    phase=0
    common "$@"
    printf 'transcription:\n  intervals: 20\n'
}

# problems/climb-scheduled.yaml's choices: the order of pushes derived and fixed, 10 intervals per phase, the rods
# between two feet (phase 2/K), the margins and touch-downs of that file
problem_scheduled() {
    phase=$(awk -v k="$3" 'BEGIN { printf "%.4f", 2.0 / k }')
    common "$@"
    cat <<YAML
transcription:
  intervals: 10
limits:
  friction_margin: 0.3
  touchdown_time: 0.3
  speed_margin: 0.3
  pivot_land_first: true
contact:
  sequencing: scheduled
solver:
  tol: 1.0e-7
YAML
}

template=$(sed -n 's/^template \([a-z]*\).*/\1/p' "$root/tests/gallery/$cases" | head -1)
case "$template" in
implicit|scheduled) ;;
*) echo "Bail out! $cases: no 'template implicit' or 'template scheduled' line"; exit 1 ;;
esac
problem() { "problem_$template" "$@"; }

while read -r name g rods stroke ratio factor speed accel expect rest; do
    case "$name" in ''|'#'*|template) continue ;; esac
    [ "$only" != "  " ] && [[ "$only" != *" $name "* ]] && continue
    distance=0.2
    [ "${rest:-}" = rest ] && distance=0
    h=$(awk -v s="$stroke" -v r="$ratio" 'BEGIN { printf "%.4g", s * r }')
    # the quasi-static onset force, from check with a force far above it
    problem "$name" "$g" "$rods" "$stroke" "$h" 10000 "$distance" "$speed" "$accel" > "$work/$name-probe.yaml"
    onset=$("$exe" check "$work/$name-probe.yaml" 2>&1 | sed -n 's/.*at onset.*needs \([0-9.]*\) N.*/\1/p' | head -1)
    if [ -n "$onset" ]; then
        force=$(awk -v f="$onset" -v k="$factor" 'BEGIN { printf "%.1f", f * k }')
    else
        onset=none
        force=50
    fi
    problem "$name" "$g" "$rods" "$stroke" "$h" "$force" "$distance" "$speed" "$accel" > "$work/$name.yaml"
    "$exe" solve "$work/$name.yaml" -o "$work/$name" > "$work/$name.out" 2> "$work/$name.err"
    rc=$?
    msg=$(grep '^tldropt: ' "$work/$name.err" | grep -v '^tldropt: warning: ' | tail -1 | cut -c10-)
    case "$expect" in
    solved|verified)
        verdict=$(sed -n 's/^verification[^:]*: //p' "$work/$name.out" | head -1)
        between=$(sed -n 's/^between the points[^:]*: worst violation \([^ ]*\).*/\1/p' "$work/$name.out" | head -1)
        line=$(grep -m1 ": solved\|: acceptable" "$work/$name.out")
        ok $((rc != 0)) "$name (h $h m, onset $onset N, max_force $force N): solved (exit $rc${msg:+: $msg})"
        # verified: the replay through the plant must verify the schedule as well (solved: reported only)
        if [ "$expect" = verified ]; then
            replayed=1
            [ "$verdict" = verified ] && replayed=0
            ok $replayed "$name: the plant's replay verifies it (${verdict:-no verdict})"
        fi
        echo "# $name: ${line#*: } | between the points $between of scale | plant: $verdict"
        [ $rc -eq 0 ] && nsolved=$((nsolved + 1))
        [ "$verdict" = verified ] && nverified=$((nverified + 1))
        ;;
    refused)
        # refused before the solve: no Ipopt iterations, the message carries a force or a length
        iters=$(grep -c "iterations" "$work/$name.err")
        ok $((rc != 1 || iters != 0)) "$name (h $h m, onset $onset N, max_force $force N): refused before the solve: $msg"
        ;;
    diagnosed)
        named=$(grep -c "Most violated at the last iterate: " "$work/$name.err")
        ok $((rc != 1 || named == 0)) "$name (h $h m, onset $onset N, max_force $force N): not solved, diagnosed: $msg"
        ;;
    *)
        ok 1 "$name: unknown outcome '$expect'"
        ;;
    esac
done < "$root/tests/gallery/$cases"
echo "# the plant verifies $nverified of the $nsolved solved cases"
echo "1..$n"
exit $fail
