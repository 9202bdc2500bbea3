#!/usr/bin/env bash
# A real scheduler: a one-node Slurm cluster on localhost (tests/sweep/slurm/README.md) runs the job array that
# `tldropt sweep slurm` writes for a small ideal-pusher sweep, then its collect job (afterok); the collected
# sweep.csv equals an unsharded run's (CPU seconds aside). Where the daemons cannot start here, a TAP SKIP says why
# and the same generated scripts run task by task through GNU parallel instead. TAP output.
# Usage: test_slurm.sh TLDROPT SOURCE_ROOT
set -u
exe=$(realpath "$1")
root=$(realpath "$2")
here=$(cd "$(dirname "$0")" && pwd)
tmp=$(mktemp -d "${TMPDIR:-/tmp}/tldr-slurm-XXXXXX")
n=0
fails=0
ok() { n=$((n + 1)); if [ "$1" -eq 0 ]; then echo "ok $n - $2"; else echo "not ok $n - $2"; fails=$((fails + 1)); fi; }
diag() { sed 's/^/# /' | head -n "${2:-5}"; }
nocpu() { sed 's/,[^,]*$//' "$1"; }

munged_pid=
ctld_up=0
running() { # PIDFILE: its process exists and is not a zombie (daemons reparented to a pid 1 that does not reap)
    local s
    [ -e "$1" ] || return 1
    s=$(ps -o stat= -p "$(cat "$1")" 2>/dev/null)
    [ -n "$s" ] && [ "${s#Z}" = "$s" ]
}
cleanup() {
    if [ "$ctld_up" = 1 ]; then
        scontrol shutdown >/dev/null 2>&1
        for _ in $(seq 100); do
            running "$tmp/slurmctld.pid" || running "$tmp/slurmd.pid" || break
            sleep 0.1
        done
    fi
    [ -n "$munged_pid" ] && kill "$munged_pid" 2>/dev/null
    for _ in 1 2 3 4 5; do rm -rf "$tmp" 2>/dev/null && break; sleep 0.2; done
}
trap cleanup EXIT

cat >"$tmp/cluster.yaml" <<YAML
name: cluster
base: $root/problems/roll-ideal.yaml
overrides:
  horizon: 20
  transcription.intervals: 30
axes:
  robot.mass: [10, 20, 30]
  limits.max_force: [5, 10, 20]
YAML
tasks=3
"$exe" sweep run "$tmp/cluster.yaml" -j 2 -o "$tmp/direct" >/dev/null 2>"$tmp/err"
ok $? "the unsharded reference run"
"$exe" sweep slurm "$tmp/cluster.yaml" --tasks $tasks -o "$tmp/cluster" >"$tmp/out" 2>"$tmp/err"
ok $? "sweep slurm writes the scripts: $(head -c 200 "$tmp/out")"
scripts=$tmp/cluster/slurm
grep -q "^#SBATCH --array=0-$((tasks - 1))$" "$scripts/array.sbatch" && \
    grep -q -- '--shard "$SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT"' "$scripts/array.sbatch"
ok $? "array.sbatch: --array=0-$((tasks - 1)), each task a shard"

# ---- the cluster --------------------------------------------------------------------------------------------------
why=
[ "$(id -u)" = 0 ] || why="not root (slurmd runs jobs as root here)"
for c in munged slurmctld slurmd sbatch scontrol sinfo; do
    [ -z "$why" ] && ! command -v "$c" >/dev/null 2>&1 && why="$c is not installed (apt-get install slurm-wlm munge)"
done
free_port() { # a port nobody listens on
    local p
    for _ in $(seq 50); do
        p=$((20000 + RANDOM % 20000))
        (exec 3<>"/dev/tcp/127.0.0.1/$p") 2>/dev/null || { echo "$p"; return; }
    done
    echo 0
}
if [ -z "$why" ]; then
    mkdir -p "$tmp/state" "$tmp/spool"
    head -c 1024 /dev/urandom >"$tmp/munge.key" && chmod 600 "$tmp/munge.key"
    munged -f --socket="$tmp/munge.socket" --key-file="$tmp/munge.key" --pid-file="$tmp/munged.pid" \
        --log-file="$tmp/munged.log" --seed-file="$tmp/munged.seed" >"$tmp/munged.out" 2>&1 || \
        why="munged did not start: $(tail -n 1 "$tmp/munged.out" "$tmp/munged.log" 2>/dev/null | tr '\n' ' ')"
    [ -e "$tmp/munged.pid" ] && munged_pid=$(cat "$tmp/munged.pid")
fi
if [ -z "$why" ]; then
    node=$(slurmd -C 2>/dev/null | head -n 1 | sed 's/^NodeName=[^ ]*/NodeName=localhost NodeAddr=127.0.0.1/')
    ctld_port=$(free_port)
    slurmd_port=$(free_port)
    [ "$slurmd_port" = "$ctld_port" ] && slurmd_port=$((ctld_port + 1))
    sed -e "s|@DIR@|$tmp|g" -e "s|@CTLD_PORT@|$ctld_port|" -e "s|@SLURMD_PORT@|$slurmd_port|" -e "s|@NODE@|$node|" \
        "$here/slurm/slurm.conf.in" >"$tmp/slurm.conf"
    export SLURM_CONF=$tmp/slurm.conf
    if slurmctld -i >"$tmp/ctld.out" 2>&1; then
        ctld_up=1
        slurmd -N localhost >"$tmp/slurmd.out" 2>&1 || why="slurmd did not start: $(tail -n 1 "$tmp/slurmd.out")"
    else
        why="slurmctld did not start: $(tail -n 1 "$tmp/ctld.out")"
    fi
fi
if [ -z "$why" ]; then
    state=
    for _ in $(seq 150); do
        state=$(sinfo -h -n localhost -o %t 2>/dev/null)
        [ "$state" = idle ] && break
        sleep 0.2
    done
    [ "$state" = idle ] || why="the node did not come up (state '$state'; $(tail -n 1 "$tmp/slurmd.log" 2>/dev/null))"
fi

if [ -z "$why" ]; then
    ok 0 "a one-node cluster is up on localhost (slurmctld :$ctld_port, slurmd :$slurmd_port)"
    "$scripts/submit.sh" >"$tmp/submit.out" 2>&1; rc=$?
    ok $rc "submit.sh submits the array and the collect job: $(tr '\n' ' ' <"$tmp/submit.out")"
    array=$(sed -n 's/^array job \([0-9]*\), collect job \([0-9]*\)$/\1/p' "$tmp/submit.out")
    collect=$(sed -n 's/^array job \([0-9]*\), collect job \([0-9]*\)$/\2/p' "$tmp/submit.out")
    grep -q "Dependency=afterok:${array}" <(scontrol show job "$collect" 2>/dev/null) || \
        grep -q "JobState=COMPLETED" <(scontrol show job "$collect" 2>/dev/null)
    ok $? "the collect job $collect depends on the array $array (afterok)"
    final=
    for _ in $(seq 600); do
        final=$(scontrol show job "$collect" 2>/dev/null | sed -n 's/.*JobState=\([A-Z_]*\).*/\1/p' | head -n 1)
        case "$final" in COMPLETED | FAILED | CANCELLED | TIMEOUT | NODE_FAIL | OUT_OF_MEMORY) break ;; esac
        sleep 0.2
    done
    ok $([ "$final" = COMPLETED ]; echo $?) "the collect job ran after the array and completed (state $final)"
    [ "$final" = COMPLETED ] || diag <"$tmp/slurmctld.log" 10
    scontrol show job "$array" 2>/dev/null | grep -q "TimeLimit=04:00:00"
    ok $? "Slurm read the resource lines of array.sbatch (TimeLimit=04:00:00)"
    tasks_done=$(scontrol show job "$array" 2>/dev/null | grep -c "JobState=COMPLETED")
    ok $([ "$tasks_done" = $tasks ]; echo $?) "all $tasks array tasks completed ($tasks_done)"
    logs=$(grep -l "shard [0-9]/$tasks done" "$tmp/cluster/slurm-logs"/task-*.out 2>/dev/null | wc -l)
    ok $([ "$logs" = $tasks ]; echo $?) "each task ran its shard (their logs in slurm-logs/: $logs)"
    runner="the Slurm cluster"
else
    n=$((n + 1))
    echo "ok $n # SKIP no Slurm daemons here: $why; the same scripts run through GNU parallel instead"
    export SLURM_ARRAY_TASK_COUNT=$tasks SLURM_CPUS_PER_TASK=1
    if command -v parallel >/dev/null 2>&1; then
        runner="GNU parallel"
        seq 0 $((tasks - 1)) | parallel -j 2 "SLURM_ARRAY_TASK_ID={} bash '$scripts/array.sbatch'" >"$tmp/par.out" 2>&1
        rc=$?
    else
        n=$((n + 1))
        echo "ok $n # SKIP GNU parallel is not installed (apt-get install parallel): xargs -P 2 runs the tasks"
        runner="xargs -P 2"
        seq 0 $((tasks - 1)) | xargs -P 2 -I{} env SLURM_ARRAY_TASK_ID={} bash "$scripts/array.sbatch" \
            >"$tmp/par.out" 2>&1
        rc=$?
    fi
    ok $rc "the $tasks array tasks ran through $runner"
    [ "$rc" = 0 ] || diag <"$tmp/par.out"
    bash "$scripts/collect.sbatch" >"$tmp/collect.out" 2>&1
    ok $? "collect.sbatch ran after them"
fi
[ -s "$tmp/cluster/sweep.csv" ] && [ "$(nocpu "$tmp/direct/sweep.csv")" = "$(nocpu "$tmp/cluster/sweep.csv")" ]
ok $? "the sweep.csv collected after $runner equals the unsharded run's (CPU seconds aside)"
echo "1..$n"
[ "$fails" -eq 0 ]
