# shellcheck shell=bash
# A private single-node Slurm on this machine, for the distributed-rendering tests.
# Source this file, then:
#   slurm_start          start munged, slurmctld and slurmd in a fresh temp folder (runs as
#                        root) and wait until the node is idle; installs an EXIT trap that
#                        calls slurm_stop, so the daemons go on every exit path
#   slurm_stop           cancel what is left, stop the daemons, remove the temp folder
#   slurm_wait_job ID S  wait (at most S seconds) until job ID (every array task) has left
#                        the queue
# SLURM_LOCAL_SAVE_LOGS=DIR: on a failing exit, slurm_stop copies the daemons' logs there.
# After slurm_start, SLURM_CONF is exported: every Slurm client command (sbatch, squeue,
# scancel, sinfo, scontrol) then talks to this cluster and no other. SLURM_LOCAL_DIR is the
# temp folder (conf, state, spool, logs, pid files, munge key and socket all inside it).
#
# Why each choice (Slurm 22.05, Debian 12, a container or VM without systemd):
# - The daemons run in the foreground (-D) as background jobs of the test's shell, so their
#   PIDs are known and stop kills exactly them; their output goes to files, never to the
#   shell's stdout, or CTest would wait for the pipe to close after the test ended.
# - munge: Debian's Slurm has auth/none, but munge is the authentication every real cluster
#   uses, and a munged of our own (own key, socket, pid, log and seed files) touches nothing
#   of the machine's. AuthInfo=socket= points slurmctld, slurmd and the clients at it.
# - proctrack/linuxproc + task/none: no cgroups (a container has no delegated cgroup tree);
#   no accounting (no slurmdbd), JobAcctGatherType none.
# - Ports: two free ones picked at random in 20000-39999 and checked with ss, so two runs at
#   once (the Release and the Debug CTest, say) or a real Slurm on 6817/6818 never clash.
# - SlurmctldHost/NodeAddr 127.0.0.1: nothing leaves the loopback, and the host's name need
#   not resolve.

SLURM_LOCAL_DIR=""
_slurm_pids=()

_slurm_die() { echo "FAIL: slurm_local: $*" >&2; exit 1; }

_slurm_port_free() {  # _slurm_port_free PORT: nothing listens on it (TCP)
  ! ss -Htln "sport = :$1" 2>/dev/null | grep -q .
}

_slurm_pick_ports() {  # sets _slurm_ctld_port and _slurm_d_port
  local tries=0 base
  while ((tries++ < 50)); do
    base=$((20000 + RANDOM % 10000 * 2))
    if _slurm_port_free "$base" && _slurm_port_free "$((base + 1))"; then
      _slurm_ctld_port=$base
      _slurm_d_port=$((base + 1))
      return 0
    fi
  done
  _slurm_die "no two free TCP ports found"
}

_slurm_check_installed() {  # a clear failure, never a silent skip (setup.sh test installs them)
  local missing=() c
  for c in slurmctld slurmd sbatch squeue scancel sinfo scontrol munged mungekey ss; do
    command -v "$c" >/dev/null || missing+=("$c")
  done
  if ((${#missing[@]})); then
    _slurm_die "missing ${missing[*]}: install slurm-wlm munge iproute2 (./setup.sh test does)"
  fi
  [ "$(id -u)" -eq 0 ] || _slurm_die "must run as root (slurmd starts jobs as their user)"
}

_slurm_write_conf() {  # the slurm.conf of the private cluster
  local d="$SLURM_LOCAL_DIR" node
  # slurmd -C: this machine's CPUs, sockets, cores, threads and memory as Slurm sees them
  # (so the node's line never disagrees with what slurmd finds, which would drain it).
  # The node is named as slurmd names itself: the host's short name.
  node="$(slurmd -C | head -n 1)"
  case "$node" in NodeName=*\ CPUs=*) ;; *) _slurm_die "slurmd -C printed no NodeName line: $node" ;; esac
  _slurm_node="$(hostname -s)"
  node="NodeName=$_slurm_node ${node#* }"
  cat > "$d/slurm.conf" <<EOF
ClusterName=inkline-test
SlurmctldHost=$_slurm_node(127.0.0.1)
SlurmctldPort=$_slurm_ctld_port
SlurmdPort=$_slurm_d_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$d/munge/munge.socket
StateSaveLocation=$d/state
SlurmdSpoolDir=$d/spool
SlurmctldPidFile=$d/slurmctld.pid
SlurmdPidFile=$d/slurmd.pid
SlurmctldLogFile=$d/log/slurmctld.log
SlurmdLogFile=$d/log/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
SwitchType=switch/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
# Short timeouts: a test waits for these.
SlurmctldTimeout=30
SlurmdTimeout=30
InactiveLimit=0
KillWait=2
# Finished jobs stay known for 5 minutes: scontrol show job then tells how each task ended
# (there is no accounting database for sacct).
MinJobAge=300
SchedulerType=sched/builtin
# The main scheduling loop every second (default 60) and no delay on a submission or a
# finished task: the queue moves in a test within a second, not 3.
SchedulerParameters=sched_interval=1,batch_sched_delay=0,sched_min_interval=0
MailProg=/bin/true
$node NodeAddr=127.0.0.1 State=UNKNOWN
PartitionName=test Nodes=$_slurm_node Default=YES MaxTime=INFINITE State=UP
EOF
}

_slurm_start_munge() {  # a munged of our own: own key, socket, pid, log and seed
  local m="$SLURM_LOCAL_DIR/munge"
  mkdir -m 700 "$m"
  mungekey --create --keyfile="$m/munge.key" --bits=1024 >/dev/null 2>&1 \
    || dd if=/dev/urandom of="$m/munge.key" bs=1 count=1024 status=none
  chmod 400 "$m/munge.key"
  # --force: munged checks that the folders above its socket are not writable by others;
  # a mktemp folder under /tmp (sticky, world-writable) fails that check, harmlessly here.
  munged --foreground --force --socket="$m/munge.socket" --key-file="$m/munge.key" \
    --pid-file="$m/munged.pid" --log-file="$m/munged.log" --seed-file="$m/munged.seed" \
    >"$m/munged.out" 2>&1 &
  _slurm_pids+=($!)
  local i
  for ((i = 0; i < 100; i++)); do
    [ -S "$m/munge.socket" ] && return 0
    kill -0 "${_slurm_pids[-1]}" 2>/dev/null || break
    sleep 0.1
  done
  cat "$m/munged.out" "$m/munged.log" >&2 2>/dev/null || true
  _slurm_die "munged did not start (log above)"
}

_slurm_dump_logs() {  # on a failed start: what the daemons said
  local f
  for f in "$SLURM_LOCAL_DIR"/log/*.log "$SLURM_LOCAL_DIR"/log/*.out; do
    [ -f "$f" ] || continue
    echo "----- $f (last 30 lines)" >&2
    tail -n 30 "$f" >&2
  done
}

slurm_start() {
  _slurm_check_installed
  SLURM_LOCAL_DIR="$(mktemp -d "${TMPDIR:-/tmp}/inkline-slurm.XXXXXX")"
  trap slurm_stop EXIT
  # munged's and slurmstepd's Unix sockets live in it: a socket path has at most 107 bytes.
  ((${#SLURM_LOCAL_DIR} <= 60)) || _slurm_die "TMPDIR too long for Unix socket paths: $SLURM_LOCAL_DIR"
  # A signal still runs the EXIT trap (bash skips it on an untrapped TERM or INT); a test
  # that trapped them already (with a message of its own) keeps its traps.
  [ -n "$(trap -p TERM)" ] || trap 'exit 143' TERM
  [ -n "$(trap -p INT)" ] || trap 'exit 130' INT
  mkdir -p "$SLURM_LOCAL_DIR"/{state,spool,log}
  _slurm_pick_ports
  _slurm_write_conf
  export SLURM_CONF="$SLURM_LOCAL_DIR/slurm.conf"
  _slurm_start_munge
  slurmctld -D -i -f "$SLURM_CONF" >"$SLURM_LOCAL_DIR/log/slurmctld.out" 2>&1 &
  _slurm_pids+=($!)
  slurmd -D -f "$SLURM_CONF" >"$SLURM_LOCAL_DIR/log/slurmd.out" 2>&1 &
  _slurm_pids+=($!)
  # Idle: slurmctld answers and slurmd has registered the node with what the conf says.
  local i state=""
  for ((i = 0; i < 300; i++)); do
    state="$(sinfo -h -N -n "$_slurm_node" -o '%T' 2>/dev/null || true)"
    [ "$state" = idle ] && return 0
    local p
    for p in "${_slurm_pids[@]}"; do
      kill -0 "$p" 2>/dev/null || { _slurm_dump_logs; _slurm_die "a Slurm daemon exited at start"; }
    done
    sleep 0.1
  done
  _slurm_dump_logs
  _slurm_die "node $_slurm_node not idle after 30 s (state: '${state:-no answer}')"
}

slurm_wait_job() {  # slurm_wait_job JOBID SECONDS: until no task of JOBID is in the queue
  local job="$1" limit="$2" start=$SECONDS
  while squeue -h -j "$job" -o '%i' 2>/dev/null | grep -q .; do
    if ((SECONDS - start > limit)); then
      squeue -j "$job" >&2 || true
      echo "slurm_local: job $job still queued or running after $limit s" >&2
      return 1
    fi
    sleep 0.2
  done
}

slurm_stop() {
  local rc=$?
  trap - EXIT TERM INT
  if [ -n "$SLURM_LOCAL_DIR" ] && [ -d "$SLURM_LOCAL_DIR" ]; then
    # Jobs first, while slurmd is there to end their slurmstepd (which outlives slurmd).
    # Bounded: a client retries a slurmctld that is gone for many seconds.
    if [ -n "${SLURM_CONF:-}" ] && timeout 5 scancel --full -u root >/dev/null 2>&1; then
      local i
      for ((i = 0; i < 50; i++)); do
        timeout 5 squeue -h -o '%i' 2>/dev/null | grep -q . || break
        sleep 0.2
      done
    fi
    local p
    for p in "${_slurm_pids[@]}"; do kill "$p" 2>/dev/null || true; done
    for p in "${_slurm_pids[@]}"; do
      local i
      for ((i = 0; i < 50; i++)); do kill -0 "$p" 2>/dev/null || break; sleep 0.1; done
      kill -KILL "$p" 2>/dev/null || true
      wait "$p" 2>/dev/null || true
    done
    if [ "$rc" -ne 0 ] && [ -n "${SLURM_LOCAL_SAVE_LOGS:-}" ]; then
      mkdir -p "$SLURM_LOCAL_SAVE_LOGS"
      cp -r "$SLURM_LOCAL_DIR/log" "$SLURM_LOCAL_DIR/slurm.conf" "$SLURM_LOCAL_SAVE_LOGS/" 2>/dev/null || true
      echo "slurm_local: daemon logs and slurm.conf kept in $SLURM_LOCAL_SAVE_LOGS" >&2
    fi
    if [ -n "${SLURM_LOCAL_KEEP:-}" ]; then
      echo "slurm_local: kept $SLURM_LOCAL_DIR" >&2
    else
      rm -rf "$SLURM_LOCAL_DIR"
    fi
  fi
  _slurm_pids=()
  SLURM_LOCAL_DIR=""
  return "$rc"
}
