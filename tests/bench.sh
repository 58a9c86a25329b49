#!/bin/sh
# make bench: how fast zap and its scenes are, beside the alternatives.
# Measures and prints one table; never fails the build. Every figure is the
# median of RUNS runs (default 3) with the spread (min-max) beside it, and
# the two sides of a comparison alternate run by run in this one
# invocation, so that drift on a shared machine hits both alike.
#
# Images are the issue's sizes divided by DIV (default 4: the 640x480 still
# is rendered at 160x120) so that the whole bench takes under 10 minutes on
# 2 cores; DIV=1 renders the full sizes (hours). The animation runs at
# 320x240 / ADIV (default 4 DIV; the MP4 pads odd sizes).
set -u
cd "$(dirname "$0")/.." || exit 3
# POV-Ray's environment as make runs it (the Makefile's POVENV, which make
# bench passes): every POV-Ray run but the parse rows' plain ones uses it.
POVENV=${POVENV-}
B=build/bench
RUNS=${RUNS:-3}
DIV=${DIV:-4}
ADIV=${ADIV:-$((4 * DIV))}
# the Makefile's, which make bench passes
POVFLAGS=${POVFLAGS:-$(make -s -pn 2>/dev/null | sed -n 's/^POVFLAGS = //p' | head -1)}
rm -rf "$B"
mkdir -p "$B"
t_start=$(date +%s)

# stats V...: "median (min-max)" of the values
med() { printf '%s\n' "$@" | sort -g | awk '{ v[NR] = $1 } END { printf "%.3g", NR % 2 ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }
stats() { printf '%s (%s-%s)' "$(med "$@")" "$(printf '%s\n' "$@" | sort -g | head -1)" "$(printf '%s\n' "$@" | sort -g | tail -1)"; }
ratio() { awk "BEGIN { printf \"%.3g\", $1 / $2 }"; }
# per V...: the median of parse times V for $segs segments, per 10k
per() { awk "BEGIN{printf \"%.2f\", $(med "$@") / $segs * 10000}"; }
row() { printf '| %s | %s | %s | %s |\n' "$1" "$2" "$3" "$4"; }
# goal TARGET MEASURED COND: a line of the targets' table printed at the
# end; COND, an awk expression of the measured figures, is true where the
# issue's target is met
goals=""
goal() {
	goals="$goals$(printf '| %s | %s | %s |' "$1" "$2" "$(awk "BEGIN{print ($3) ? \"met\" : \"not met\"}")")
"
}
# timed CMD...: run it, leave its exit status in $st, wall seconds in $secs,
# peak KiB in $kib and its standard error in $B/last.err
timed() {
	build/peak "$@" >/dev/null 2>"$B/peak.err"
	st=$?
	sed '$d' "$B/peak.err" >"$B/last.err"
	set -- $(tail -1 "$B/peak.err")
	secs=$2 kib=$3
}
# pov SCENE OUT W H LIBDIR [OPTION...]: POV-Ray's wall time in $secs
pov() {
	scene=$1 out=$2 w=$3 h=$4 lib=$5
	shift 5
	timed env $POVENV povray +I"$scene" +O"$out" +W"$w" +H"$h" $POVFLAGS +L"$lib" +Ltemplates "$@"
}
# trace: POV-Ray's own trace seconds from the last pov run
trace() { sed -n 's/.*Trace Time:.*(\([0-9.]*\) seconds).*/\1/p' "$B/last.err"; }
# dump IMAGE: its pixels as text for build/imgcmp
dump() { oiiotool --dumpdata "$1" >"$1.txt"; }
# A main channel only, straight down, of about N segments of length 0.1.
spec() {
	drop=$(awk "BEGIN{print $1 * 0.1 * 0.955}")
	printf 'LIGHTNING(POINT{0, %s, 0}, 1, 0, segment_length = UNIFORM{0.1, 0.1}, max_depth = 0, max_segments = 10000000, style = paper)\n' "$drop" >"$B/n$1.zap"
}
count() { sed -n 's/^#declare Zap_Count = \(.*\);/\1/p' "$1"; }

echo "machine: $(nproc) cores, $(awk '/MemTotal/{printf "%.0f GiB", $2/1048576}' /proc/meminfo), $(sed -n 's/^model name[^:]*: //p' /proc/cpuinfo | head -1)"
echo "povray $(povray --version 2>&1 | sed -n 's/^POV-Ray \([0-9.]*\).*/\1/p' | head -1); $RUNS runs per figure; images at 1/$DIV of the issue's size"
echo "POV-Ray's environment as make runs it: ${POVENV:-(none)}"
echo
row "measure" "size" "median (min-max)" "result"
row "---" "---" "---" "---"

# Generation: zap bolt writing the include, with its peak memory.
# The two smaller are cheap: 2 RUNS + 1 of them, for a steadier median.
kps=""
for n in 10000 100000 1000000; do
	spec $n
	t="" m=""
	runs=$RUNS
	[ "$n" = 1000000 ] || runs=$((2 * RUNS + 1))
	for i in $(seq "$runs"); do
		timed build/zap bolt "$B/n$n.zap" -o "$B/n$n.inc"
		t="$t $secs" m="$m $kib"
	done
	segs=$(count "$B/n$n.inc") bytes=$(wc -c <"$B/n$n.inc")
	rate=$(awk "BEGIN{printf \"%.0f\", $segs / $(med $t)}") kps1=$(awk "BEGIN{printf \"%.2f\", $(med $m) / $segs}")
	row "generation, zap bolt" "$segs segments" "$(stats $t) s" \
		"$rate segments/s; peak $(awk "BEGIN{printf \"%.0f\", $(med $m) / 1024}") MiB, $kps1 KiB per segment; include $(awk "BEGIN{printf \"%.0f bytes per segment, %.0f MB/s\", $bytes / $segs, $bytes / $(med $t) / 1e6}")"
	goal "generation at least 2 million segments/s, $segs segments" "$rate segments/s" "$rate >= 2000000"
	kps="${kps:+$kps, }$kps1 at $segs"
	[ "$n" = 1000000 ] || cp "$B/n$n.inc" "$B/keep$n.inc"
	rm -f "$B/n$n.inc"
	[ "$n" = 10000 ] && kps10k=$kps1
done
goal "memory linear in segments: KiB per segment at 1M no more than at 10k" "$kps KiB per segment" "$kps1 <= $kps10k"

# Strike points: growing Figure 4 (scenes/light.zap) among 10 conductors
# (masts on a ring round ground zero) and 100 obstacles (balls strewn
# through its volume), and without them: zap stats --seeds, the growth
# alone, of 1,000 bolts each, alternating.
sed '$d' scenes/light.zap >"$B/solids.zap"   # its metres_per_unit = 10 with them
awk 'BEGIN { srand(4)
	for (i = 0; i < 10; i++) printf "  conductor = MAST{POINT{%.3f, 1055, %.3f}, %d, 0.1},\n", 830 + 12 * cos(0.6283 * i), 3800 + 12 * sin(0.6283 * i), 2 + i % 4
	for (i = 0; i < 100; i++) printf "  obstacle = SPHERE{POINT{%.3f, %.3f, %.3f}, 0.3},\n", 815 + 30 * rand(), 1060 + 85 * rand(), 3785 + 30 * rand()
	print ")" }' >>"$B/solids.zap"
ts="" tn=""
for i in $(seq "$RUNS"); do
	timed build/zap stats "$B/solids.zap" --seeds 1-1000
	ts="$ts $secs"
	timed build/zap stats scenes/light.zap --seeds 1-1000
	tn="$tn $secs"
done
rs=$(ratio "$(med $ts)" "$(med $tn)")
row "growing Figure 4 among 10 conductors and 100 obstacles, zap stats --seeds" "1,000 bolts" "$(stats $ts) s" \
	"${rs}x the time without them ($(stats $tn) s)"
goal "growing Figure 4 among 100 obstacles and 10 conductors at most 3 times as long as without" "${rs}x" "$rs <= 3"

# Thunder: Figure 4's 30-frame flash (scenes/light.zap, 10 m a unit) heard
# 300 units (3 km) from its channel, 48 kHz, mono; the growth is in it.
tt=""
for i in $(seq "$RUNS"); do
	timed build/zap thunder scenes/light.zap --listener 830,1100,3500 -o "$B/thunder.wav"
	tt="$tt $secs"
done
row "thunder, zap thunder" "Figure 4, 300 units away, 48 kHz" "$(stats $tt) s" \
	"$(ffprobe -v error -show_entries format=duration -of csv=p=0 "$B/thunder.wav") s of sound"
goal "thunder of Figure 4's flash 300 units away in under 1 s" "$(med $tt) s" "$(med $tt) < 1"

# Parsing: POV-Ray's parse time for the include alone and for a scene
# that places Zap_Bolt in it (tests/bench/parse.pov), each as POV-Ray runs
# by itself and as make runs it (POVENV), the four alternating; cheap, so
# 2 RUNS + 1 runs, and the 100k segments RUNS.
# parse LABEL DIR RUNS: the row for DIR/bolt.inc
parse() {
	t00="" t01="" t10="" t11=""
	for i in $(seq "$3"); do
		for how in 0 1; do
			for bolt in 0 1; do
				if [ $how = 0 ]; then e=""; else e=$POVENV; fi
				env $e povray +Itests/bench/parse.pov Declare=Bolt=$bolt +O"$B/parse.png" +W1 +H1 -D +L"$2" +Ltemplates \
					>"$B/parse.log" 2>&1
				v=$(sed -n 's/.*Parse Time:.*(\([0-9.]*\) seconds).*/\1/p' "$B/parse.log")
				eval "t$how$bolt=\"\$t$how$bolt $v\""
			done
		done
	done
	segs=$(count "$2/bolt.inc")
	row "$1" "$segs segments" "$(stats $t00) s$([ "$3" = 1 ] && echo ", 1 run")" \
		"$(per $t00) s per 10k segments; as make runs POV-Ray: $(stats $t10) s, $(per $t10) s per 10k; placing Zap_Bolt too: $(per $t01) s per 10k, as make runs it $(per $t11)"
	goal "parse under 0.3 s per 10k segments, $1, $segs segments" "$(per $t10) s as make runs POV-Ray ($(per $t00) as it comes)" \
		"$(per $t10) < 0.3"
	rm -rf "$2"
}
# The straight main channel of N segments of 0.1 ...
for n in 1000 10000 100000; do
	spec $n
	mkdir -p "$B/p$n"
	build/zap bolt "$B/n$n.zap" -o "$B/p$n/bolt.inc"
	runs=$((2 * RUNS + 1))
	[ "$n" = 100000 ] && runs=$RUNS
	parse "POV-Ray parse" "$B/p$n" "$runs"
done
# ... and a bolt as a scene has one: Figure 4's, with its branches and
# segments 0.1 to 0.25 long, and the same cut 10 times finer (--split)
for split in 1 10; do
	mkdir -p "$B/f$split"
	build/zap bolt scenes/light.zap --split $split -o "$B/f$split/bolt.inc"
	runs=$((2 * RUNS + 1))
	parse "POV-Ray parse, Figure 4 bolt$([ $split = 1 ] || echo ", --split $split")" "$B/f$split" "$runs"
done

# The default still and the alternatives a POV-Ray user would write by
# hand (tests/bench/still.pov), the same segments through the same camera:
# zap render writes the camera of Zap_Frame_Camera for POV-Ray to use.
S=$B/still
mkdir -p "$S"
build/zap bolt scenes/light.zap -o "$S/bolt.inc"
W=$((640 / DIV)) H=$((480 / DIV))
cam=$(awk -v w=$W -v h=$H '
	/^#declare Zap_Min/ { gsub(/[<>;]/, ""); split($4, lo, ",") }
	/^#declare Zap_Max/ { gsub(/[<>;]/, ""); split($4, hi, ",") }
	END {
		a = w / h; t = sin(3.14159265358979 / 12) / cos(3.14159265358979 / 12)
		for (i = 1; i <= 3; i++) { c[i] = (lo[i] + hi[i]) / 2; s[i] = (hi[i] - lo[i]) * 1.12 }
		hh = s[2]; if (s[1] / a > hh) hh = s[1] / a
		d = hh / 2 / t
		printf "--location %.9g,%.9g,%.9g --look-at %.9g,%.9g,%.9g --right %.9g,0,0 --up 0,1,0 --angle %.9g",
			c[1], c[2], c[3] - d - s[3] / 2, c[1], c[2], c[3], a, 2 * atan2(t * a, 1) * 180 / 3.14159265358979
	}' "$S/bolt.inc")
t=""
for i in $(seq "$RUNS"); do
	timed build/zap render scenes/light.zap -o "$S/ref-frame.pfm" --width $W --height $H $cam --pov-camera "$S/camera.inc"
	t="$t $secs"
done
tref=$t
# Accuracy needs the channel several pixels wide: a close-up, 4 units tall
# (orthographic), of the main channel's first segments, in its own directory.
A=$S/close
mkdir -p "$A"
cp "$S/bolt.inc" "$A/"
for kind in glow channel; do
	opt=""
	[ $kind = channel ] && opt=--no-glow
	build/zap render scenes/light.zap -o "$A/ref-$kind.pfm" --width $W --height $H --orthographic \
		--location 830,1148,3700 --look-at 830,1148,3800 --right $(awk "BEGIN{print 4 * $W / $H}"),0,0 --up 0,4,0 \
		$opt --pov-camera "$A/camera.inc"
	dump "$A/ref-$kind.pfm"
done
# each kind: antialiased as make renders, timed; then the close-up at
# pixel centres (-A, linear EXR) to compare with zap render
kinds="zap:0 naive:4 naive1:2 opaque:3 zap_channel:1"
for k in $kinds; do eval "t_${k%:*}=''"; done
for i in $(seq "$RUNS"); do
	for k in $kinds; do
		pov tests/bench/still.pov "$S/${k%:*}.png" $W $H "$S" Declare=Kind=${k#*:}
		eval "t_${k%:*}=\"\$t_${k%:*} $secs\""
	done
done
for k in $kinds; do
	env $POVENV povray +Itests/bench/still.pov +O"$A/${k%:*}.exr" +FE +W$W +H$H +Q9 -A -J -D +WT2 +L"$A" +Ltemplates \
		Declare=Kind=${k#*:} >"$A/${k%:*}.log" 2>&1
	dump "$A/${k%:*}.exr"
done
# acc KIND REF: mean |difference| / mean of the close-up against zap render
acc() { build/imgcmp mean "$A/ref-$2.pfm.txt" "$A/$1.exr.txt" 1000 | awk '{ printf "%.1f%%", 100 * $3 }'; }
row "default still, zap (channel and glow)" "${W}x$H, +A0.0" "$(stats $t_zap) s" \
	"mean difference from zap render $(acc zap glow)"
ra=$(ratio "$(med $t_zap)" "$(med $t_naive)") rb=$(ratio "$(med $t_zap_channel)" "$(med $t_opaque)")
row "(a) naive: an emission-media capsule per segment, a medium per colour, default media" "${W}x$H, +A0.0" "$(stats $t_naive) s" \
	"zap takes ${ra}x the time of (a); mean difference from zap render (no glow) $(acc naive channel)"
row "(a1) the same with one medium, green's w and n for all colours" "${W}x$H, +A0.0" "$(stats $t_naive1) s" \
	"zap takes $(ratio "$(med $t_zap)" "$(med $t_naive1)")x the time of (a1); mean difference from zap render (no glow) $(acc naive1 channel)"
row "zap, glow off (Zap_Channel)" "${W}x$H, +A0.0" "$(stats $t_zap_channel) s" \
	"mean difference from zap render (no glow) $(acc zap_channel channel); the glow costs $(awk "BEGIN{printf \"%.3g\", $(med $t_zap) - $(med $t_zap_channel)}") s on top"
row "(b) opaque cylinders, emission finish" "${W}x$H, +A0.0" "$(stats $t_opaque) s" \
	"zap without glow takes ${rb}x the time of (b); mean difference from zap render (no glow) $(acc opaque channel)"
goal "the default still no slower than (a)" "${ra}x the time of (a)" "$(med $t_zap) <= $(med $t_naive)"
goal "with the glow off, within 3x of (b)" "${rb}x the time of (b)" "$(med $t_zap_channel) <= 3 * $(med $t_opaque)"
row "reference renderer, zap render (the same still)" "${W}x$H, pixel centres" "$(stats $tref) s" \
	"$(ratio "$(med $t_zap)" "$(med $tref)")x faster than POV-Ray's still"

# The same still prefiltered for its frame (README, "Fast renders") with one
# ray a pixel, against the still above, alternating; each against zap
# render --media over 4 x 4 rays a pixel. Then make's whole default step at
# its own 640x480, from a fresh include.
F=$S/prefiltered
mkdir -p "$F"
build/zap bolt scenes/light.zap --frame-view $W,$H,0.06 -o "$F/bolt.inc"
cp "$S/camera.inc" "$F/"
build/zap render scenes/light.zap --frame-view $((4 * W)),$((4 * H)),0.06 --media -o "$F/fine.pfm"
oiiotool "$F/fine.pfm" --resize:filter=box ${W}x$H -o "$F/truth.exr" && dump "$F/truth.exr"
t_aa="" t_pf="" r_aa="" r_pf=""
for i in $(seq "$RUNS"); do
	pov tests/bench/still.pov "$F/aa.png" $W $H "$S"
	t_aa="$t_aa $secs" r_aa="$r_aa $(trace)"
	pov tests/bench/still.pov "$F/pf.png" $W $H "$F" -A
	t_pf="$t_pf $secs" r_pf="$r_pf $(trace)"
done
for k in aa pf; do
	if [ $k = aa ]; then dir=$S aa="+A0.0 +AM1 +R3"; else dir=$F aa=-A; fi
	# shellcheck disable=SC2086
	env $POVENV povray +Itests/bench/still.pov +O"$F/$k.exr" +FE +W$W +H$H +Q9 $aa -J -D +WT2 +L"$dir" +Ltemplates \
		>/dev/null 2>&1
	dump "$F/$k.exr"
done
close() { build/imgcmp verify "$F/truth.exr.txt" "$F/$1.exr.txt" 0.03 0.01 0.99 0.01 | sed 's/ of the reference.*//; s/ within tolerance//'; }
# POV-Ray's start-up, 0.7 s of doing nothing, is most of either's wall
# time at this size: the target is on the trace
rp=$(ratio "$(med $r_aa)" "$(med $r_pf)")
row "default still prefiltered, one ray a pixel" "${W}x$H, -A" "$(stats $t_pf) s" \
	"trace $(stats $r_pf) s, ${rp}x faster than 3 x 3 rays a pixel (trace $(stats $r_aa) s, wall $(stats $t_aa) s); against zap render --media over 4 x 4 rays: $(close pf), 3 x 3 rays $(close aa)"
goal "the prefiltered still's trace at least 4x faster than 3 x 3 rays a pixel" "${rp}x" "$rp >= 4"
t=""
for i in $(seq "$RUNS"); do
	rm -rf build/figure4/640x480 build/figure4.png
	timed make --no-print-directory build/figure4.png WIDTH=640 HEIGHT=480
	t="$t $secs"
done
row "make figure4 (the Figure 4 still), the whole step" "640x480, prefiltered, -A" "$(stats $t) s" "zap bolt and POV-Ray"
goal "make figure4 within 5 s" "$(med $t) s" "$(med $t) <= 5"
# The default scene (style = photo, a cloud base, lit ground): make's whole
# step, and the cloud base's share of its trace (the scene without it).
t="" tc="" tn=""
for i in $(seq "$RUNS"); do
	rm -rf build/default/640x480 build/default.png
	timed make --no-print-directory build/default.png WIDTH=640 HEIGHT=480
	t="$t $secs"
done
sed 's/^Zap_Cloud_Base(.*//' scenes/default.pov >"$F/nocloud.pov"
for i in $(seq "$RUNS"); do
	pov scenes/default.pov "$F/cloud.png" 320 240 build/default/640x480 -A
	tc="$tc $(trace)"
	pov "$F/nocloud.pov" "$F/nocloud.png" 320 240 build/default/640x480 -A
	tn="$tn $(trace)"
done
rc=$(ratio "$(med $tc)" "$(med $tn)")
row "make's default scene, the whole step" "640x480, prefiltered, -A" "$(stats $t) s" \
	"zap bolt and POV-Ray; at 320x240 its trace $(stats $tc) s, ${rc}x the scene's without the cloud base ($(stats $tn) s)"
goal "make's default scene within 5 s (the budget of the default still it replaced)" "$(med $t) s" "$(med $t) <= 5"

# Glowing objects: Figure 7 (two spheres) and Figure 6's still at its
# contact frame (the coach struck), the glow drawn for the camera
# (Zap_Glow_Camera) against the same scene with the model's shells (the
# line declaring it taken out), alternating; then make figure7 at 640x480.
O=$B/glow
mkdir -p "$O"
build/zap model scenes/figure7.soft --prefix Figure7 -o "$O/figure7.inc"
build/zap model scenes/coach.soft --prefix Coach -o "$O/coach.inc"
build/zap model scenes/loco.soft --prefix Loco -o "$O/loco.inc"
build/zap bolt scenes/figure6.zap -o "$O/figure6.inc"
# At half the bench's size, to keep it under 10 minutes.
gw=$((W / 2)) gh=$((H / 2))
for name in figure7 figure6; do
	sed '/^#declare Zap_Glow_Camera = /d' scenes/$name.pov >"$O/$name-shells.pov"
	tc="" ts="" what="Figure 7, two glowing spheres"
	[ $name = figure6 ] && what="Figure 6's still, the coach struck"
	for i in $(seq "$RUNS"); do
		pov scenes/$name.pov "$O/$name.png" $gw $gh "$O"
		tc="$tc $(trace)"
		pov "$O/$name-shells.pov" "$O/$name-shells.png" $gw $gh "$O"
		ts="$ts $(trace)"
	done
	row "$what, the glow drawn for the camera (trace)" "${gw}x$gh, +A0.0" "$(stats $tc) s" \
		"$(ratio "$(med $ts)" "$(med $tc)")x faster than the model's shells (trace $(stats $ts) s)"
done
t=""
for i in $(seq "$RUNS"); do
	rm -f build/figure7.png
	timed make --no-print-directory build/figure7.png
	t="$t $secs"
done
row "make figure7, the whole step" "640x480, +A0.0" "$(stats $t) s" "zap model and POV-Ray"
goal "make figure7 within 10 s" "$(med $t) s" "$(med $t) <= 10"

# Scaling: the same bolt with every segment cut into 10 and 100 (zap bolt
# --split; 100, 8 s and more a run), the same view; then the
# default still at three sizes (-A).
t1=""
for split in 1 10 100; do
	mkdir -p "$S/s$split"
	build/zap bolt scenes/light.zap --split $split -o "$S/s$split/bolt.inc"
	cp "$S/camera.inc" "$S/s$split/"
	t="" tt="" runs=$RUNS
	for i in $(seq "$runs"); do
		pov tests/bench/still.pov "$S/s$split/still.png" $((W / 2)) $((H / 2)) "$S/s$split" -A
		t="$t $secs" tt="$tt $(trace)"
		cp "$B/last.err" "$S/s$split/pov.log"
		[ "$st" = 0 ] || break
	done
	[ $split = 1 ] && t1=$t
	r=$(ratio "$(med $t)" "$(med $t1)")
	[ $split = 10 ] && goal "ten times the segments at most three times the time" "${r}x" "$st == 0 && $r <= 3"
	[ $split = 100 ] && goal "a hundred times the segments at most ten times the time" "${r}x" "$st == 0 && $r <= 10"
	res="${r}x the time of the uncut bolt; trace $(stats $tt) s"
	[ "$st" = 0 ] || res="POV-Ray failed after $secs s (exit $st, 1 run): $(grep -i -A1 'parse error' "$S/s$split/pov.log" | tr -s ' \n' ' ' | cut -c1-120)"
	row "scaling: segments x$split" "$(count "$S/s$split/bolt.inc") segments, $((W / 2))x$((H / 2)), -A" "$(stats $t) s$([ "$runs" = 1 ] && echo ", 1 run")" "$res"
done
t0=""
for size in 1 2 4; do
	t=""
	for i in $(seq "$RUNS"); do
		pov tests/bench/still.pov "$S/size.png" $((W * size / 2)) $((H * size / 2)) "$S" -A
		t="$t $(trace)"
	done
	[ $size = 1 ] && t0=$t
	row "scaling: image size (trace)" "$((W * size / 2))x$((H * size / 2)), -A" "$(stats $t) s" \
		"$(awk "BEGIN{printf \"%.3g\", $(med $t) / $(med $t0)}")x the trace of the smallest, for $((size * size))x the pixels"
done

# Lights: Figure 8 (scenes/figure8.pov) lit by the default K lights and by
# one line light per segment (the paper's reference), side by side.
L=$B/lights
mkdir -p "$L/each" "$L/k"
{ sed '$d' scenes/light.zap; printf 'lights = 0,\n)\n'; } >"$L/each.zap"
build/zap bolt "$L/each.zap" -o "$L/each/light.inc"
build/zap bolt scenes/light.zap -o "$L/k/light.inc"
te="" tk="" we="" wk=""
LW=$((W / 4)) LH=$((H / 4))
for i in $(seq "$RUNS"); do
	for d in each k; do
		pov scenes/figure8.pov "$L/$d/figure8.png" $LW $LH "$L/$d"
		if [ $d = each ]; then te="$te $(trace)" we="$we $secs"; else tk="$tk $(trace)" wk="$wk $secs"; fi
	done
done
for d in each k; do
	env $POVENV povray +Iscenes/figure8.pov +O"$L/$d/figure8.exr" +FE +W$LW +H$LH +Q9 -A -J -D +WT2 +L"$L/$d" +Ltemplates >/dev/null 2>&1
	dump "$L/$d/figure8.exr"
done
lights() { sed -n 's/^#declare Zap_Light_Count = \(.*\);/\1/p' "$L/$1/light.inc"; }
kdiff=$(build/imgcmp mean "$L/each/figure8.exr.txt" "$L/k/figure8.exr.txt" 1000)
worst=$(echo "$kdiff" | sed -n 's/.*worst pixel \([0-9.]*\) .*/\1/p')
worst=${worst:-1} # 1 where the images could not be compared
rk=$(ratio "$(med $te)" "$(med $tk)")
row "Figure 8, one line light per segment (trace)" "$(lights each) lights, ${LW}x$LH, +A0.0" "$(stats $te) s" \
	"wall $(stats $we) s"
row "Figure 8, K line lights (trace)" "$(lights k) lights, ${LW}x$LH, +A0.0" "$(stats $tk) s" \
	"${rk}x faster (wall $(stats $wk) s, $(ratio "$(med $we)" "$(med $wk)")x); at -A against one per segment: $(echo "$kdiff" | sed 's/|/\\|/g')"
goal "K lights at least 10x faster than one per segment, under 2% difference" \
	"${rk}x faster (trace), worst pixel $(awk "BEGIN{printf \"%.1f\", 100 * $worst}")% of its value" \
	"$(med $te) >= 10 * $(med $tk) && $worst < 0.02"

# Looking straight up the main channel from ground zero (tests/upward.pov),
# the worst view for the media: 3 x 3 rays a pixel, the bolt drawn for any
# view, against the bolt prefiltered for this camera and one ray a pixel,
# alternating. A pixel's cost here grows with its footprint, so the
# issue's 48 s to 3 s at 120x90 is kept as a ratio.
U=$B/up
mkdir -p "$U/aa" "$U/pf"
UW=$((120 / DIV)) UH=$((90 / DIV))
build/zap bolt scenes/light.zap -o "$U/aa/bolt.inc"
# a copy that prints its camera, for zap bolt to prefilter for
{ cat tests/upward.pov
  printf '#debug concat("zap-camera: --location ", vstr(3, Zap_End[Last_Main] + <0, 0.01, 0>, ",", 0, 9), " --look-at ", vstr(3, Zap_Start[0], ",", 0, 9), ";\\n")\n'
} >"$U/upward.pov"
env $POVENV povray +I"$U/upward.pov" +O"$U/cam.png" +W1 +H1 -D +L"$U/aa" +Ltemplates >"$U/cam.log" 2>&1
ucam=$(tr '\n' ' ' <"$U/cam.log" | sed -n 's/.*zap-camera: \([^;]*\);.*/\1/p')
build/zap bolt scenes/light.zap $ucam --angle 40 --width $UW --height $UH -o "$U/pf/bolt.inc"
tu="" tp=""
for i in $(seq "$RUNS"); do
	pov "$U/upward.pov" "$U/aa.exr" $UW $UH "$U/aa" +FE
	tu="$tu $(trace)"
	pov "$U/upward.pov" "$U/pf.exr" $UW $UH "$U/pf" +FE -A
	tp="$tp $(trace)"
done
dump "$U/aa.exr"
dump "$U/pf.exr"
ru=$(ratio "$(med $tu)" "$(med $tp)")
row "up the channel from ground zero, prefiltered, one ray a pixel (trace)" "${UW}x$UH, -A" "$(stats $tp) s" \
	"${ru}x faster than 3 x 3 rays a pixel (trace $(stats $tu) s); against it: $(build/imgcmp verify "$U/aa.exr.txt" "$U/pf.exr.txt" 0.03 0.01 0.99 0.01 | sed 's/ of the reference.*//; s/ within tolerance//')"
goal "up the channel 16x faster than 3 x 3 rays a pixel (the issue's 48 s to 3 s)" "${ru}x" "$ru >= 16"

# A user's own landscape (tests/bench/landscape.pov): a tree struck, a
# house, the bolt's lights in a light group, prefiltered for its camera
# and rendered as make renders the strike; with one bolt and with two,
# each with its lights and without them, alternating.
N=$B/landscape
mkdir -p "$N"
NW=$((320 / DIV)) NH=$((240 / DIV))
ncam="--location 852,1060,3758 --look-at 832,1061.3,3800 --angle 55 --width $NW --height $NH"
# shellcheck disable=SC2086
build/zap bolt tests/bench/landscape.zap $ncam -o "$N/bolt.inc"
# shellcheck disable=SC2086
build/zap bolt tests/bench/landscape2.zap --prefix Zap2 $ncam -o "$N/bolt2.inc"
OBJ=$(make -s -pn 2>/dev/null | sed -n 's/^OBJECTFLAGS *= //p' | head -1)
for v in 1:1 1:0 2:1 2:0; do eval "t_l${v%:*}${v#*:}=''"; done
for i in $(seq "$RUNS"); do
	for v in 1:1 1:0 2:1 2:0; do
		timed env $POVENV povray +Itests/bench/landscape.pov +O"$N/l$v.png" +W$NW +H$NH $OBJ +L"$N" +Ltemplates \
			Declare=Bolts=${v%:*} Declare=Lights=${v#*:}
		eval "t_l${v%:*}${v#*:}=\"\$t_l${v%:*}${v#*:} \$(trace)\""
	done
done
for b in 1 2; do
	eval "tl=\$t_l${b}1 t0=\$t_l${b}0"
	rl=$(ratio "$(med $tl)" "$(med $t0)")
	row "a user's landscape, $b bolt$([ $b = 2 ] && echo s) and their lights (trace)" "${NW}x$NH, prefiltered, +A0.1 +AM2 +R1" \
		"$(stats $tl) s" "${rl}x the trace without the lights ($(stats $t0) s)"
	goal "a user's landscape, $b bolt$([ $b = 2 ] && echo s): the lights at most double the trace" "${rl}x" "$rl <= 2"
	goal "a user's landscape, $b bolt$([ $b = 2 ] && echo s), within $((10 * b)) s at 320x240, $(awk "BEGIN{printf \"%.3g\", 10 * $b / $DIV / $DIV}") s here" \
		"$(med $tl) s" "$(med $tl) <= 10 * $b / $DIV / $DIV"
done

# make's stills of the scenes with objects, each the whole step (the bolt
# prefiltered for the scene's camera), alternating, at half the issue's
# 640x480 (DIV 4), its targets a quarter: POV-Ray's start-up and the parse
# do not shrink with the pixels, so that is the harder test.
SD=$((DIV > 1 ? DIV / 2 : 1))
SW=$((640 / SD)) SH=$((480 / SD))
for k in figure8 strike figure6; do eval "t_$k=''"; done
for i in $(seq "$RUNS"); do
	for k in figure8 strike figure6; do
		rm -rf build/$k build/$k.png
		timed make --no-print-directory build/$k.png WIDTH=$SW HEIGHT=$SH
		eval "t_$k=\"\$t_$k $secs\""
	done
done
for k in figure8:15 strike:20 figure6:30; do
	eval "t=\$t_${k%:*}"
	row "make ${k%:*}, the whole step" "${SW}x$SH, prefiltered, +A0.1 +AM2 +R1" "$(stats $t) s" "zap bolt and POV-Ray"
	goal "make ${k%:*} within ${k#*:} s at 640x480, $(awk "BEGIN{printf \"%.3g\", ${k#*:} / $SD / $SD}") s here" "$(med $t) s" \
		"$(med $t) <= ${k#*:} / $SD / $SD"
done
rm -f build/figure8.png build/strike.png build/figure6.png

# Animation: the default animation (Figure 6, 30 frames, prefiltered)
# through make -j2, from nothing.
AW=$((320 / ADIV)) AH=$((240 / ADIV))
t=""
for i in $(seq "$RUNS"); do
	rm -rf "$B/anim"
	timed make --no-print-directory -j2 anim ANIM_DIR="$B/anim" ANIM_WIDTH=$AW ANIM_HEIGHT=$AH
	t="$t $secs"
done
frames=$(ls "$B"/anim/frame-*.png 2>/dev/null | wc -l)
row "animation, make -j2 anim (Figure 6)" "$frames frames, ${AW}x$AH" "$(stats $t) s" \
	"$(awk "BEGIN{printf \"%.1f\", $frames * 60 / $(med $t)}") frames per minute"

total=$(($(date +%s) - t_start))
goal "make bench under 10 minutes" "$total s" "$total < 600"
echo
echo "The issue's targets, from the figures above:"
echo
echo "| target | measured | |"
echo "| --- | --- | --- |"
printf '%s' "$goals"
echo
echo "bench: $total s in all"
