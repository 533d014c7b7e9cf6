#!/usr/bin/env bash
# A grader-sim sweep on a Slurm cluster: an array job with one shard per task, then a merge job
# that starts when every task has succeeded (--dependency=afterok). Run it on a login node:
#
#   scripts/slurm/sweep.sbatch [options] SWEEP.xml [-- SBATCH_OPTION...]
#
#   -n, --shards N          shards = array tasks (default: the number of runs, at most 100)
#   -a, --array LIST        submit only these shard indices, in sbatch's --array syntax (default
#                           0-(N-1)); to re-run the shards of failed tasks: --array=2,5
#   -o, --out DIR           output (default out/sweep_<name>): DIR/sweep.csv once merged,
#                           DIR/shards/shard-I-of-N/ per task, DIR/logs/ for Slurm's output
#   -p, --partition P       partition (default: the cluster's default partition)
#   -t, --time T            time limit of each task (default 1:00:00)
#   -c, --cpus-per-task C   CPUs, so threads, per task (default 1)
#       --merge-time T      time limit of the merge job (default 0:10:00)
#       --max-running K     at most K tasks at once (--array=LIST%K)
#       --bin PATH          grader-sim (default: build/grader-sim of this checkout, else on PATH)
#   -k, --checkpoint-every S  every run keeps a checkpoint every S simulated seconds (default 10;
#                           0: none; a whole multiple of the runs' output_dt): a task that is
#                           requeued (node failure, preemption, scontrol requeue; `-- --requeue`
#                           asks Slurm for it) or submitted again takes the runs it finished from
#                           their folders and resumes the one it was in (grader-sim sweep
#                           --checkpoint-every)
#   options after -- go to both sbatch calls (--account, --qos, --mem, --constraint ...)
#
# It validates every run (grader-sim sweep --dry-run) before it submits anything, and prints the
# two job ids. Paths are made absolute: the jobs see the same shared filesystem. A task whose
# simulations diverged still succeeds (its rows say complete=0); a task that fails (input error,
# killed, node failure, time limit) leaves its shard unfinished, and the merge job is cancelled
# (--kill-on-invalid-dep). `grader-sim merge DIR/shards -o DIR` then names the missing shards;
# submit those again with the same options and --array=LIST: a new array and a new merge job.
#
# Slurm runs this same file as each task (--role shard) and as the merge job (--role merge).
set -euo pipefail

die() { echo "sweep.sbatch: $*" >&2; exit 2; }
usage() { sed -n '2,/^set -euo/p' "$0" | sed '$d; s/^# \{0,1\}//' >&2; exit 2; }

ROLE=submit SHARDS="" ARRAY="" OUT="" PARTITION="" TIME=1:00:00 CPUS=1 MERGE_TIME=0:10:00 MAXRUN="" BIN="" CKPT=10
SWEEP="" EXTRA=()
while [ $# -gt 0 ]; do
  case "$1" in
    -n|--shards) SHARDS=$2; shift 2 ;;
    -a|--array) ARRAY=$2; shift 2 ;;
    -o|--out) OUT=$2; shift 2 ;;
    -p|--partition) PARTITION=$2; shift 2 ;;
    -t|--time) TIME=$2; shift 2 ;;
    -c|--cpus-per-task) CPUS=$2; shift 2 ;;
    --merge-time) MERGE_TIME=$2; shift 2 ;;
    --max-running) MAXRUN=$2; shift 2 ;;
    --bin) BIN=$2; shift 2 ;;
    -k|--checkpoint-every) CKPT=$2; shift 2 ;;
    --role) ROLE=$2; shift 2 ;;
    --*=*) set -- "${1%%=*}" "${1#*=}" "${@:2}" ;;
    --) shift; EXTRA=("$@"); break ;;
    -h|--help) usage ;;
    -*) die "unknown option (got $1, expected one of those in --help)" ;;
    *) [ -z "$SWEEP" ] || die "one sweep file (got $SWEEP and $1)"; SWEEP=$1; shift ;;
  esac
done

case "$ROLE" in
  shard)
    # One shard: runs with index % N == SLURM_ARRAY_TASK_ID. The shard number is given, not
    # derived from the array's size, so a re-submitted --array=2,5 still runs shards 2 and 5 of N.
    "$BIN" sweep "$SWEEP" -j "${SLURM_CPUS_PER_TASK:-$CPUS}" --shard "$SLURM_ARRAY_TASK_ID/$SHARDS" -o "$OUT/shards" \
      --checkpoint-every "$CKPT" && rc=0 || rc=$?
    # 3: some simulations diverged; their rows say so (complete=0) and the shard is complete.
    # Anything else fails the task, so the merge job never runs on it: 5 an output could not be
    # written (disk full; no shard.json), 2 bad input or the shard folder held by another writer,
    # 130/143 stopped by SIGINT/SIGTERM (a time limit: finished rows kept, no shard.json).
    [ "$rc" -eq 3 ] && { echo "sweep.sbatch: shard $SLURM_ARRAY_TASK_ID: some runs failed (complete=0 rows); shard complete"; rc=0; }
    [ "$rc" -eq 5 ] && echo "sweep.sbatch: shard $SLURM_ARRAY_TASK_ID: an output could not be written (see the line above); shard not complete" >&2
    exit "$rc" ;;
  merge)
    exec "$BIN" merge "$OUT/shards" -o "$OUT" ;;
  submit)
    [ -z "${SLURM_ARRAY_TASK_ID:-}" ] || die "run this on a login node, not through sbatch: it submits the array and merge jobs itself" ;;
  *) die "unknown role (got $ROLE, expected shard or merge)" ;;
esac

[ -n "$SWEEP" ] || usage
[ -r "$SWEEP" ] || die "cannot read the sweep file (got $SWEEP)"
command -v sbatch >/dev/null || die "sbatch not found: run this on a node of a Slurm cluster (or scripts/slurm/local-cluster.sh start)"
if [ -z "$BIN" ]; then
  BIN=$(cd "$(dirname "$0")/../.." && pwd)/build/grader-sim
  [ -x "$BIN" ] || BIN=$(command -v grader-sim) || die "grader-sim not found: build it or give --bin"
fi
[ -x "$BIN" ] || die "not an executable (got --bin $BIN)"
BIN=$(readlink -f "$BIN")
SWEEP=$(readlink -f "$SWEEP")
SELF=$(readlink -f "$0")

# Every run validated here, on the login node, rather than as N failing tasks.
LIST=$("$BIN" sweep "$SWEEP" --dry-run --checkpoint-every "$CKPT") || exit $?
# (awk reads the whole list: `head` would leave printf a broken pipe on a long one.)
RUNS=$(awk 'END { print $1 }' <<<"$LIST")
NAME=$(awk 'NR == 1 { sub(/_[0-9]+$/, "", $2); print $2 }' <<<"$LIST")
[ -n "$SHARDS" ] || SHARDS=$((RUNS < 100 ? RUNS : 100))
[[ "$SHARDS" =~ ^[0-9]+$ ]] && [ "$SHARDS" -ge 1 ] && [ "$SHARDS" -le "$RUNS" ] ||
  die "bad --shards (got $SHARDS, expected 1 .. $RUNS, the number of runs)"
[ -n "$OUT" ] || OUT=out/sweep_$NAME
mkdir -p "$OUT/logs" "$OUT/shards"
OUT=$(readlink -f "$OUT")
[ -n "$ARRAY" ] || ARRAY=0-$((SHARDS - 1))
# The indices must be shards of this sweep: 0 .. N-1.
for r in $(printf '%s' "${ARRAY%%%*}" | tr ',' ' '); do
  for i in $(printf '%s' "${r%%:*}" | tr '-' ' '); do
    [[ "$i" =~ ^[0-9]+$ ]] && [ "$i" -lt "$SHARDS" ] || die "bad --array (got $ARRAY, expected indices 0 .. $((SHARDS - 1)))"
  done
done
[ -z "$MAXRUN" ] || ARRAY="$ARRAY%$MAXRUN"

COMMON=(--parsable --chdir="$OUT" ${PARTITION:+--partition="$PARTITION"})
ARGS=(--shards "$SHARDS" --out "$OUT" --bin "$BIN" --cpus-per-task "$CPUS" --checkpoint-every "$CKPT" "$SWEEP")
# The options after -- come last, so they can override these.
JOB=$(sbatch "${COMMON[@]}" --job-name="gs-sweep-$NAME" --array="$ARRAY" --time="$TIME" --cpus-per-task="$CPUS" \
  --output="$OUT/logs/%A_%a.out" "${EXTRA[@]}" "$SELF" --role shard "${ARGS[@]}")
JOB=${JOB%%;*}
MERGE=$(sbatch "${COMMON[@]}" --job-name="gs-merge-$NAME" --dependency="afterok:$JOB" --kill-on-invalid-dep=yes \
  --time="$MERGE_TIME" --cpus-per-task=1 --output="$OUT/logs/merge_%j.out" "${EXTRA[@]}" "$SELF" --role merge "${ARGS[@]}")
MERGE=${MERGE%%;*}
echo "sweep.sbatch: $RUNS runs in $SHARDS shards: array job $JOB (--array=$ARRAY), merge job $MERGE (afterok:$JOB) -> $OUT/sweep.csv"
