#!/usr/bin/env bash
# A one-node Slurm on this machine, for the cluster tests and perf/slurm_overhead.py.
#
#   sudo tests/cluster/setup_local_slurm.sh                     # accounting on (slurmdbd + MariaDB)
#   sudo tests/cluster/setup_local_slurm.sh --accounting none   # a cluster without accounting
#
# Debian 12 (bookworm), as root. Installs munge, slurm-wlm, slurmdbd and mariadb-server when
# they are missing, writes a one-node configuration (cluster "modallock", partition "main" with
# every CPU of this machine), starts the daemons directly when there is no systemd (this is
# written for containers and CI virtual machines), creates the cluster, the account "modallock"
# and the calling user's association with sacctmgr, and waits until sinfo shows the node idle.
# Idempotent: on a machine already set up in the same mode it only checks that the daemons
# answer (a second call takes a second or two). Switching mode restarts slurmctld and slurmd.
#
# Exit codes: 0 ready; 2 this machine cannot have the local Slurm (not root, not Debian,
# packages unavailable) -- the cluster tests are then skipped with this script's message;
# 1 anything else (see the daemons' logs under /var/log/slurm and /var/log/mysql).
set -euo pipefail

ACCOUNTING=slurmdbd
while [[ $# -gt 0 ]]; do
    case "$1" in
        --accounting)
            case "${2:-}" in
                slurmdbd|none) ACCOUNTING="$2" ;;
                *) echo "setup_local_slurm: --accounting takes 'slurmdbd' or 'none', not '${2:-}'" >&2; exit 1 ;;
            esac
            shift 2 ;;
        -h|--help) sed -n '2,17p' "$0"; exit 0 ;;
        *) echo "setup_local_slurm: unknown argument '$1' (see --help)" >&2; exit 1 ;;
    esac
done

say() { echo "setup_local_slurm: $*" >&2; }
impossible() { say "cannot set up a local Slurm here: $*"; exit 2; }

[[ $(id -u) -eq 0 ]] || impossible "run as root (it installs packages and starts daemons)"
[[ -r /etc/debian_version ]] && command -v apt-get >/dev/null || impossible "not a Debian system (needs apt-get)"

CLUSTER=modallock
ACCOUNT=modallock
PARTITION=main
# the user whose association is made: the one who called sudo, else root
SUBMIT_USER=${SUDO_USER:-root}
DB_NAME=slurm_acct_db
DB_USER=slurm
DB_PASS=modallock-local-slurm  # a local test database reachable only through the socket / localhost
HOST=$(hostname -s)
CPUS=$(nproc --all)
# Slurm's RealMemory must not exceed what slurmd finds, else the node is drained
MEM_MB=$(awk '/MemTotal/ {print int($2 / 1024 * 0.95)}' /proc/meminfo)
CONF=/etc/slurm
RUN=/run/slurm
LOGDIR=/var/log/slurm

PACKAGES=(munge slurm-wlm slurm-client slurmdbd mariadb-server)
missing=()
for p in "${PACKAGES[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [[ ${#missing[@]} -gt 0 ]]; then
    say "installing ${missing[*]}"
    export DEBIAN_FRONTEND=noninteractive
    { apt-get update -q && apt-get install -y -q --no-install-recommends "${missing[@]}"; } >/tmp/setup_local_slurm.apt.log 2>&1 \
        || impossible "apt-get install ${missing[*]} failed (see /tmp/setup_local_slurm.apt.log)"
fi

# never overwrite the configuration of a real cluster
if [[ -f "$CONF/slurm.conf" ]] && ! head -1 "$CONF/slurm.conf" | grep -q "setup_local_slurm.sh"; then
    impossible "$CONF/slurm.conf exists and was not written by this script (a real cluster's is left alone)"
fi

mkdir -p "$CONF" "$RUN" "$LOGDIR" /var/spool/slurmctld /var/spool/slurmd /run/munge /run/mysqld
chown slurm:slurm "$RUN" "$LOGDIR" /var/spool/slurmctld
chown munge:munge /run/munge
chown mysql:mysql /run/mysqld

# ---------------------------------------------------------------- configuration
# Written to a temporary file first; a daemon is restarted only when its file changed.
write_if_changed() {  # write_if_changed FILE MODE OWNER < content; exit status 0 if changed
    local file=$1 mode=$2 owner=$3 tmp
    tmp=$(mktemp)
    cat >"$tmp"
    if [[ -f "$file" ]] && cmp -s "$tmp" "$file"; then
        rm -f "$tmp"
        return 1
    fi
    install -m "$mode" -o "${owner%:*}" -g "${owner#*:}" "$tmp" "$file"
    rm -f "$tmp"
    return 0
}

if [[ $ACCOUNTING == slurmdbd ]]; then
    ACCOUNTING_LINES="AccountingStorageType=accounting_storage/slurmdbd
AccountingStorageHost=localhost
AccountingStorageEnforce=associations"
else
    ACCOUNTING_LINES="AccountingStorageType=accounting_storage/none"
fi

slurm_conf_changed=0
write_if_changed "$CONF/slurm.conf" 644 root:root <<EOF && slurm_conf_changed=1 || true
# Written by modallock's tests/cluster/setup_local_slurm.sh (accounting: $ACCOUNTING)
ClusterName=$CLUSTER
SlurmctldHost=$HOST(127.0.0.1)
SlurmUser=slurm
AuthType=auth/munge
StateSaveLocation=/var/spool/slurmctld
SlurmdSpoolDir=/var/spool/slurmd
SlurmctldPidFile=$RUN/slurmctld.pid
SlurmdPidFile=$RUN/slurmd.pid
SlurmctldLogFile=$LOGDIR/slurmctld.log
SlurmdLogFile=$LOGDIR/slurmd.log
# no systemd and no cgroup delegation here
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/linux
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
# jobs run at the nice value of the process that submitted them (nice -n 10 snakemake ...)
PropagatePrioProcess=1
# finished jobs stay visible to squeue for 5 min (the executor's squeue status command needs it)
MinJobAge=300
$ACCOUNTING_LINES
JobCompType=jobcomp/none
NodeName=$HOST NodeAddr=127.0.0.1 CPUs=$CPUS RealMemory=$MEM_MB State=UNKNOWN
PartitionName=$PARTITION Nodes=$HOST Default=YES MaxTime=INFINITE State=UP
EOF

# Slurm 22.05 has no CgroupPlugin=disabled; autodetect + IgnoreSystemd lets slurmd start
write_if_changed "$CONF/cgroup.conf" 644 root:root <<EOF && slurm_conf_changed=1 || true
CgroupPlugin=autodetect
IgnoreSystemd=yes
EOF

dbd_conf_changed=0
write_if_changed "$CONF/slurmdbd.conf" 600 slurm:slurm <<EOF && dbd_conf_changed=1 || true
AuthType=auth/munge
DbdHost=localhost
SlurmUser=slurm
PidFile=$RUN/slurmdbd.pid
LogFile=$LOGDIR/slurmdbd.log
StorageType=accounting_storage/mysql
StorageHost=localhost
StorageUser=$DB_USER
StoragePass=$DB_PASS
StorageLoc=$DB_NAME
EOF

# ---------------------------------------------------------------- daemons
# alive PIDFILE: the daemon of that pid file runs
alive() { [[ -s "$1" ]] && kill -0 "$(cat "$1")" 2>/dev/null; }

# stop PIDFILE NAME: end the daemon of that pid file (only it) and wait for it
stop() {
    local pidfile=$1 name=$2 pid i
    alive "$pidfile" || return 0
    pid=$(cat "$pidfile")
    say "restarting $name (pid $pid): its configuration changed"
    kill "$pid"
    for i in $(seq 1 100); do kill -0 "$pid" 2>/dev/null || return 0; sleep 0.1; done
    say "$name (pid $pid) did not stop within 10 s"
    exit 1
}

# wait_for SECONDS DESCRIPTION COMMAND...: poll COMMAND every 0.5 s
wait_for() {
    local seconds=$1 what=$2 i
    shift 2
    for i in $(seq 1 $((seconds * 2))); do "$@" >/dev/null 2>&1 && return 0; sleep 0.5; done
    say "timed out after ${seconds} s waiting for $what"
    exit 1
}

if ! munge -n 2>/dev/null | unmunge >/dev/null 2>&1; then
    [[ -s /etc/munge/munge.key ]] || { mungekey --create --keyfile=/etc/munge/munge.key && chown munge:munge /etc/munge/munge.key && chmod 400 /etc/munge/munge.key; }
    say "starting munged"
    runuser -u munge -- /usr/sbin/munged
    wait_for 10 "munged" sh -c 'munge -n | unmunge'
fi

if [[ $ACCOUNTING == slurmdbd ]]; then
    if ! mysqladmin --protocol=socket ping >/dev/null 2>&1; then
        say "starting MariaDB"
        [[ -d /var/lib/mysql/mysql ]] || mariadb-install-db --user=mysql >/dev/null
        (cd / && setsid mysqld_safe --user=mysql >/dev/null 2>&1 < /dev/null &)
        wait_for 60 "MariaDB" mysqladmin --protocol=socket ping
    fi
    mysql --protocol=socket <<EOF
CREATE DATABASE IF NOT EXISTS $DB_NAME;
CREATE USER IF NOT EXISTS '$DB_USER'@'localhost' IDENTIFIED BY '$DB_PASS';
GRANT ALL ON $DB_NAME.* TO '$DB_USER'@'localhost';
FLUSH PRIVILEGES;
EOF
    [[ $dbd_conf_changed -eq 1 ]] && stop "$RUN/slurmdbd.pid" slurmdbd
    if ! alive "$RUN/slurmdbd.pid"; then
        say "starting slurmdbd"
        /usr/sbin/slurmdbd
    fi
    wait_for 60 "slurmdbd" sacctmgr -n list cluster
    # the cluster before slurmctld registers with slurmdbd; then the account and association
    sacctmgr -n list cluster format=cluster%64 | grep -qw "$CLUSTER" \
        || sacctmgr -i add cluster "$CLUSTER" >/dev/null
    sacctmgr -n list account format=account%64 | grep -qw "$ACCOUNT" \
        || sacctmgr -i add account "$ACCOUNT" cluster="$CLUSTER" description="modallock tests" organization=modallock >/dev/null
    for user in root "$SUBMIT_USER"; do
        sacctmgr -n list association cluster="$CLUSTER" user="$user" format=account%64 | grep -qw "$ACCOUNT" \
            || sacctmgr -i add user "$user" account="$ACCOUNT" cluster="$CLUSTER" defaultaccount="$ACCOUNT" >/dev/null
    done
fi

if [[ $slurm_conf_changed -eq 1 ]]; then
    stop "$RUN/slurmctld.pid" slurmctld
    stop "$RUN/slurmd.pid" slurmd
fi
if ! alive "$RUN/slurmctld.pid"; then
    say "starting slurmctld"
    /usr/sbin/slurmctld
fi
wait_for 60 "slurmctld" scontrol ping
if ! alive "$RUN/slurmd.pid"; then
    say "starting slurmd"
    /usr/sbin/slurmd
fi

node_state() { sinfo -h -n "$HOST" -o %T 2>/dev/null | head -1; }
for i in $(seq 1 120); do
    state=$(node_state)
    case "$state" in
        idle|mixed|allocated) break ;;
        # a node drained or down by an earlier configuration: back into service
        drain*|down*|inval*) scontrol update nodename="$HOST" state=resume >/dev/null 2>&1 || true ;;
    esac
    sleep 0.5
done
case "$state" in
    idle|mixed|allocated) ;;
    *) say "node $HOST is '$state' after 60 s (see $LOGDIR/slurmd.log and $LOGDIR/slurmctld.log)"; exit 1 ;;
esac
say "ready: cluster $CLUSTER, partition $PARTITION, node $HOST ($CPUS CPUs, $MEM_MB MB) $state, accounting $ACCOUNTING"
