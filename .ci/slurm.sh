#!/usr/bin/env bash
# A single-node SLURM on this machine, for tests/test_slurm.py and CI (run as root).
#   .ci/slurm.sh start    install slurm-wlm + munge if missing (apt-get), write slurm.conf
#                         (this machine's CPUs and memory, no cgroups, no accounting), start
#                         munged, slurmctld and slurmd, wait until sinfo shows the node idle
#   .ci/slurm.sh stop     stop the three daemons by the PIDs recorded at start
#   .ci/slurm.sh status   sinfo, and the daemons' PIDs
# State, logs and PIDs go to $POROSLIDE_SLURM_DIR (default /tmp/poroslide-slurm); the config is
# /etc/slurm/slurm.conf (where sbatch/sinfo look), refused if a slurm.conf not written here exists.
# Exit status 3: SLURM cannot be installed or started here (not root, no apt-get, apt failed).
set -euo pipefail

DIR="${POROSLIDE_SLURM_DIR:-/tmp/poroslide-slurm}"
CONF=/etc/slurm/slurm.conf
MARK="# written by poroslide .ci/slurm.sh"
PARTITION=debug

die() { echo "slurm.sh: $2" >&2; exit "$1"; }

node_idle() { [ "$(sinfo -h -N -o %t 2>/dev/null | head -1)" = idle ]; }
# a controller answering with a node that takes jobs (idle, or busy with some)
node_up() { sinfo -h -N -o %t 2>/dev/null | grep -qE '^(idle|mix|alloc|comp)'; }

install() {
  command -v slurmctld >/dev/null && command -v slurmd >/dev/null && command -v sbatch >/dev/null \
    && command -v munged >/dev/null && return 0
  command -v apt-get >/dev/null || die 3 "SLURM is not installed and there is no apt-get to install it"
  echo "== apt-get install slurm-wlm munge"
  if ! { apt-get update -q && DEBIAN_FRONTEND=noninteractive apt-get install -y -q \
           --no-install-recommends slurm-wlm munge; } >"$DIR/apt.log" 2>&1; then
    tail -5 "$DIR/apt.log" >&2
    die 3 "apt-get install slurm-wlm munge failed (log: $DIR/apt.log)"
  fi
}

write_conf() {
  if [ -e "$CONF" ] && ! grep -qF "$MARK" "$CONF"; then
    die 1 "$CONF exists and was not written by this script; not overwriting it"
  fi
  local node
  node="$(slurmd -C | head -1)"   # NodeName=<host> CPUs=... RealMemory=... (this machine)
  mkdir -p /etc/slurm "$DIR/state" "$DIR/spool"
  # MinJobAge: finished jobs stay visible to squeue/scontrol for an hour (the tests read their states;
  # the profile's squeue polling needs >= 120 s)
  cat >"$CONF.tmp" <<EOF
$MARK
ClusterName=poroslide
SlurmctldHost=$(hostname -s)
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core_Memory
SchedulerType=sched/backfill
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
JobCompType=jobcomp/none
MpiDefault=none
ReturnToService=2
MinJobAge=3600
StateSaveLocation=$DIR/state
SlurmdSpoolDir=$DIR/spool
SlurmctldPidFile=$DIR/slurmctld.pid
SlurmdPidFile=$DIR/slurmd.pid
SlurmctldLogFile=$DIR/slurmctld.log
SlurmdLogFile=$DIR/slurmd.log
$node State=UNKNOWN
PartitionName=$PARTITION Nodes=ALL Default=YES MaxTime=INFINITE State=UP
EOF
  mv "$CONF.tmp" "$CONF"
}

# start DAEMON ARGS...: run in the foreground of a new session, PID recorded in $DIR/NAME.daemon
launch() {
  local name="$1"; shift
  setsid "$@" >"$DIR/$name.out" 2>&1 </dev/null &
  echo $! >"$DIR/$name.daemon"
}

start() {
  if node_up; then echo "SLURM already running (partition $(sinfo -h -o %P | head -1))"; return 0; fi
  [ "$(id -u)" = 0 ] || die 3 "starting SLURM needs root (munged, slurmctld, slurmd)"
  mkdir -p "$DIR"
  install
  write_conf
  # munge: key from the package (created here if absent), daemon as the munge user
  if [ ! -s /etc/munge/munge.key ]; then
    dd if=/dev/urandom of=/etc/munge/munge.key bs=1 count=1024 status=none
    chown munge:munge /etc/munge/munge.key && chmod 400 /etc/munge/munge.key
  fi
  mkdir -p /run/munge /var/log/munge /var/lib/munge
  chown munge:munge /run/munge /var/log/munge /var/lib/munge
  launch munged setpriv --reuid=munge --regid=munge --init-groups /usr/sbin/munged -F
  for _ in $(seq 50); do [ -S /run/munge/munge.socket.2 ] && break; sleep 0.2; done
  [ -S /run/munge/munge.socket.2 ] || die 1 "munged did not start: $(tail -3 "$DIR/munged.out")"
  launch slurmctld /usr/sbin/slurmctld -D -i
  launch slurmd /usr/sbin/slurmd -D
  for _ in $(seq 120); do node_idle && break; sleep 0.5; done
  if ! node_idle; then
    tail -5 "$DIR/slurmctld.log" "$DIR/slurmd.log" >&2 || true
    stop
    die 1 "the node did not become idle within 60 s"
  fi
  echo "SLURM running: partition $PARTITION, node $(sinfo -h -N -o '%N %c CPUs %m MB %t')"
}

stop() {
  local name pid
  for name in slurmd slurmctld munged; do
    [ -f "$DIR/$name.daemon" ] || continue
    pid="$(cat "$DIR/$name.daemon")"
    if kill "$pid" 2>/dev/null; then
      for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.2; done
      kill -0 "$pid" 2>/dev/null && kill -9 "$pid" 2>/dev/null || true
    fi
    rm -f "$DIR/$name.daemon"
  done
  if [ -e "$CONF" ] && grep -qF "$MARK" "$CONF"; then rm -f "$CONF"; fi
  echo "SLURM stopped"
}

status() {
  sinfo || true
  for name in munged slurmctld slurmd; do
    [ -f "$DIR/$name.daemon" ] && echo "$name pid $(cat "$DIR/$name.daemon")"
  done
  return 0
}

case "${1:-}" in
  start) start ;;
  stop) stop ;;
  status) status ;;
  *) die 2 "usage: $0 start|stop|status" ;;
esac
