#!/bin/sh
# make anim FARM=slurm (README, "Frames on a cluster") on a real one-node
# Slurm cluster started here as root: munged, slurmctld and slurmd, their
# key, configuration, state and logs in a folder of their own, stopped by
# their pids at the end. Prints "ok - name" or "not ok - name: why" per
# check, as build/unit does; tests/run.sh counts them.
# tests/farm.sh SCRATCH LOCAL SPEC: LOCAL holds a local make anim of
# tests/anim/tiny.pov (SPEC its tiny.zap) at 80x60, which the farm's frames
# must match.
set -u
cd "$(dirname "$0")/.." || exit 3
T=$1 LOCAL=$2 SPEC=$3
ok() { printf 'ok - %s\n' "$1"; }
bad() { printf 'not ok - %s: %s\n' "$1" "$2"; }

if [ "$(id -u)" != 0 ]; then
	bad "the Slurm farm" "it starts munged, slurmctld and slurmd, which needs root: run make test as root"
	exit 0
fi
for c in munged slurmctld slurmd sbatch squeue sinfo; do
	if ! command -v $c >/dev/null; then
		bad "the Slurm farm" "$c is missing: make deps-test installs slurm-wlm and munge"
		exit 0
	fi
done

rm -rf "$T"
mkdir -p "$T"
# the daemons leave the folder they start in: every path they are given
# is absolute
T=$(cd "$T" && pwd)
D=$T/cluster
mkdir -p "$D/state" "$D/spool"
chmod 755 "$T" "$D"
(umask 077 && dd if=/dev/urandom of="$D/munge.key" bs=1024 count=1 2>/dev/null)
# ports of this run's own, so that a cluster already on the machine (or
# another run's) is left alone; the node at 127.0.0.1, whether or not its
# name resolves
port=$((20000 + $$ % 20000))
node=$(hostname -s)
cat >"$D/slurm.conf" <<EOF
ClusterName=zaptest
SlurmctldHost=$node(127.0.0.1)
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$D/munge.sock
SlurmctldPort=$port
SlurmdPort=$((port + 1))
StateSaveLocation=$D/state
SlurmdSpoolDir=$D/spool
SlurmctldPidFile=$D/slurmctld.pid
SlurmdPidFile=$D/slurmd.pid
SlurmctldLogFile=$D/slurmctld.log
SlurmdLogFile=$D/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
MpiDefault=none
ReturnToService=2
NodeName=$node NodeAddr=127.0.0.1 CPUs=$(nproc) State=UNKNOWN
PartitionName=zaptest Nodes=ALL Default=YES MaxTime=INFINITE State=UP
EOF
export SLURM_CONF="$D/slurm.conf"

# stop what was started, by the pids it wrote, and say whether any is left
stop() {
	for d in slurmd slurmctld munged; do
		[ -s "$D/$d.pid" ] && kill "$(cat "$D/$d.pid")" 2>/dev/null
	done
	for i in $(seq 1 50); do
		left=""
		for d in slurmd slurmctld munged; do
			[ -s "$D/$d.pid" ] && kill -0 "$(cat "$D/$d.pid")" 2>/dev/null && left="$left $d"
		done
		[ -z "$left" ] && return 0
		sleep 0.2
	done
	for d in $left; do kill -9 "$(cat "$D/$d.pid")" 2>/dev/null; done
	return 1
}
trap 'stop >/dev/null' EXIT

munged --force --socket="$D/munge.sock" --key-file="$D/munge.key" --pid-file="$D/munged.pid" \
	--log-file="$D/munged.log" --seed-file="$D/munged.seed" &&
	slurmctld -f "$D/slurm.conf" && slurmd -f "$D/slurm.conf" -N "$node"
# at most 30 s: a client that finds no controller can itself take seconds
up="" end=$(($(date +%s) + 30))
while [ "$(date +%s)" -lt $end ]; do
	[ "$(timeout 5 sinfo -h -o %T 2>/dev/null)" = idle ] && up=1 && break
	sleep 0.2
done
if [ -z "$up" ]; then
	bad "a one-node Slurm cluster starts" "$(tail -5 "$D/slurmctld.log" "$D/slurmd.log" "$D/munged.log" 2>&1)"
	exit 0
fi
ok "a one-node Slurm cluster starts (munged, slurmctld, slurmd)"

mk() {
	make --no-print-directory SCENE=tiny ANIM_POV=tests/anim/tiny.pov ANIM_SPEC="$SPEC" ANIM_WIDTH=80 ANIM_HEIGHT=60 "$@"
}
# until the queue is empty (at most 5 minutes)
drain() {
	end=$(($(date +%s) + 300))
	while [ "$(date +%s)" -lt $end ]; do
		q=$(timeout 10 squeue -h 2>/dev/null) && [ -z "$q" ] && return 0
		sleep 0.5
	done
	return 1
}
# same_frames DIR [FRAME...]: the pixels of each frame are the local run's
# exactly, and the files are as long (POV-Ray's PNG carries its render
# time, a tIME chunk and a comment, so the bytes differ there alone)
same_frames() {
	dir=$1
	shift
	for f in ${*:-001 002 003 004 005 006}; do
		[ -f "$dir/frame-$f.png" ] && [ "$(wc -c <"$dir/frame-$f.png")" = "$(wc -c <"$LOCAL/frame-$f.png")" ] &&
			idiff -fail 0 -failpercent 0 -hardfail 0 -warn 0 "$LOCAL/frame-$f.png" "$dir/frame-$f.png" >/dev/null ||
			{ echo "frame $f"; return 1; }
	done
}

# The animation over the farm: 6 tasks, the same frames, then the GIF, the
# MP4 and the sheet.
mk anim FARM=slurm ANIM_DIR="$T/f1" >"$T/f1.log" 2>&1
drain
if grep -q '^zap: submitted 6 frames as Slurm job array [0-9]* (6 tasks of up to 1)' "$T/f1.log" &&
	why=$(same_frames "$T/f1") && [ -s "$T/f1/tiny.gif" ] && [ -s "$T/f1/tiny.mp4" ] && [ -s "$T/f1/sheet.png" ]; then
	ok "make anim FARM=slurm renders the 6 frames as 6 array tasks, the local run's pixels, then the GIF, MP4 and sheet"
else
	bad "make anim FARM=slurm renders the 6 frames" "${why:-} $(tail -5 "$T/f1.log") $(tail -3 "$T"/f1/farm/*.log)"
fi
mk farm-status ANIM_DIR="$T/f1" >"$T/f1.status" 2>&1
grep -q '^zap: 6 frames: 6 done, 0 running, 0 pending, 0 failed, 0 not submitted$' "$T/f1.status" &&
	ok "make farm-status: 6 done" || bad "make farm-status: 6 done" "$(cat "$T/f1.status")"
mk anim FARM=slurm ANIM_DIR="$T/f1" >"$T/f1b.log" 2>&1
drain
grep -q '^zap: every frame is rendered; submitted the GIF, MP4 and sheet as job' "$T/f1b.log" &&
	ok "a second make anim FARM=slurm submits no frame" || bad "a second make anim FARM=slurm submits no frame" "$(cat "$T/f1b.log")"

printf '#!/bin/sh\ncase "$*" in *Zap_Frame=003*) echo "frame 003 fails on purpose" >&2; exit 1 ;; esac\nexec povray "$@"\n' >"$T/badpov"
chmod +x "$T/badpov"
# make -n submits nothing; a submission while the last array is queued
# stops; a frame out of date whose render fails is failed, not done.
mk -n anim FARM=slurm ANIM_DIR="$T/f1" >"$T/dry.log" 2>&1
[ -z "$(squeue -h)" ] && [ "$(wc -l <"$T/f1/farm/jobs")" = 2 ] && ok "make -n anim FARM=slurm submits nothing" ||
	bad "make -n anim FARM=slurm submits nothing" "$(squeue -h; cat "$T/dry.log")"
rm -f "$T/f1/frame-004.png"
mk anim FARM=slurm ANIM_DIR="$T/f1" FARM_ARGS=--begin=now+3600 >"$T/held.log" 2>&1
mk anim FARM=slurm ANIM_DIR="$T/f1" >"$T/again.log" 2>&1
st=$?
held=$(sed -n 's/^zap: submitted 1 frame as Slurm job array \([0-9]*\) .*/\1/p' "$T/held.log")
[ -n "$held" ] && [ $st -ne 0 ] &&
	grep -q "^zap: the last submission, job array $held, is still queued or running" "$T/again.log" &&
	ok "a submission while the last array is queued stops, nothing submitted" ||
	bad "a submission while the last array is queued stops" "$(cat "$T/held.log" "$T/again.log")"
[ -n "$held" ] && scancel "$held"
drain
sleep 1
touch "$SPEC"
mk anim FARM=slurm ANIM_DIR="$T/f1" POVRAY="$T/badpov" >"$T/stale.log" 2>&1
drain
mk farm-status ANIM_DIR="$T/f1" >"$T/stale.status" 2>&1
grep -q '^zap: 6 frames: 5 done, 0 running, 0 pending, 1 failed, 0 not submitted$' "$T/stale.status" &&
	grep -q '^zap: frame 003 failed' "$T/stale.status" && [ -e "$T/f1/frame-003.png" ] &&
	ok "an out-of-date frame whose render fails is failed, its old PNG kept" ||
	bad "an out-of-date frame whose render fails is failed" "$(cat "$T/stale.log" "$T/stale.status")"

# A task that fails (POV-Ray exits 1 on frame 003): farm-status says so,
# the assembly job never runs, and the next submission renders only 003.
mk anim FARM=slurm ANIM_DIR="$T/f2" POVRAY="$T/badpov" >"$T/f2.log" 2>&1
drain
mk farm-status ANIM_DIR="$T/f2" >"$T/f2.status" 2>&1
if grep -q '^zap: 6 frames: 5 done, 0 running, 0 pending, 1 failed, 0 not submitted$' "$T/f2.status" &&
	grep -q '^zap: frame 003 failed, its log .*/f2/farm/task-[0-9]*-2.log$' "$T/f2.status" &&
	grep -q 'CANCELLED\|no longer in the queue' "$T/f2.status" && [ ! -e "$T/f2/tiny.gif" ]; then
	ok "a failed frame: farm-status marks it failed, the assembly job does not run"
else
	bad "a failed frame: farm-status marks it failed, the assembly job does not run" "$(cat "$T/f2.status"; ls "$T/f2")"
fi
mk anim FARM=slurm ANIM_DIR="$T/f2" >"$T/f2b.log" 2>&1
drain
todo=$(ls -t "$T"/f2/farm/todo-* | head -1)
if grep -q '^zap: submitted 1 frame as' "$T/f2b.log" && [ "$(cat "$todo")" = 003 ] && why=$(same_frames "$T/f2") &&
	[ -s "$T/f2/tiny.gif" ]; then
	ok "the next submission renders only the failed frame, and assembles"
else
	bad "the next submission renders only the failed frame" "${why:-} $(cat "$T/f2b.log")"
fi

# FARM_CHUNK=4: two tasks, the same frames.
mk anim FARM=slurm FARM_CHUNK=4 ANIM_DIR="$T/f3" >"$T/f3.log" 2>&1
drain
if grep -q '^zap: submitted 6 frames as Slurm job array [0-9]* (2 tasks of up to 4)' "$T/f3.log" &&
	why=$(same_frames "$T/f3") && [ -s "$T/f3/tiny.mp4" ]; then
	ok "FARM_CHUNK=4 renders the same frames in 2 tasks"
else
	bad "FARM_CHUNK=4 renders the same frames in 2 tasks" "${why:-} $(cat "$T/f3.log")"
fi

# Bad input stops make at once and submits nothing.
mk anim FARM=condor ANIM_DIR="$T/f4" >"$T/f4.log" 2>&1
st=$?
[ $st -ne 0 ] && grep -q "expected FARM=slurm or no FARM, found FARM='condor'" "$T/f4.log" && [ ! -e "$T/f4" ] &&
	[ -z "$(squeue -h)" ] && ok "FARM=condor stops make with a message, nothing submitted" ||
	bad "FARM=condor stops make with a message" "exit $st: $(cat "$T/f4.log")"
mkdir -p "$T/nosbatch"
ln -s "$(command -v make)" "$T/nosbatch/make"
ln -s "$(command -v sh)" "$T/nosbatch/sh"
PATH="$T/nosbatch" make --no-print-directory SCENE=tiny ANIM_POV=tests/anim/tiny.pov ANIM_SPEC="$SPEC" \
	ANIM_DIR="$T/f5" anim FARM=slurm >"$T/f5.log" 2>&1
st=$?
[ $st -ne 0 ] && grep -q "FARM=slurm needs Slurm's sbatch on the PATH: apt-get install slurm-client" "$T/f5.log" &&
	[ ! -e "$T/f5" ] && ok "FARM=slurm without sbatch on the PATH says what to install, nothing submitted" ||
	bad "FARM=slurm without sbatch on the PATH says what to install" "exit $st: $(cat "$T/f5.log")"

if stop; then
	ok "the daemons it started are stopped"
else
	bad "the daemons it started are stopped" "$left were still running; killed"
fi
