#!/usr/bin/env bash
# A single-node Slurm cluster for trying and testing sweeps (Debian 12: slurm-wlm 22.05 and munge).
#
#   scripts/slurm/local-cluster.sh [--dir DIR] [--port P] [--timeout S] start|stop|status
#
# Everything lives in DIR (default /tmp/grader-sim-slurm): the munge key and socket, slurm.conf,
# the controller's state, the node's spool, the logs and the pid files. Nothing under /etc is read
# or written, so a system-wide Slurm or munge the machine already has is left as it is. The
# daemons use ports P (slurmctld) and P+1 (slurmd), default 16817: not Slurm's usual 6817/6818.
# Clients find this cluster through SLURM_CONF: `export SLURM_CONF=DIR/slurm.conf` (status says so).
#
# start   writes the key and slurm.conf (one node sized from nproc and free, one partition "gs")
#         unless the cluster already runs, starts munged, slurmctld and slurmd (as root, directly:
#         no systemd), and waits at most S seconds (default 60) for the node to be idle.
#         Starting a running cluster only waits for the node again.
# stop    cancels this cluster's jobs, then ends the daemons named by its pid files, and only those.
# status  prints each daemon's pid and the node's state; exit 0 when the node is idle.
set -euo pipefail

DIR=/tmp/grader-sim-slurm
PORT=16817
TIMEOUT=60
while [ $# -gt 1 ]; do
  case "$1" in
    --dir) DIR=$2; shift 2 ;;
    --port) PORT=$2; shift 2 ;;
    --timeout) TIMEOUT=$2; shift 2 ;;
    *) break ;;
  esac
done
[ $# -eq 1 ] || { echo "usage: $0 [--dir DIR] [--port P] [--timeout S] start|stop|status" >&2; exit 2; }
CMD=$1
case "$DIR" in /*) ;; *) DIR=$PWD/$DIR ;; esac
CONF=$DIR/slurm.conf
export SLURM_CONF=$CONF
NODE=$(hostname -s)

die() { echo "local-cluster: $*" >&2; exit 1; }

for b in munged slurmctld slurmd sbatch sinfo squeue scancel; do
  command -v "$b" >/dev/null || [ -x "/usr/sbin/$b" ] ||
    die "$b not found: install the Debian packages slurm-wlm and munge (scripts/setup.sh does)"
done
PATH=$PATH:/usr/sbin

# pid of a daemon this script started, from its pid file: empty unless that process is alive and
# is that program (a stale file whose pid was reused by something else is not ours).
alive() {
  local f=$DIR/run/$1.pid pid
  [ -s "$f" ] || return 0
  pid=$(cat "$f")
  local argv0
  argv0=$(tr '\0' '\n' 2>/dev/null <"/proc/$pid/cmdline" | head -n1 || true)
  [ "${argv0##*/}" != "$1" ] || echo "$pid"
}

node_state() { sinfo -h -n "$NODE" -o %T 2>/dev/null | head -n1 || true; }

wait_idle() {
  local t0=$SECONDS s=""
  while [ $((SECONDS - t0)) -lt "$TIMEOUT" ]; do
    s=$(node_state)
    [ "$s" = idle ] && { echo "local-cluster: node $NODE idle (export SLURM_CONF=$CONF)"; return 0; }
    sleep 0.5
  done
  die "node $NODE not idle after $TIMEOUT s (state: ${s:-no answer}); logs in $DIR/log/"
}

port_free() { ! (exec 3<>"/dev/tcp/127.0.0.1/$1") 2>/dev/null; }

write_config() {
  local cpus mem
  cpus=$(nproc)
  # RealMemory a little under the total: a node that reports less than its configured memory
  # is drained ("Low RealMemory"), and free's total is slightly above what slurmd measures.
  mem=$(free -m | awk '/^Mem:/ { printf "%d", $2 * 0.9 }')
  mkdir -p "$DIR"/{munge,state,spool,log,run}
  chmod 0700 "$DIR/munge"; chmod 0755 "$DIR/run"  # munged: the socket directory must be searchable by all
  if [ ! -s "$DIR/munge/munge.key" ]; then
    mungekey --create --keyfile="$DIR/munge/munge.key" 2>/dev/null ||
      dd if=/dev/urandom of="$DIR/munge/munge.key" bs=1024 count=1 status=none
  fi
  chmod 0400 "$DIR/munge/munge.key"
  : >"$DIR/plugstack.conf"  # no SPANK plugins (the default would read /etc/slurm/plugstack.conf)
  cat >"$CONF.tmp" <<EOF
# Written by scripts/slurm/local-cluster.sh: a single-node cluster in $DIR.
ClusterName=gradersim
SlurmctldHost=$NODE(127.0.0.1)
SlurmctldPort=$PORT
SlurmdPort=$((PORT + 1))
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$DIR/run/munge.socket
PlugStackConfig=$DIR/plugstack.conf
StateSaveLocation=$DIR/state
SlurmdSpoolDir=$DIR/spool
SlurmctldPidFile=$DIR/run/slurmctld.pid
SlurmdPidFile=$DIR/run/slurmd.pid
SlurmctldLogFile=$DIR/log/slurmctld.log
SlurmdLogFile=$DIR/log/slurmd.log
# No cgroups, no accounting database: processes are tracked by parentage, and finished jobs stay
# visible to scontrol for MinJobAge seconds.
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
# Tasks share the node CPU by CPU (the default select/linear would give each task the whole node).
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
# A short scheduling pass so a dependent job starts seconds after its array, not a minute.
SchedulerParameters=sched_interval=2
ReturnToService=2
MinJobAge=600
NodeName=$NODE NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=$mem State=UNKNOWN
PartitionName=gs Nodes=$NODE Default=YES MaxTime=INFINITE State=UP
EOF
  mv "$CONF.tmp" "$CONF"
}

start() {
  [ "$(id -u)" -eq 0 ] || die "start needs root (slurmd runs jobs as their users; munged guards the key)"
  if [ -n "$(alive slurmctld)" ] && [ -n "$(alive slurmd)" ] && [ -n "$(alive munged)" ]; then
    wait_idle
    return
  fi
  [ -z "$(alive slurmctld)$(alive slurmd)$(alive munged)" ] ||
    die "cluster in $DIR is partly running ($(status_line)); run '$0 --dir $DIR stop' first"
  for p in "$PORT" $((PORT + 1)); do
    port_free "$p" || die "port $p is in use (another Slurm cluster on this host?): choose others with --port"
  done
  write_config
  munged --key-file="$DIR/munge/munge.key" --socket="$DIR/run/munge.socket" \
    --pid-file="$DIR/run/munged.pid" --log-file="$DIR/log/munged.log" --seed-file="$DIR/munge/munged.seed" ||
    die "munged did not start (see $DIR/log/munged.log)"
  # -i: ignore the state of an earlier run in DIR (no jobs survive a stop anyway).
  slurmctld -i -f "$CONF" || die "slurmctld did not start (see $DIR/log/slurmctld.log)"
  slurmd -f "$CONF" || die "slurmd did not start (see $DIR/log/slurmd.log)"
  wait_idle
}

stop() {
  if [ -n "$(alive slurmctld)" ]; then
    # The jobs' processes are slurmstepd's children, not the daemons': end them through Slurm first.
    scancel --partition=gs 2>/dev/null || true
    local t0=$SECONDS
    while [ -n "$(squeue -h -t running,completing 2>/dev/null)" ] && [ $((SECONDS - t0)) -lt 30 ]; do sleep 0.5; done
  fi
  # TERM to all three at once (each takes a second or two to save its state), SIGKILL after 20 s.
  local d pid pids=()
  for d in slurmd slurmctld munged; do
    pid=$(alive $d)
    [ -z "$pid" ] || { kill "$pid"; pids+=("$pid"); }
  done
  local t1=$SECONDS
  for pid in "${pids[@]}"; do
    while kill -0 "$pid" 2>/dev/null && [ $((SECONDS - t1)) -lt 20 ]; do sleep 0.1; done
    kill -0 "$pid" 2>/dev/null && kill -9 "$pid"
  done
  rm -f "$DIR"/run/{slurmd,slurmctld,munged}.pid
  echo "local-cluster: stopped ($DIR)"
}

status_line() {
  local d p out=()
  for d in munged slurmctld slurmd; do p=$(alive $d); out+=("$d ${p:--}"); done
  echo "${out[*]}"
}

status() {
  echo "local-cluster: $DIR: $(status_line)"
  local s
  s=$([ -n "$(alive slurmctld)" ] && node_state || true)
  echo "local-cluster: node $NODE: ${s:-down}; export SLURM_CONF=$CONF"
  [ "$s" = idle ]
}

case "$CMD" in
  start) start ;;
  stop) stop ;;
  status) status ;;
  *) echo "usage: $0 [--dir DIR] [--port P] [--timeout S] start|stop|status" >&2; exit 2 ;;
esac
