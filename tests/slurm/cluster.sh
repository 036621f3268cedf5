#!/usr/bin/env bash
# A one-node Slurm cluster on localhost, for the sweep-on-a-cluster test (tests/engine/slurm.rs).
#
#   tests/slurm/cluster.sh start DIR   installs Slurm and munge from Debian's packages if they are
#                                      missing, writes DIR/slurm.conf, starts munged, slurmctld and
#                                      slurmd with their state and pid files in DIR, and waits for
#                                      the node to be idle. Export SLURM_CONF=DIR/slurm.conf after.
#   tests/slurm/cluster.sh stop DIR    stops every daemon it started, by the process id in its pid
#                                      file.
#
# Runs as root (it installs packages and starts daemons). Known to work with Debian 12's
# slurm-wlm 22.05 and munge 0.5: proctrack/linuxproc and task/none need no cgroups.
set -euo pipefail
action="${1:?usage: cluster.sh start|stop DIR}"
dir="${2:?usage: cluster.sh start|stop DIR}"

stop() {
    for name in slurmd slurmctld munged; do
        if [[ -f "$dir/$name.pid" ]]; then
            pid="$(cat "$dir/$name.pid")"
            kill "$pid" 2>/dev/null || true
            for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
            kill -9 "$pid" 2>/dev/null || true
            rm -f "$dir/$name.pid"
        fi
    done
}

start() {
    if ! command -v sbatch >/dev/null || ! command -v munged >/dev/null; then
        apt-get update -qq
        DEBIAN_FRONTEND=noninteractive apt-get install -y -qq slurm-wlm munge >/dev/null
    fi
    mkdir -p "$dir/state" "$dir/spool" /run/munge
    chown munge:munge /run/munge
    [[ -f /etc/munge/munge.key ]] || mungekey --create --keyfile=/etc/munge/munge.key
    local host cpus
    host="$(hostname -s)"
    cpus="$(nproc)"
    cat > "$dir/slurm.conf" <<CONF
ClusterName=nekton-ci
SlurmctldHost=$host
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/slurmctld.log
SlurmdLogFile=$dir/slurmd.log
NodeName=$host CPUs=$cpus State=UNKNOWN
PartitionName=ci Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
    # munged warns that Debian's /var/log/munge is not owned by the user it runs as (root here).
    if ! munged --pid-file="$dir/munged.pid" --socket=/run/munge/munge.socket.2 --force 2>"$dir/munged.err"; then
        cat "$dir/munged.err" >&2
        return 1
    fi
    slurmctld -f "$dir/slurm.conf"
    slurmd -f "$dir/slurm.conf"
    export SLURM_CONF="$dir/slurm.conf"
    for _ in $(seq 60); do
        if [[ "$(sinfo -h -o %T 2>/dev/null)" == "idle" ]]; then return 0; fi
        sleep 1
    done
    echo "cluster.sh: the node did not become idle in 60 s; see $dir/slurmctld.log and $dir/slurmd.log" >&2
    stop
    return 1
}

case "$action" in
    start) start ;;
    stop) stop ;;
    *) echo "usage: cluster.sh start|stop DIR" >&2; exit 2 ;;
esac
