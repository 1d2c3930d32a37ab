#!/usr/bin/env bash
# A throw-away SLURM on this machine, for `make test-cluster` (tests/cluster/):
# Debian's slurm-wlm, one node (this host, 127.0.0.1, its CPUs), slurmctld and slurmd
# running as root with every file of theirs (config, state, spool, logs, PID files)
# under one state folder, never /etc/slurm.
#
#   tools/slurm_local.sh install        apt-get install slurm-wlm if it is missing
#   tools/slurm_local.sh start DIR      write DIR/slurm.conf, start both daemons, wait
#                                       until the node takes jobs; prints SLURM_CONF=...
#   tools/slurm_local.sh stop DIR       cancel DIR's jobs, stop the two daemons it started
#
# Clients (sbatch, squeue, scontrol) find this cluster through SLURM_CONF=DIR/slurm.conf.
# Choices that make it run in a container without systemd, cgroups or munge:
# - AuthType=auth/none, CredType=cred/none: Slurm 22.05 (bookworm) still ships both
#   plugins; no munged to run. Insecure (anyone on the host can claim any user), which
#   is why the daemons listen on 127.0.0.1 only and live for one test.
# - ProctrackType=proctrack/linuxproc, TaskPlugin=task/none, JobAcctGatherType=none:
#   nothing touches cgroups (often read-only in a container).
# - SelectType=select/cons_tres with CR_CPU: a job's --ntasks counts CPUs, so two jobs
#   of 2 tasks on the 2-CPU node run one after the other, as on a real cluster.
# - No accounting database (sacct does not work); finished jobs stay visible to
#   `scontrol show job` for MinJobAge, and jobcomp/filetxt writes one line per job.
# - Ports SLURM_LOCAL_PORT (default 17817, slurmctld) and +1 (slurmd), not Slurm's
#   6817/6818, so a system Slurm, if any, is left alone.
set -euo pipefail

SBIN=/usr/sbin
cmd=${1:-}
dir=${2:-}

need_dir() {
    [ -n "$dir" ] || { echo "usage: $0 start|stop DIR" >&2; exit 2; }
    mkdir -p "$dir"
    dir=$(cd "$dir" && pwd)
}

install() {
    local missing=()
    for p in slurmctld slurmd slurm-client; do
        dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" \
            || missing+=("$p")
    done
    if [ "${#missing[@]}" -gt 0 ]; then
        local SUDO=""
        [ "$(id -u)" -eq 0 ] || SUDO=sudo
        echo "[slurm] apt-get install slurm-wlm (missing: ${missing[*]})"
        $SUDO apt-get update -qq
        DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq slurm-wlm
    fi
}

write_conf() {
    local port=${SLURM_LOCAL_PORT:-17817}
    local cpus=${SLURM_LOCAL_CPUS:-$(nproc)}
    local host
    host=$(hostname -s)
    mkdir -p "$dir/state" "$dir/spool" "$dir/log"
    # NodeName must be this host's short name: slurmd finds its own node by it, and
    # OpenMPI's mpiexec inside a job compares SLURM_NODELIST with the hostname to
    # decide that its ranks are local (else it would try srun to start remote daemons).
    cat > "$dir/slurm.conf" <<EOF
# written by tools/slurm_local.sh; one node, for tests only
ClusterName=scourtest
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$port
SlurmdPort=$((port + 1))
SlurmUser=root
SlurmdUser=root
AuthType=auth/none
CredType=cred/none
MpiDefault=none
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/filetxt
JobCompLoc=$dir/log/jobcomp.txt
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/backfill
ReturnToService=2
MinJobAge=3600
# config_overrides: take CPUs from here, not from what slurmd detects
SlurmdParameters=config_overrides
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
NodeName=$host NodeAddr=127.0.0.1 CPUs=$cpus State=UNKNOWN
PartitionName=local Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
}

start() {
    need_dir
    install
    write_conf
    export SLURM_CONF=$dir/slurm.conf
    # -c: clear any saved state (a fresh folder has none; a reused one must not
    # bring back the jobs of an earlier test)
    "$SBIN/slurmctld" -c -f "$SLURM_CONF"
    "$SBIN/slurmd" -f "$SLURM_CONF"
    local t=0 state=""
    while [ $t -lt 60 ]; do
        state=$(sinfo -h -N -o %t 2>/dev/null | head -1 || true)
        case "$state" in idle|mix|alloc) break ;; esac
        sleep 1; t=$((t + 1))
    done
    case "$state" in
        idle|mix|alloc) ;;
        *) echo "[slurm] node not ready after 60 s (state '${state}'); logs in $dir/log" >&2
           tail -n 20 "$dir/log/slurmctld.log" "$dir/log/slurmd.log" >&2 || true
           stop; exit 1 ;;
    esac
    echo "SLURM_CONF=$SLURM_CONF"
}

# The PID a daemon wrote, if that process still runs one of our two daemons: a stale
# file must not make us signal an unrelated process that reused the PID.
our_pid() {
    local f=$1 name=$2 pid
    [ -f "$f" ] || return 1
    pid=$(cat "$f")
    [ -n "$pid" ] && [ -r "/proc/$pid/comm" ] && [ "$(cat "/proc/$pid/comm")" = "$name" ] \
        && echo "$pid"
}

stop() {
    need_dir
    export SLURM_CONF=$dir/slurm.conf
    if [ -f "$SLURM_CONF" ]; then
        scancel --full --quiet --user="$(id -un)" 2>/dev/null || true
        # give slurmd a moment to kill the job steps before it goes
        local t=0
        while [ $t -lt 20 ] && [ -n "$(squeue -h 2>/dev/null || true)" ]; do
            sleep 1; t=$((t + 1))
        done
    fi
    local name pid
    for name in slurmd slurmctld; do
        if pid=$(our_pid "$dir/$name.pid" "$name"); then
            kill -TERM "$pid" 2>/dev/null || true
            local t=0
            while [ -d "/proc/$pid" ] && [ $t -lt 30 ]; do sleep 0.5; t=$((t + 1)); done
            [ -d "/proc/$pid" ] && kill -KILL "$pid" 2>/dev/null || true
        fi
    done
    echo "[slurm] stopped ($dir)"
}

case "$cmd" in
    install) install ;;
    start) start ;;
    stop) stop ;;
    *) echo "usage: $0 install | start DIR | stop DIR" >&2; exit 2 ;;
esac
