#!/bin/sh
# farm.sh: the Slurm side of make anim FARM=slurm (farm.mk; README,
# "Frames on a cluster"). Every job runs in the folder make ran in, on a
# file system the nodes share, through the very make targets a local run
# uses, so a frame has the same pixels wherever it is rendered.
#   submit DIR NAME CHUNK CPUS [SBATCH OPTION...]: DIR/farm/dry-run is
#     make's dry run of the frames; the frames it would render, one a
#     line, go to DIR/farm/todo-XXXXXX, and one job array's task k renders
#     lines k CHUNK + 1 to (k + 1) CHUNK of it; then a job makes the GIF,
#     the MP4 and the sheet once every task has succeeded
#   frames DIR TODO CHUNK VARS: array task $SLURM_ARRAY_TASK_ID's frames
#   assemble VARS: the GIF, the MP4 and the sheet
#   status DIR FRAME...: how many frames are done, running, pending,
#     failed, or not submitted
set -u

# make's own variables from the command line (the part of MAKEFLAGS after
# " -- ", in make's own quoting) reach the jobs in a file, whatever sbatch
# exports, so they render what the user asked for; make's options and its
# job server (whose pipes stay behind) do not.
command_vars() {
	m=" ${MAKEFLAGS:-}"
	case $m in
	*" -- "*) printf -- '-- %s\n' "${m#* -- }" ;;
	*) echo ;;
	esac
}
plain_make() {
	MAKEFLAGS=$(cat "$1") || exit 1
	export MAKEFLAGS
	unset MAKELEVEL MFLAGS MAKEOVERRIDES
}

# the job id sbatch --parsable printed, without a cluster name
job_id() { sed 's/;.*//'; }

case ${1:-} in
submit)
	dir=$2 name=$3 chunk=$4 cpus=$5
	shift 5
	# one submission at a time: two would render the same frames at once
	last=$(tail -n 1 "$dir/farm/jobs" 2>/dev/null | cut -d' ' -f1)
	if [ -n "$last" ] && [ "$last" != - ] && [ -n "$(squeue -h -r -j "$last" -t PENDING,RUNNING,CONFIGURING 2>/dev/null)" ]; then
		rm -f "$dir/farm/dry-run"
		echo "zap: the last submission, job array $last, is still queued or running: wait for it (make farm-status) or scancel $last" >&2
		exit 1
	fi
	todo=$(mktemp "$dir/farm/todo-XXXXXX") && vars="$todo.vars" &&
		sed -n 's/^: zap-frame //p' "$dir/farm/dry-run" >"$todo" && command_vars >"$vars" || exit 1
	rm -f "$dir/farm/dry-run"
	n=$(grep -c . "$todo")
	jid="" aid=""
	if [ "$n" -gt 0 ]; then
		tasks=$(((n + chunk - 1) / chunk))
		out=$(sbatch --parsable --job-name="zap-$name" --array=0-$((tasks - 1)) --cpus-per-task="$cpus" \
			--output="$dir/farm/task-%A-%a.log" "$@" "$0" frames "$dir" "$todo" "$chunk" "$vars") ||
			{ rm -f "$todo" "$vars"; exit 1; }
		jid=$(echo "$out" | job_id)
	fi
	# after the array, or at once when every frame is rendered; cancelled
	# (never run) if a task fails
	out=$(sbatch --parsable --job-name="zap-$name-assemble" ${jid:+--dependency=afterok:$jid} \
		--kill-on-invalid-dep=yes --output="$dir/farm/assemble-%j.log" "$@" "$0" assemble "$vars") && aid=$(echo "$out" | job_id)
	echo "${jid:--} ${aid:--} $chunk $todo" >>"$dir/farm/jobs"
	[ -n "$aid" ] || { echo "zap: sbatch did not take the assembly job; once the frames are done, make anim FARM=slurm again submits it" >&2; exit 1; }
	if [ "$n" -gt 0 ]; then
		[ "$n" = 1 ] && what="1 frame" || what="$n frames"
		echo "zap: submitted $what as Slurm job array $jid ($tasks tasks of up to $chunk), the GIF, MP4 and sheet as job $aid after it"
	else
		echo "zap: every frame is rendered; submitted the GIF, MP4 and sheet as job $aid"
	fi
	echo "zap: make farm-status with the same variables reports the frames"
	;;
frames)
	dir=$2 todo=$3 chunk=$4
	k=${SLURM_ARRAY_TASK_ID:?farm.sh frames runs as a Slurm array task}
	plain_make "$5"
	mine=$(sed -n "$((k * chunk + 1)),$((k * chunk + chunk))p" "$todo")
	log="$dir/farm/task-${SLURM_ARRAY_JOB_ID:-0}-$k.log"
	# cancelled or out of time: Slurm's TERM marks failed each frame not
	# rendered since the submission (a frame being rendered is marked
	# already, until it succeeds)
	trap 'for f in $mine; do [ "$dir/frame-$f.png" -nt "$todo" ] || echo "$log" >"$dir/farm/failed-$f"; done; exit 143' TERM
	st=0
	for f in $mine; do
		echo "$log" >"$dir/farm/failed-$f"
		if make ZAP_FARM_TASK=1 FARM= "$dir/frame-$f.png"; then
			rm -f "$dir/farm/failed-$f"
		else
			st=1
		fi
	done
	exit $st
	;;
assemble)
	plain_make "$2"
	exec make ZAP_FARM_TASK=1 FARM= anim
	;;
status)
	dir=$2
	shift 2
	frames=$*
	# the last submission: its array, assembly job, chunk and frame list
	set -- $(tail -n 1 "$dir/farm/jobs" 2>/dev/null)
	jid=${1:-} aid=${2:-} chunk=${3:-1} todo=${4:-/dev/null}
	states="" astate=""
	if [ -n "$jid" ] && command -v squeue >/dev/null; then
		# "task state" while Slurm remembers the job; once it forgets, the
		# frame files and the failure marks say the rest
		[ "$jid" = - ] || states=$(squeue -h -r -t all -j "$jid" -o '%K %T' 2>/dev/null)
		[ "$aid" = - ] || astate=$(squeue -h -t all -j "$aid" -o '%T' 2>/dev/null)
	fi
	for f in $frames; do
		line=$(grep -n -x "$f" "$todo" 2>/dev/null | cut -d: -f1)
		state=""
		[ -z "$line" ] || state=$(echo "$states" | awk -v k=$(((line - 1) / chunk)) '$1 == k { print $2 }')
		case $state in
		RUNNING | PENDING | CONFIGURING | COMPLETING) echo "$state $f" ;;
		*)
			# a mark newer than the frame: its last render failed (the
			# frame before it stays, out of date)
			if [ -e "$dir/farm/failed-$f" ] && [ ! "$dir/frame-$f.png" -nt "$dir/farm/failed-$f" ] ||
				{ [ ! -e "$dir/frame-$f.png" ] && [ -n "$state" ] && [ "$state" != COMPLETED ]; }; then
				echo "failed $f $(cat "$dir/farm/failed-$f" 2>/dev/null)"
			elif [ -e "$dir/frame-$f.png" ]; then
				echo "done $f"
			else
				echo "unsubmitted $f"
			fi
			;;
		esac
	done | awk -v aid="$aid" -v astate="$astate" '
		{ n[$1]++; all++ }
		$1 == "failed" { bad = bad sprintf("zap: frame %s failed%s\n", $2, $3 != "" ? ", its log " $3 : "") }
		END { printf "zap: %d frames: %d done, %d running, %d pending, %d failed, %d not submitted\n", all, n["done"],
		          n["RUNNING"] + n["COMPLETING"], n["PENDING"] + n["CONFIGURING"], n["failed"], n["unsubmitted"]
		      printf "%s", bad
		      if (aid != "" && aid != "-")
		          printf "zap: the GIF, MP4 and sheet: job %s, %s\n", aid, astate != "" ? astate : "no longer in the queue" }'
	;;
*)
	echo "usage: farm.sh submit|frames|assemble|status ... (templates/farm.mk runs it)" >&2
	exit 2
	;;
esac
