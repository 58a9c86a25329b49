#!/bin/sh
# The whole suite (make test): unit known answers, spec cases, command line,
# determinism, golden text and golden images. Ends with "N passed, N failed".
# With --goldens, rewrites the golden files instead (make goldens).
set -u
cd "$(dirname "$0")/.." || exit 3
ZAP=build/zap
T=build/test
TOP=$(pwd)
POVRAY=${POVRAY:-povray}
# POV-Ray's flags are the Makefile's, which make test passes: POVFLAGS the
# shipped renders', FASTFLAGS one ray a pixel without jitter, the
# measuring renders'
makevar() { ${MAKE:-make} -s -pn 2>/dev/null | sed -n "s/^$1 = //p" | head -1; }
POVFLAGS=${POVFLAGS:-$(makevar POVFLAGS)}
FASTFLAGS=${FASTFLAGS:-$(makevar FASTFLAGS)}
# idiff thresholds as in OpenImageIO's testsuite; exit 1 is a warning
IDIFF="-a -fail 0.004 -failpercent 0.02 -hardfail 0.012 -warn 0.008 -warnpercent 0.02"
pass=0
fail=0
rm -rf "$T"
mkdir -p "$T"

ok() { pass=$((pass + 1)); printf 'ok - %s\n' "$1"; }
bad() {
	fail=$((fail + 1))
	printf 'FAIL - %s\n' "$1"
	if [ $# -gt 1 ]; then printf '%s\n' "$2" | sed 's/^/    /'; fi
}
# expect NAME STATUS COMMAND...: the command exits with STATUS
expect() {
	name=$1 want=$2
	shift 2
	"$@" >"$T/out" 2>"$T/err"
	got=$?
	cat "$T/err" >>"$T/stderr"
	if [ "$got" = "$want" ]; then ok "$name"; else bad "$name" "exit $got, want $want: $(cat "$T/err")"; fi
}
# render SCENE OUT W H LIBDIR [OPTION]
render() {
	$POVRAY +I"$1" +O"$2" +W"$3" +H"$4" $POVFLAGS +L"$5" +Ltemplates ${6:-} >"$2.log" 2>&1
}
# Debian's povray-examples, for a bolt dropped into scenes of others
EXAMPLES=/usr/share/povray-3.7/scenes
# The golden images, NAME:SCENE:W:H:OPTION, rendered with build/test as the
# library directory (it holds light.inc, default.inc and strike.inc).
GOLDEN_IMAGES="default:scenes/default.pov:160:120:
figure4:scenes/figure4.pov:160:120:
figure5-none:scenes/figure5.pov:48:96:Declare=Glow=0
figure5-blue:scenes/figure5.pov:48:96:Declare=Glow=1
figure5-red:scenes/figure5.pov:48:96:Declare=Glow=2
figure8:scenes/figure8.pov:96:72:
strike:scenes/strike.pov:96:72:
figure7:scenes/figure7.pov:96:72:
figure6-006:scenes/figure6.pov:96:72:Declare=Zap_Frame=6
figure6-008:scenes/figure6.pov:96:72:Declare=Zap_Frame=8
examples-landscape:tests/examples/landscape.pov:96:72:+L$EXAMPLES
examples-fog:tests/examples/fog.pov:96:72:+L$EXAMPLES
examples-sunset:tests/examples/sunset.pov:96:72:+L$EXAMPLES
types-cloud_to_ground:scenes/types.pov:96:72:Declare=Kind=0
types-ground_to_cloud:scenes/types.pov:96:72:Declare=Kind=1
types-cloud_to_cloud:scenes/types.pov:96:72:Declare=Kind=2
types-cloud_to_air:scenes/types.pov:96:72:Declare=Kind=3
types-intracloud:scenes/types.pov:96:72:Declare=Kind=4
storm-031:scenes/storm.pov:96:72:Declare=Zap_Frame=31
storm-150:scenes/storm.pov:96:72:Declare=Zap_Frame=150"

# the models and Figure 6's frames 6 (before the contact) and 8 (at it)
golden_includes() {
	$ZAP bolt scenes/default.zap -o "$T/default.inc" &&
		$ZAP model scenes/figure7.soft --prefix Figure7 -o "$T/figure7.inc" &&
		$ZAP model scenes/coach.soft --prefix Coach -o "$T/coach.inc" &&
		$ZAP model scenes/loco.soft --prefix Loco -o "$T/loco.inc" &&
		$ZAP bolt scenes/figure6.zap --frame 6 -o "$T/figure6-006.inc" &&
		$ZAP bolt scenes/figure6.zap --frame 8 -o "$T/figure6-008.inc" &&
		$ZAP bolt tests/examples/landscape.zap -o "$T/landscape.inc" &&
		$ZAP bolt tests/examples/fog.zap -o "$T/fog.inc" &&
		$ZAP bolt tests/examples/sunset.zap -o "$T/sunset.inc" &&
		for k in cloud_to_ground ground_to_cloud cloud_to_cloud cloud_to_air intracloud; do
			$ZAP bolt scenes/types/$k.zap -o "$T/$k.inc" || return 1
		done &&
		$ZAP bolt scenes/storm.zap --frame 31 -o "$T/storm-031.inc" &&
		$ZAP bolt scenes/storm.zap --frame 150 -o "$T/storm-150.inc"
}

if [ "${1:-}" = --goldens ]; then
	$ZAP bolt tests/golden/small.zap -o tests/golden/small.inc || exit 1
	$ZAP bolt scenes/light.zap -o "$T/light.inc" || exit 1
	$ZAP bolt scenes/strike.zap -o "$T/strike.inc" || exit 1
	golden_includes || exit 1
	for g in $GOLDEN_IMAGES; do
		IFS=: read -r name scene w h opt <<EOF
$g
EOF
		render "$scene" "tests/golden/$name.png" "$w" "$h" "$T" "$opt" || { cat "tests/golden/$name.png.log"; exit 1; }
		echo "zap: rewrote tests/golden/$name.png"
	done
	rm -f tests/golden/*.log
	echo "zap: rewrote tests/golden/small.inc; look at every golden before committing"
	exit 0
fi

echo "# unit known answers (normal build, then sanitizers)"
for u in build/unit build/asan/unit; do
	$u >"$T/unit.out" 2>&1
	status=$?
	sed -n "s|^ok - |ok - ${u#build/}: |p" "$T/unit.out"
	pass=$((pass + $(grep -c '^ok - ' "$T/unit.out")))
	n=$(grep -c '^not ok' "$T/unit.out")
	if [ "$n" -gt 0 ] || [ $status -ne 0 ]; then
		fail=$((fail + (n > 0 ? n : 1)))
		grep -v '^ok - ' "$T/unit.out" | sed 's/^/FAIL - /'
	fi
done

# cases COMMAND EXT MARKER FILE...: each FILE with a .err beside it must
# fail with exactly that message and exit 1; the others must succeed
# without a word and write an include holding MARKER; under both builds.
cases() {
	cmd=$1 ext=$2 marker=$3
	shift 3
	for z in build/zap build/asan/zap; do
		for f in "$@"; do
			dir=$(dirname "$f") base=$(basename "$f" ".$ext")
			(cd "$dir" && "$TOP/$z" "$cmd" "$base.$ext" -o -) >"$T/case.inc" 2>"$T/case.err"
			status=$?
			if [ -f "$dir/$base.err" ]; then
				if [ $status -eq 1 ] && diff -u "$dir/$base.err" "$T/case.err" >"$T/case.diff"; then
					ok "$z: $f is rejected with its message"
				else
					bad "$z: $f is rejected with its message" "exit $status; $(cat "$T/case.diff")"
				fi
			elif [ $status -eq 0 ] && [ ! -s "$T/case.err" ] && grep -q "$marker" "$T/case.inc"; then
				ok "$z: $f is valid"
			else
				bad "$z: $f is valid" "exit $status: $(cat "$T/case.err")"
			fi
		done
	done
}
echo "# spec cases: a .err file holds the expected message; none means valid"
cases bolt zap '^#declare Zap_Count = ' tests/spec/*.zap scenes/*.zap scenes/types/*.zap
# glow_color and light_color are glow_colour and light_colour
sed 's/color/colour/g; s/COLOR/COLOUR/g; /^--/d' tests/spec/american.zap >"$T/british.zap"
$ZAP bolt tests/spec/american.zap -o "$T/american.inc" && $ZAP bolt "$T/british.zap" -o "$T/british.inc" &&
	grep -q 'glow_colour' "$T/british.zap" && [ "$(sed 1d "$T/american.inc")" = "$(sed 1d "$T/british.inc")" ] &&
	ok "the colour fields' American spellings give the same include" ||
	bad "the colour fields' American spellings give the same include"
echo "# model cases: implicit models (.soft), a .err beside means invalid"
cases model soft '^#macro Model_Components()' tests/model/*.soft tests/glow/*.soft scenes/*.soft

echo "# command line"
expect "--help exits 0" 0 $ZAP --help
grep -q 'exit status: 0 success, 1 bad input' "$T/out" && grep -q 'branch_probability' "$T/out" &&
	ok "--help lists exit codes and fields" || bad "--help lists exit codes and fields"
expect "--version exits 0" 0 $ZAP --version
grep -qx 'zap [0-9]*\.[0-9]*\.[0-9]*' "$T/out" && ok "--version prints zap X.Y.Z" || bad "--version prints zap X.Y.Z"
expect "no command is a usage error" 2 $ZAP
expect "an unknown command is a usage error" 2 $ZAP fly scenes/light.zap
expect "an unknown option is a usage error" 2 $ZAP bolt scenes/light.zap --fast
expect "a bad --seed is a usage error" 2 $ZAP bolt scenes/light.zap --seed -4
expect "a bad --prefix is a usage error" 2 $ZAP bolt scenes/light.zap --prefix lower
expect "--frame-view with camera options is a usage error" 2 $ZAP bolt scenes/light.zap --frame-view 64,48,0.06 --width 64
expect "a --frame-view of no width is a usage error" 2 $ZAP bolt scenes/light.zap --frame-view 0,48,0.06
expect "--pov-camera is render's, not bolt's" 2 $ZAP bolt scenes/light.zap --pov-camera "$T/c.inc"
expect "a --fog of 0 is a usage error" 2 $ZAP render scenes/light.zap -o "$T/fog0.pfm" --fog 0
[ ! -e "$T/fog0.pfm" ] && ok "a bad --fog writes no image" || bad "a bad --fog writes no image"
expect "--fog is render's, not bolt's" 2 $ZAP bolt scenes/light.zap --fog 100
expect "a missing spec is an I/O error" 3 $ZAP bolt tests/no-such.zap
grep -q "^zap: cannot open tests/no-such.zap: No such file or directory$" "$T/err" &&
	ok "a missing spec says why" || bad "a missing spec says why" "$(cat "$T/err")"
expect "a missing output directory is an I/O error" 3 $ZAP bolt scenes/light.zap -o "$T/no/dir/x.inc"
[ ! -d "$T/no" ] && ok "nothing is created for a missing directory" || bad "nothing is created for a missing directory"
expect "a full standard output is an I/O error" 3 sh -c "$ZAP bolt scenes/light.zap -o - >/dev/full"
$ZAP bolt scenes/light.zap -o "$T/keep.inc" && cp "$T/keep.inc" "$T/keep.orig"
expect "a bad spec exits 1" 1 $ZAP bolt tests/spec/nan.zap -o "$T/keep.inc"
cmp -s "$T/keep.inc" "$T/keep.orig" && [ -z "$(ls "$T" | grep 'keep.inc.tmp')" ] &&
	ok "a failed run leaves the previous output intact and no temporary" ||
	bad "a failed run leaves the previous output intact and no temporary"
expect "a frame past the spec's frames is a usage error" 2 $ZAP bolt scenes/light.zap --frame 31
expect "frame 0 is a usage error" 2 $ZAP bolt scenes/light.zap --frame 0
expect "timeline runs" 0 $ZAP timeline scenes/light.zap
[ "$(grep -vc '^#' "$T/out")" -eq 30 ] && grep -q '^# contact_frame 8 stroke_period 4 strokes 4 fps 30$' "$T/out" &&
	ok "timeline prints 30 frames and the contact" || bad "timeline prints 30 frames and the contact" "$(head -3 "$T/out")"
# frame 30 is 22 frames after the contact: the sinusoid's envelope 0.5^(22/4);
# it holds the contact's segments, as the timeline counts them
$ZAP bolt scenes/light.zap --frame 30 -o "$T/f30.inc"
$ZAP bolt scenes/light.zap --frame 8 -o "$T/f8.inc"
count() { sed -n 's/^#declare Zap_Count = \(.*\);/\1/p' "$1"; }
[ "$(count "$T/f30.inc")" = "$(count "$T/f8.inc")" ] && [ "$(count "$T/f30.inc")" -lt "$(count "$T/keep.orig")" ] &&
	[ "$(awk '$1 == 8 || $1 == 30 { print $4 }' "$T/out" | sort -u)" = "$(count "$T/f8.inc")" ] &&
	grep -q '^#declare Zap_Bolt_Frame = 30;$' "$T/f30.inc" && grep -q '^#declare Zap_Main_Intensity = 0.02209708691;$' "$T/f30.inc" &&
	ok "frame 30 holds the contact's segments ($(count "$T/f8.inc") of $(count "$T/keep.orig")) at the timeline's intensity" ||
	bad "frame 30 holds the contact's segments at the timeline's intensity" "$(grep 'Zap_Frame\|Intensity\|Zap_Count' "$T/f30.inc" "$T/f8.inc")"
expect "stats runs" 0 $ZAP stats scenes/light.zap
grep -q '^level 1 ' "$T/out" && grep -q '^deviation_deg ' "$T/out" && grep -q '^branch_height ' "$T/out" &&
	ok "stats prints levels, deviation and branch heights" || bad "stats prints levels, deviation and branch heights"
# Figure 4's shape measures, the issue's numbers (README, "The look")
awk '/^chord_turn_deg k = 1 / { a = $5 } /^chord_turn_deg k = 64 / { b = $5 } /^box_dimension / { d = $2 }
	/^length_over_drop / { l = $2 } END { exit !(a > 20.8 && a < 21 && b > 3 && b < 3.1 && d > 1.165 && d < 1.175 && l > 1.04 && l < 1.045) }' "$T/out" &&
	grep -q '^ground_branches  *0$' "$T/out" && grep -q '^crawling_segments  *0$' "$T/out" &&
	ok "stats measures Figure 4's channel: turns 20.9 and 3.0 degrees at k = 1 and 64, box dimension 1.17, length 1.04 drops" ||
	bad "stats measures Figure 4's channel" "$(grep 'chord\|box\|length_over\|ground\|crawl' "$T/out")"
expect "stats --json runs" 0 $ZAP stats scenes/light.zap --json
segs=$($ZAP stats scenes/light.zap | sed -n 's/^segments  *//p')
grep -q "\"segments\": $segs," "$T/out" && grep -q '"turn_deg": {"n": ' "$T/out" &&
	grep -q '"chord_turn_deg": \[{"k": 1, "turns": 556, "mean": 20.89' "$T/out" && grep -q '"box_dimension": 1.169' "$T/out" &&
	[ "$(grep -c '[{[]' "$T/out")" -ge 1 ] && [ "$(tail -n 1 "$T/out")" = "}" ] &&
	ok "stats --json agrees with the text ($segs segments)" || bad "stats --json agrees with the text"
$ZAP bolt scenes/light.zap --seed 5 -o "$T/s5.inc"
$ZAP bolt scenes/light.zap -o "$T/s2.inc"
! cmp -s "$T/s5.inc" "$T/s2.inc" && grep -q '^#declare Zap_Seed = 5;' "$T/s5.inc" &&
	ok "--seed overrides the spec's seed" || bad "--seed overrides the spec's seed"

echo "# thunder: zap thunder's WAV (README, \"Thunder\"; its known answers are in tests/unit.c)"
probe() { ffprobe -v error -show_entries "$1" -of csv=p=0 "$2" | head -1; }
expect "zap thunder writes a WAV" 0 $ZAP thunder scenes/default.zap --listener -380,10,-1250 -o "$T/th1.wav"
$ZAP thunder scenes/default.zap --listener -380,10,-1250 -o "$T/th2.wav"
fmt=$(probe stream=codec_name,sample_rate,channels "$T/th1.wav") dur=$(probe format=duration "$T/th1.wav")
[ "$fmt" = "pcm_s16le,48000,1" ] && awk -v d="$dur" 'BEGIN { exit !(d > 9.1 && d < 9.8) }' && cmp -s "$T/th1.wav" "$T/th2.wav" &&
	ok "zap thunder: 16-bit mono at 48 kHz, 2.6 km away, lasting 9.1 to 9.8 s, the same bytes twice ($fmt, $dur s)" ||
	bad "zap thunder: 16-bit mono at 48 kHz, the same bytes twice" "$fmt, $dur s"
$ZAP thunder scenes/default.zap --location -380,10,-1250 --look-at -40,290,0 --angle 52 --sample-rate 22050 --peak 0.5 \
	-o "$T/th3.wav"
[ "$(probe stream=sample_rate,channels "$T/th3.wav")" = "22050,2" ] &&
	ok "zap thunder with a camera's options: stereo towards --look-at, --sample-rate" ||
	bad "zap thunder with a camera's options: stereo towards --look-at" "$(probe stream=sample_rate,channels "$T/th3.wav")"
expect "zap thunder without a listener is a usage error" 2 $ZAP thunder scenes/default.zap -o "$T/th4.wav"
expect "zap thunder --sample-rate 100 is a usage error" 2 $ZAP thunder scenes/default.zap --listener 0,0,0 --sample-rate 100
expect "zap thunder --peak 2 is a usage error" 2 $ZAP thunder scenes/default.zap --listener 0,0,0 --peak 2
expect "zap thunder --look-at straight up is a usage error" 2 $ZAP thunder scenes/default.zap --listener 0,0,0 --look-at 0,5,0
expect "zap thunder --fog is a usage error" 2 $ZAP thunder scenes/default.zap --listener 0,0,0 --fog 3
expect "zap thunder --sample-rate 0 is a usage error" 2 $ZAP thunder scenes/default.zap --listener 0,0,0 --sample-rate 0
expect "zap thunder heard at the seed point, inside the channel, is bad input" 1 $ZAP thunder scenes/default.zap \
	--listener 0,640,0 -o "$T/th4.wav"
grep -q "^zap: scenes/default.zap: expected the listener outside the channel (its relaxation radius, about 0.56 m), found it inside$" \
	"$T/err" && [ ! -e "$T/th4.wav" ] && ok "zap thunder inside the channel says so and writes nothing" ||
	bad "zap thunder inside the channel says so and writes nothing" "$(cat "$T/err")"
printf 'LIGHTNING(strokes = 0, metres_per_unit = 1)\n' >"$T/no-strokes.zap"
expect "zap thunder of a spec without strokes is bad input" 1 $ZAP thunder "$T/no-strokes.zap" --listener 0,0,-100 -o "$T/th4.wav"
grep -q "no-strokes.zap:1:21: expected strokes in \[1, 100\], found 0$" "$T/err" && [ ! -e "$T/th4.wav" ] &&
	ok "zap thunder of no strokes says so and writes nothing" || bad "zap thunder of no strokes says so" "$(cat "$T/err")"
# a storm's thunder is its flashes' (the sum is tests/unit.c's): the
# shipped storm's ten flashes from 2.2 to 6.8 km away, the last at 9.6 s
expect "zap thunder of a storm writes a WAV" 0 $ZAP thunder scenes/storm.zap --location 0,15,-80 --look-at 0,75,500 -o "$T/th5.wav"
wd=$(probe format=duration "$T/th5.wav")
[ "$(probe stream=channels "$T/th5.wav")" = 2 ] && awk -v d="$wd" 'BEGIN { exit !(d > 25 && d < 30.5) }' &&
	ok "zap thunder of the storm: stereo, until its last flash's thunder has passed ($wd s)" ||
	bad "zap thunder of the storm: stereo, 25 to 30.5 s" "$(probe stream=channels "$T/th5.wav") channels, $wd s"
sed '/metres_per_unit/d' scenes/storm.zap >"$T/storm-unscaled.zap"
expect "zap thunder of a storm with no scale is bad input" 1 $ZAP thunder "$T/storm-unscaled.zap" --listener 0,0,0 -o "$T/th4.wav"
grep -q "storm-unscaled.zap: expected metres_per_unit in the storm or its look spec for zap thunder" "$T/err" && [ ! -e "$T/th4.wav" ] &&
	ok "zap thunder of a storm with no scale says so and writes nothing" ||
	bad "zap thunder of a storm with no scale says so and writes nothing" "$(cat "$T/err")"
printf 'LIGHTNING(seed_point = POINT{0, 100, 0}, ground = 0, metres_per_unit = 1000000)\n' >"$T/far.zap"
expect "zap thunder of a listener past an hour's sound is bad input" 1 $ZAP thunder "$T/far.zap" --listener 1e9,0,0 -o "$T/th4.wav"
grep -q "far.zap: expected thunder that ends within 3600 s, found .* s: the listener is too far from the bolt$" "$T/err" &&
	[ ! -e "$T/th4.wav" ] && ok "zap thunder past an hour says the listener is too far, and writes nothing" ||
	bad "zap thunder past an hour says the listener is too far" "$(cat "$T/err")"
sed '/metres_per_unit/d' scenes/light.zap >"$T/light-unscaled.zap"
expect "zap thunder of a spec without metres_per_unit is bad input" 1 $ZAP thunder "$T/light-unscaled.zap" --listener 0,0,0 -o "$T/th4.wav"
grep -q "^zap: $T/light-unscaled.zap: expected metres_per_unit in the spec for zap thunder" "$T/err" && [ ! -e "$T/th4.wav" ] &&
	ok "zap thunder without metres_per_unit says so and writes nothing" ||
	bad "zap thunder without metres_per_unit says so and writes nothing" "$(cat "$T/err")"
expect "zap thunder --or-silence of a spec without metres_per_unit writes a WAV" 0 $ZAP thunder "$T/light-unscaled.zap" \
	--listener 0,0,0 --or-silence -o "$T/th6.wav"
grep -q "^zap: note: $T/light-unscaled.zap gives no metres_per_unit, so its thunder is 1 s of silence$" "$T/err" &&
	[ "$(probe format=duration "$T/th6.wav")" = 1.000000 ] && ok "zap thunder --or-silence: the animation's second of silence, and a note" ||
	bad "zap thunder --or-silence: the animation's second of silence, and a note" "$(probe format=duration "$T/th6.wav") s; $(cat "$T/err")"

echo "# files: bad inputs and outputs fail cleanly and lose nothing"
F=$T/files
mkdir -p "$F"
$ZAP bolt scenes/light.zap -o "$F/keep.inc" && cp "$F/keep.inc" "$F/keep.orig"
# kept FILE NAME: FILE is still the first output and no temporary is left
kept() {
	cmp -s "$1" "$F/keep.orig" && [ -z "$(ls "$F" | grep '\.tmp\.')" ] && ok "$2" || bad "$2"
}
expect "a directory as the spec is an I/O error" 3 $ZAP bolt tests
grep -q "^zap: cannot read tests: Is a directory$" "$T/err" && ok "a directory as the spec says why" ||
	bad "a directory as the spec says why" "$(cat "$T/err")"
if [ "$(id -u)" != 0 ]; then
	cp scenes/light.zap "$F/locked.zap" && chmod 000 "$F/locked.zap"
	expect "an unreadable spec is an I/O error" 3 $ZAP bolt "$F/locked.zap"
	grep -q "Permission denied" "$T/err" && ok "an unreadable spec says why" || bad "an unreadable spec says why"
	rm -f "$F/locked.zap"
	chmod 555 "$F" && expect "a read-only directory is an I/O error" 3 $ZAP bolt scenes/light.zap -o "$F/keep.inc"
	chmod 755 "$F" && kept "$F/keep.inc" "a read-only directory keeps the old output"
fi
# /proc refuses new files even to root: a read-only target
cp /proc/version "$T/version.was"
expect "a read-only target is an I/O error" 3 $ZAP bolt scenes/light.zap -o /proc/version
grep -q "^zap: cannot write /proc/version: cannot create /proc/version.tmp.*; check that the directory exists and is writable$" "$T/err" &&
	cat /proc/version | cmp -s - "$T/version.was" && ok "a read-only target says why and is left alone" ||
	bad "a read-only target says why and is left alone" "$(cat "$T/err")"
expect "a directory as the output is an I/O error" 3 $ZAP bolt scenes/light.zap -o "$F"
# a disk that fills up part way: a file size limit, with SIGXFSZ ignored so
# that the write fails (EFBIG) as it would on a full disk
for cmd in "bolt scenes/light.zap" "model scenes/coach.soft"; do
	expect "zap $cmd on a full disk is an I/O error" 3 sh -c "trap '' XFSZ; ulimit -f 1; $ZAP $cmd -o $F/keep.inc"
	kept "$F/keep.inc" "zap $cmd on a full disk keeps the old output and leaves no temporary"
done
grep -q "^zap: cannot write $F/keep.inc: File too large; the file is left as it was$" "$T/err" &&
	ok "a full disk says so and that the file is intact" || bad "a full disk says so and that the file is intact" "$(cat "$T/err")"
# ... and one that fills after the writer thread has written a megabyte
# of a 7 MB include: the write that fails is not the first
expect "a disk full part way through a large include is an I/O error" 3 \
	sh -c "trap '' XFSZ; ulimit -f 3000; $ZAP bolt scenes/light.zap --split 10 -o $F/keep.inc"
grep -q "^zap: cannot write $F/keep.inc: File too large; the file is left as it was$" "$T/err" &&
	ok "a disk full part way says so" || bad "a disk full part way says so" "$(cat "$T/err")"
kept "$F/keep.inc" "a disk full part way keeps the old output and leaves no temporary"
expect "/dev/full as the output is an I/O error" 3 $ZAP bolt scenes/light.zap -o /dev/full
[ -c /dev/full ] && ok "/dev/full is still a device" || bad "/dev/full is still a device"
for cmd in timeline stats; do
	expect "zap $cmd to a full standard output is an I/O error" 3 sh -c "$ZAP $cmd scenes/light.zap >/dev/full"
done
# a pipe is written in place, not replaced by a renamed file
mkfifo "$F/pipe" && { cat "$F/pipe" >"$F/piped.inc" & } &&
	$ZAP bolt scenes/light.zap -o "$F/pipe" && wait &&
	[ -p "$F/pipe" ] && cmp -s "$F/piped.inc" "$F/keep.orig" &&
	ok "a pipe as the output is written in place and stays a pipe" ||
	bad "a pipe as the output is written in place and stays a pipe"
rm -f "$F/pipe" "$F/piped.inc"
# out of memory: an address-space limit stops a large bolt cleanly
printf 'LIGHTNING(segment_length = UNIFORM{1e-4, 1e-4}, max_segments = 10000000)\n' >"$F/large.zap"
expect "running out of memory is an I/O error" 3 sh -c "ulimit -v 60000; $ZAP bolt $F/large.zap -o $F/keep.inc"
grep -q "^zap: out of memory at [0-9]* segments$" "$T/err" && ok "running out of memory says so" ||
	bad "running out of memory says so" "$(cat "$T/err")"
kept "$F/keep.inc" "running out of memory keeps the old output"
# interrupted while writing: zap removes its temporary and dies of the signal
for sig in INT TERM HUP; do
	printf 'LIGHTNING(segment_length = UNIFORM{1e-3, 1e-3}, max_depth = 0)\n' >"$F/large.zap"
	setsid env --default-signal=INT $ZAP bolt "$F/large.zap" -o "$F/keep.inc" 2>"$T/err" &
	pid=$!
	i=0
	while ! ls "$F"/keep.inc.tmp.* >/dev/null 2>&1 && [ $i -lt 400 ]; do sleep 0.01; i=$((i + 1)); done
	kill -$sig $pid
	{ wait $pid; } 2>/dev/null
	status=$?
	[ $status -gt 128 ] && ok "SIG$sig while writing kills zap (exit $status)" || bad "SIG$sig while writing kills zap" "exit $status"
	kept "$F/keep.inc" "SIG$sig while writing keeps the old output and leaves no temporary"
done
rm -f "$F/large.zap"

echo "# injection: no input name becomes code in what zap writes (tests/inject)"
J=$TOP/$T/inject
mkdir -p "$J/in" "$J/lib"
printf 'MODEL(match_bolt = 1, SPHERE(centre = POINT{0, 0, 0}, radius = 1))\n' >"$J/model.soft"
# the directives zap writes from inputs with plain names
$ZAP bolt tests/golden/small.zap -o "$J/plain.inc" && build/directives "$J/plain.inc" >"$J/bolt.want"
$ZAP model "$J/model.soft" -o "$J/plain.inc" && build/directives "$J/plain.inc" >"$J/model.want"
# the issue's 4 KB name of control characters: 20 directories of 200
LC_ALL=C awk 'BEGIN { for (d = 0; d < 20; d++) { if (d) printf "/"; for (i = 0; i < 200; i++) {
	c = (d * 200 + i) % 32; printf "\\%03o", c ? c : 127 } } print "" }' >"$J/long"
# pov_parse DIR: POV-Ray parses tests/inject/scene.pov with DIR's hostile.inc
# from the empty directory $J/run, which must stay empty.
pov_parse() {
	rm -rf "$J/run" && mkdir "$J/run" &&
		(cd "$J/run" && $POVRAY +I"$TOP/tests/inject/scene.pov" -F +W1 +H1 -D +L"$1" +L"$TOP/templates") >"$J/pov.log" 2>&1
}
grep -v '^#' tests/inject/names | cat - "$J/long" >"$J/names"
while IFS= read -r fmt; do
	for kind in bolt model; do
		[ $kind = bolt ] && src=$TOP/tests/golden/small.zap ext=zap || src=$J/model.soft ext=soft
		path=$(printf "$fmt.$ext")
		label="zap $kind of $(printf '%s' "$fmt" | cut -c1-48)"
		rm -rf "$J/in" && mkdir -p "$J/in"
		case $path in */*) mkdir -p "$J/in/${path%/*}" ;; esac
		(cd "$J/in" && cp "$src" "./$path" && "$TOP/$ZAP" $kind "./$path" -o "$J/lib/hostile.inc") 2>"$J/err" ||
			{ bad "$label writes an include" "$(cat "$J/err")"; continue; }
		build/directives "$J/lib/hostile.inc" | diff -u "$J/$kind.want" - >"$J/diff" &&
			ok "$label: the include's directives are zap's own" ||
			bad "$label: the include's directives are zap's own" "$(cat "$J/diff")"
		pov_parse "$J/lib"
		status=$?
		if [ $kind = bolt ]; then
			[ $status -eq 0 ] && [ -z "$(ls -A "$J/run")" ] && ok "$label: POV-Ray parses it and writes no file" ||
				bad "$label: POV-Ray parses it and writes no file" "exit $status, wrote: $(ls -A "$J/run"); $(tail -3 "$J/pov.log")"
		else
			# the #error string shows the name as the first line's comment
			# does, or "..." and the end of it
			shown=$(sed -n '1s|^// File: generated by zap from ||p' "$J/lib/hostile.inc")
			said=$(tr -d '\n' <"$J/pov.log" | sed -n 's/.*#error directive: \(.*\): match_bolt needs.*/\1/p')
			[ $status -ne 0 ] && [ -z "$(ls -A "$J/run")" ] && [ -n "$said" ] &&
				{ [ "$said" = "$shown" ] || [ "...${shown#"${shown%"${said#...}"}"}" = "$said" ]; } &&
				ok "$label: POV-Ray's #error shows the name as the comment does" ||
				bad "$label: POV-Ray's #error shows the name as the comment does" "exit $status, wrote: $(ls -A "$J/run"); $(grep -A3 'Parse Error' "$J/pov.log")"
		fi
	done
done <"$J/names"
# make variables that reach recipes: a hostile value stops make (exit 2)
# with its message before any recipe runs
for assign in "SCENE=x;touch $J/pwned" "ANIM_DIR=\$\$(touch $J/pwned)" "ANIM_SPEC=a.zap touch $J/pwned" \
	"WIDTH=64
touch $J/pwned" "FORMAT=png\`touch $J/pwned\`" "SCENE=\$(shell touch $J/pwned)" \
	"ANIM_CAMERA=--angle 40;touch $J/pwned" "ANIM_CAMERA=--angle \$(shell touch $J/pwned)" "ANIM_CAMERA=--angle 40'x'"; do
	make -n anim "$assign" >"$J/make.out" 2>&1
	status=$?
	[ $status -eq 2 ] && grep -q "^templates/zap.mk:[0-9]*: \*\*\* zap: expected [A-Z_]* as \(one word\|words\) of letters" "$J/make.out" &&
		[ ! -e "$J/pwned" ] && ok "make anim $(printf '%s' "$assign" | head -1 | cut -c1-40) is refused" ||
		bad "make anim $(printf '%s' "$assign" | head -1 | cut -c1-40) is refused" "exit $status: $(cat "$J/make.out")"
done
# Random names: 100 of bytes 1-255 but '/', each a spec's and a model's
# (with match_bolt, so the name is in a string too); their includes keep
# zap's directives, and POV-Ray parses all 200 in one scene, to its end.
rm -rf "$J/in" && mkdir -p "$J/in/bolt" "$J/in/model" "$J/rand"
LC_ALL=C awk -v dir="$J/in" -v spec="$(cat tests/golden/small.zap)" -v model="$(cat "$J/model.soft")" 'BEGIN {
	srand(32)
	for (i = 0; i < 100; i++) {
		name = sprintf("r%02d", i)
		for (n = int(rand() * 40); n > 0; n--) {
			c = 1 + int(rand() * 255)
			name = name sprintf("%c", c == 47 ? 92 : c)
		}
		print spec >(dir "/bolt/" name); close(dir "/bolt/" name)
		print model >(dir "/model/" name); close(dir "/model/" name)
	} }'
i=0 same=0
printf '#version 3.7;\n' >"$J/rand/scene.pov"
for f in "$J/in/bolt"/*; do
	i=$((i + 1))
	$ZAP bolt "$f" --prefix B$i -o "$J/rand/b$i.inc" &&
		$ZAP model "$J/in/model/${f##*/}" --prefix M$i --bolt B$i -o "$J/rand/m$i.inc" &&
		build/directives "$J/rand/b$i.inc" | sed "s/ B${i}_/ Zap_/" | cmp -s "$J/bolt.want" - &&
		build/directives "$J/rand/m$i.inc" | sed "s/ M${i}_/ Model_/; s/ B${i}_/ Zap_/" | cmp -s "$J/model.want" - &&
		same=$((same + 1))
	printf '#include "b%d.inc"\n#include "m%d.inc"\n' $i $i >>"$J/rand/scene.pov"
done
printf '#debug "parsed to the end\\n"\n' >>"$J/rand/scene.pov"
[ $i -eq 100 ] && [ $same -eq 100 ] && ok "100 random names: every include's directives are zap's own" ||
	bad "100 random names: every include's directives are zap's own" "$same of $i"
rm -rf "$J/run" && mkdir "$J/run" &&
	(cd "$J/run" && $POVRAY +I"$J/rand/scene.pov" -F +W1 +H1 -D +L"$J/rand" +L"$TOP/templates") >"$J/pov.log" 2>&1 &&
	grep -q '^parsed to the end$' "$J/pov.log" && [ -z "$(ls -A "$J/run")" ] &&
	ok "POV-Ray parses the 200 includes of random names to the end and writes no file" ||
	bad "POV-Ray parses the 200 includes of random names to the end and writes no file" "$(tail -5 "$J/pov.log")"

echo "# messages: every message zap can print, triggered, in its form"
M=$T/msg
mkdir -p "$M"
head -c 16777217 /dev/zero | tr '\0' ' ' >"$M/huge.zap"
printf 'LIGHTNING(\n  w = \0)\n' >"$M/nul.zap"
awk 'BEGIN { print "MODEL("; for (i = 0; i <= 10000; i++) printf "SPHERE(centre = POINT{%d, 0, 0}, radius = 1),\n", i; print ")" }' >"$M/many.soft"
mkdir -p "$M/plant" && echo 'LIGHTNING()' >"$M/plant/planted.zap"
# tests/cli.cases: each case's exit status and first line, exactly
while IFS='|' read -r want args msg; do
	case $want in '#'*) continue ;; esac
	M=$M sh -c "$ZAP $args" >/dev/null 2>"$M/err"
	got=$?
	head -1 "$M/err" >>"$T/stderr"
	first=$(head -1 "$M/err" | sed 's/\.tmp\.[A-Za-z0-9]\{6\}/.tmp.XXXXXX/')
	msg=$(printf '%s' "$msg" | sed "s|\$M|$M|g")
	if [ "$got" = "$want" ] && [ "$first" = "$msg" ]; then
		ok "zap $args: exit $want, $(printf '%s' "$first" | cut -c1-100)"
	else
		bad "zap $args: exit $want, $msg" "exit $got: $(cat "$M/err")"
	fi
done <tests/cli.cases
# zap new and --library from a zap with nothing installed beside it, and
# from one installed under a path that is not a word
mkdir -p "$M/lone/bin" "$M/a b/bin" "$M/a b/share/zap"
cp "$ZAP" "$M/lone/bin/zap" && cp "$ZAP" "$M/a b/bin/zap" && cp templates/zap.inc "$M/a b/share/zap/"
"$M/lone/bin/zap" --library >/dev/null 2>"$M/lone.err"
st1=$?
"$M/a b/bin/zap" new storm "$M/new" >/dev/null 2>"$M/ab.err"
st2=$?
cat "$M/lone.err" "$M/ab.err" >>"$T/stderr"
abs=$(realpath "$M")
[ $st1 -eq 3 ] && grep -q "^zap: cannot find zap.inc in $abs/lone/bin/../share/zap (make install puts it there)$" "$M/lone.err" &&
	[ $st2 -eq 3 ] && grep -q "^zap: expected zap's folders as letters, digits and \. _ - / +, found $abs/a b/bin/zap" "$M/ab.err" &&
	[ ! -e "$M/new" ] && ok "a zap without its library, or installed under a path that is not a word, says so (exit 3) and writes nothing" ||
	bad "a zap without its library, or installed under a path that is not a word, says so (exit 3) and writes nothing" \
		"exit $st1: $(cat "$M/lone.err"); exit $st2: $(cat "$M/ab.err")"
grep -q "^zap: $M/huge.zap:1:16777217: expected at most 16777216 bytes, found more" "$T/stderr" &&
	grep -q "^zap: $M/nul.zap:2:7: expected a text file, found a NUL byte (byte 18)$" "$T/stderr" &&
	ok "a too large file and a NUL byte are placed at their line and column" ||
	bad "a too large file and a NUL byte are placed at their line and column" "$(grep 'huge\|nul' "$T/stderr")"
rm -f "$M/huge.zap"
# A bolt past 50,000 segments is written, with a warning naming its fields.
printf 'LIGHTNING(segment_length = UNIFORM{0.002, 0.003})\n' >"$T/big.zap"
$ZAP bolt "$T/big.zap" -o "$T/big.inc" 2>"$T/big.err"
st=$?
[ $st -eq 0 ] && [ "$(tail -1 "$T/big.inc")" = "#end" ] && [ "$(count "$T/big.inc")" -gt 50000 ] &&
	grep -q "^zap: warning: $T/big.zap grows $(count "$T/big.inc") segments, .* (segment_length 0.002 to 0.003 over a drop of 95)" "$T/big.err" &&
	! $ZAP bolt scenes/light.zap -o "$T/small.inc" 2>&1 | grep -q . &&
	ok "a bolt past 50,000 segments is written with a warning naming segment_length; Figure 4's says nothing" ||
	bad "a bolt past 50,000 segments is written with a warning naming segment_length" "exit $st: $(cat "$T/big.err")"
cat "$T/big.err" >>"$T/stderr"
rm -f "$T/big.inc"
echo "# storms (README, \"Storms\"): a frame holds exactly the flashes alive at it"
# zap storm's list gives each flash's start and length; every frame of
# scenes/storm.zap must declare those alive and no other, place each in
# Zap_Bolt, and call the lights of at most 32 lights in all.
$ZAP storm scenes/storm.zap >"$T/storm.list"
nf=$(sed -n 's/^# frames \([0-9]*\) .*/\1/p' "$T/storm.list")
bad_frames="" most=0
for f in $(seq 1 "$nf"); do
	$ZAP bolt scenes/storm.zap --frame "$f" -o "$T/storm.inc" || { bad_frames="$bad_frames $f(exit)"; continue; }
	want=$(awk -v f="$f" '!/^#/ && f >= $2 && f < $2 + $3 { printf " %d", $1 }' "$T/storm.list")
	got=$(sed -n 's/^  object { Zap_F\([0-9]*\)_Bolt }$/\1/p' "$T/storm.inc" | sort -n | awk '{ printf " %d", $1 }')
	decl=$(sed -n 's/^#declare Zap_F\([0-9]*\)_Bolt_Id = .*/\1/p' "$T/storm.inc" | sort -n | awk '{ printf " %d", $1 }')
	lights=$(awk '/^  Zap_F[0-9]*_Lights\(\)$/ { sub(/^  /, ""); sub(/_Lights\(\)$/, ""); on[$0] = 1 }
		/^#declare Zap_F[0-9]*_Light_Count = / { n = $2; sub(/_Light_Count$/, "", n); c[n] = $4 + 0 }
		/^#declare Zap_Light_Count = / { total = $4 + 0 }
		END { for (k in on) s += c[k]; print (s + 0 == total + 0 ? s + 0 : -1) }' "$T/storm.inc")
	[ "$want" = "$got" ] && [ "$want" = "$decl" ] && [ "$lights" -ge 0 ] && [ "$lights" -le 32 ] ||
		bad_frames="$bad_frames $f(want$want got$got lights $lights)"
	[ "$lights" -gt "$most" ] && most=$lights
done
[ "$nf" = 300 ] && [ -z "$bad_frames" ] && [ "$(grep -c '^[0-9]' "$T/storm.list")" -ge 8 ] &&
	ok "scenes/storm.zap: each of its 300 frames holds exactly the flashes alive at it, at most 32 lights (most $most)" ||
	bad "scenes/storm.zap: each frame holds exactly the flashes alive at it, at most 32 lights" "$nf frames;$bad_frames"
awk '!/^#/ { k[$4]++ } END { exit !(k["cloud_to_ground"] && k["ground_to_cloud"] && k["cloud_to_cloud"] && k["cloud_to_air"] &&
	k["intracloud"]) }' \
	"$T/storm.list" && ok "scenes/storm.zap has a flash of every kind" || bad "scenes/storm.zap has a flash of every kind"
# three flashes at once, 16 lights each wanted, 20 in all allowed: the
# brightest takes 16 and the next 4
printf 'STORM(duration = 2, flash = 0, flash = 0.1, flash = 0.2, lights = 20)\n' >"$T/three.zap"
$ZAP bolt "$T/three.zap" --frame 10 -o "$T/storm.inc" &&
	[ "$(grep -c '^  object { Zap_F[0-9]*_Bolt }$' "$T/storm.inc")" = 3 ] &&
	grep -q '^#declare Zap_Light_Count = 20;$' "$T/storm.inc" &&
	[ "$(grep -c '^  Zap_F[0-9]*_Lights()$' "$T/storm.inc")" = 2 ] &&
	ok "three flashes at once under lights = 20: 20 lights, from two of them" ||
	bad "three flashes at once under lights = 20: 20 lights, from two of them" "$(grep 'Light_Count\|_Lights()$' "$T/storm.inc")"
# a frame with none alive still declares what a scene uses
$ZAP bolt scenes/storm.zap --frame 1 -o "$T/storm.inc" &&
	grep -q '^#declare Zap_Flashes = 0;$' "$T/storm.inc" && grep -q '^#declare Zap_Bolt = sphere' "$T/storm.inc" &&
	grep -q '^#macro Zap_Lights()$' "$T/storm.inc" && ok "a storm's frame with no flash declares Zap_Bolt and Zap_Lights()" ||
	bad "a storm's frame with no flash declares Zap_Bolt and Zap_Lights()"
same=1
for f in 50 238; do
	build/zap storm scenes/storm.zap --frame $f -o "$T/a.inc"
	build/zap bolt scenes/storm.zap --frame $f -o "$T/b.inc"
	build/O0/zap bolt scenes/storm.zap --frame $f -o "$T/c.inc"
	build/asan/zap bolt scenes/storm.zap --frame $f -o "$T/d.inc"
	cmp -s "$T/a.inc" "$T/b.inc" && cmp -s "$T/a.inc" "$T/c.inc" && cmp -s "$T/a.inc" "$T/d.inc" || same=0
done
[ $same = 1 ] && ok "a storm's frames agree byte for byte across runs, commands and -O0, -O2 and sanitizer builds" ||
	bad "a storm's frames agree byte for byte across runs, commands and -O0, -O2 and sanitizer builds"
expect "zap storm --seed is a usage error" 2 $ZAP storm scenes/storm.zap --seed 3
expect "zap storm --frame past the storm is a usage error" 2 $ZAP storm scenes/storm.zap --frame 301
expect "zap storm --prefix of 18 characters is a usage error" 2 $ZAP storm scenes/storm.zap --frame 3 --prefix Abcdefghijklmnopqr
expect "zap storm of a LIGHTNING spec is bad input" 1 $ZAP storm scenes/light.zap
expect "zap storm -o without --frame is a usage error" 2 $ZAP storm scenes/storm.zap -o "$T/x.inc"
expect "zap storm --frame past 2^31 is a usage error" 2 $ZAP storm scenes/storm.zap --frame 4294967297
expect "zap storm with a missing look spec is an I/O error" 3 $ZAP storm tests/storm/no-look.zap
awk 'BEGIN { printf "STORM(duration = 3000,\n"; for (i = 0; i <= 10000; i++) printf "flash = %.2f,\n", i * 0.25; print ")" }' \
	>"$T/storm-listed.zap"
expect "a storm of 10,001 listed flashes is bad input" 1 $ZAP storm "$T/storm-listed.zap"
$ZAP timeline scenes/storm.zap >"$T/storm.timeline" &&
	awk '!/^#/ { n++; if ($4 > 0) on++ } END { exit !(n == 300 && on > 100) }' "$T/storm.timeline" &&
	ok "zap timeline of a storm: 300 frames, flashes in more than 100" || bad "zap timeline of a storm"

echo "# strike points: conductors and obstacles (README, \"Strike points\")"
# The rolling sphere's known answer: a mast of height h and radius rho on
# flat ground draws a leader whose seed point lies within R = rho +
# sqrt(2 r h - h^2) of it (r the striking distance): over 2,000 seeds spread
# uniformly over a disc of radius 150, the share struck is R^2 / 150^2,
# within 3 standard errors. A straight leader (twist 0.02), as the
# model's answer assumes.
for hi in "20 30" "40 30" "20 10" "40 10"; do
	set -- $hi
	printf 'LIGHTNING(seed_point = POINT{0, 400, 0}, ground = 0, twist = NORMAL{0.02, 0.01},\n  segment_length = UNIFORM{1, 3}, branch_probability = 0, style = paper, metres_per_unit = 1,\n  peak_current = %s, conductor = MAST{POINT{0, 0, 0}, %s, 0.5})\n' "$2" "$1" >"$T/mast.zap"
	got=$($ZAP stats "$T/mast.zap" --seeds 1-2000 --spread 150 | awk '/^struck conductor 0/ { print $5 }')
	awk -v h="$1" -v I="$2" -v got="$got" 'BEGIN { r = 10 * I ^ 0.65; R = 0.5 + sqrt(2 * r * h - h * h)
		P = R * R / 150 ^ 2; s = sqrt(P * (1 - P) / 2000); d = got - P
		printf "%.4f struck, %.4f +- %.4f expected", got, P, s; exit !(got != "" && d * d <= 9 * s * s) }' >"$T/mast.out" &&
		ok "a mast of height $1 at $2 kA draws the rolling sphere's share of 2,000 strikes: $(cat "$T/mast.out")" ||
		bad "a mast of height $1 at $2 kA draws the rolling sphere's share of 2,000 strikes" "$(cat "$T/mast.out")"
done
# Protection: a shed (a conductor box 5 high, 3 to 8 from a mast 40 high)
# lies inside the rolling sphere's protected zone at 30 kA (r = 91.2: the
# zone is 30 high at 8): never struck; without the mast it is.
shed='conductor = BOX{POINT{3, 0, -2.5}, POINT{8, 5, 2.5}}'
for mast in 'conductor = MAST{POINT{0, 0, 0}, 40, 0.5},' ''; do
	printf 'LIGHTNING(seed_point = POINT{0, 400, 0}, ground = 0, twist = NORMAL{0.02, 0.01},\n  segment_length = UNIFORM{1, 3}, branch_probability = 0, style = paper, metres_per_unit = 1,\n  %s %s)\n' "$mast" "$shed" >"$T/shed.zap"
	$ZAP stats "$T/shed.zap" --seeds 1-2000 --spread 150 >"$T/shed.out"
	n=$(awk '/^struck conductor/ { k = $4 } END { print k }' "$T/shed.out")
	if [ -n "$mast" ]; then
		[ "$n" = 0 ] && ok "a shed in a mast's protected zone is never struck in 2,000 seeds" ||
			bad "a shed in a mast's protected zone is never struck in 2,000 seeds" "$(cat "$T/shed.out")"
	else
		[ "${n:-0}" -gt 0 ] && ok "the same shed without the mast is struck ($n of 2,000)" ||
			bad "the same shed without the mast is struck" "$(cat "$T/shed.out")"
	fi
done
# Obstacles: no segment of seeds 1-200 meets one (tests/strike/clear.awk's
# own geometry); without them some of the same bolts would. The model's
# (haystack.soft) are its ellipsoid and its cylinder, at sqrt(1 - sqrt(k /
# c)) of their reach; its weak ball has no surface.
S="b,-8,40,-8,8,50,8;s,15,25,0,6;m,-12,0,5,60,1;$(awk 'BEGIN { f = sqrt(1 - sqrt(0.5)); g = sqrt(1 - sqrt(0.25))
	printf "e,2,72,-1,%.12g,%.12g,%.12g,20,30,10;c,-20,20,-10,-2,30,4,%.12g", 14 * f, 6 * f, 10 * f, 5 * g }')"
grep -v obstacle tests/strike/obstacles.zap | sed 's/ground = 0,/ground = 0)/' >"$T/open.zap"
meet=0 through=0 segs=0
for s in $(seq 1 200); do
	$ZAP bolt tests/strike/obstacles.zap --seed $s -o "$T/ob.inc" &&
		awk -v solids="$S" -f tests/strike/clear.awk "$T/ob.inc" >"$T/ob.out" || meet=$((meet + 1))
	segs=$((segs + $(awk '/ segments$/ { print $1 }' "$T/ob.out")))
	$ZAP bolt "$T/open.zap" --seed $s -o "$T/ob.inc" && awk -v solids="$S" -f tests/strike/clear.awk "$T/ob.inc" >/dev/null ||
		through=$((through + 1))
done
[ $meet = 0 ] && [ $through -gt 0 ] &&
	ok "no segment of seeds 1-200 meets an obstacle ($segs segments; $through of the bolts without them would)" ||
	bad "no segment of seeds 1-200 meets an obstacle" "$meet bolts meet one; $through would without them"
# A target wins (tests/strike/target.zap): the same solids, a target right
# under the seed point (the straight way runs through the box) and a mast
# conductor beside it. Seeds 1-100 end exactly on the target, their main
# channel one chain; no segment meets a solid or dips below the ground.
S2="$S;m,6,0,-4,30,0.5"
meet=0 off=0 below=0 broken=0
for s in $(seq 1 100); do
	$ZAP bolt tests/strike/target.zap --seed $s -o "$T/tg.inc" &&
		awk -v solids="$S2" -f tests/strike/clear.awk "$T/tg.inc" >/dev/null || meet=$((meet + 1))
	grep -q '^#declare Zap_Strike_Point = <0,0,0>;$' "$T/tg.inc" && grep -q '^#declare Zap_Struck = -1;$' "$T/tg.inc" ||
		off=$((off + 1))
	awk '/^#declare Zap_(End|Start) = array/ { on = 1; next } on && /^}/ { on = 0 }
		on { gsub(/[<>]/, ""); split($0, v, ","); if (v[2] + 0 < -1e-9) bad = 1 } END { exit bad }' "$T/tg.inc" ||
		below=$((below + 1))
	# the main channel's segments, in order, each starting where the last
	# ended (the include writes that start as Zap_End[k - 1])
	awk '/^#declare Zap_(Start|End|Level) = array/ { a = $2; i = 0; next } /^}/ { a = "" }
		a { v[a, i++] = $0 }
		END { for (k = 1; v["Zap_Level", k] == "0,"; k++)
			if (v["Zap_Start", k] != "Zap_End[" k - 1 "]," && v["Zap_Start", k] != v["Zap_End", k - 1]) exit 1
			exit k < 50 }' "$T/tg.inc" ||
		broken=$((broken + 1))
done
[ $meet = 0 ] && [ $off = 0 ] && [ $below = 0 ] && [ $broken = 0 ] &&
	ok "a target among solids: seeds 1-100 end on it, one chain, clear of every solid and above the ground" ||
	bad "a target among solids: seeds 1-100 end on it, clear of every solid" \
		"$meet meet a solid, $off end elsewhere, $below dip below the ground, $broken broken"
# A target on a mast's top is struck as that conductor, though a taller
# one beside it would draw the leader without the target
okt=0 tall=0
for s in $(seq 1 20); do
	$ZAP stats tests/spec/solid-target-top.zap --seed $s >"$T/tt.out" &&
		grep -q '^strike_point  *5.0000 20.0000 0.0000$' "$T/tt.out" && grep -q '^struck  *0$' "$T/tt.out" && okt=$((okt + 1))
done
sed 's/ target = POINT{5, 20, 0},/ metres_per_unit = 10,/' tests/spec/solid-target-top.zap >"$T/no-target.zap"
tall=$($ZAP stats "$T/no-target.zap" --seeds 1-20 | awk '/^struck conductor 1 / { print $4 }')
[ $okt = 20 ] && [ "${tall:-0}" -gt 5 ] &&
	ok "a target on a mast's top: 20 of 20 strike it as conductor 0 (without the target, $tall of 20 strike the taller mast)" ||
	bad "a target on a mast's top is struck as that conductor" "$okt of 20; the taller mast without it: $tall"
# A model conductor counts once: beside a mast (conductor 0), strikes on
# either of the haystack's shapes are conductor 1's, and there is no 2.
printf 'LIGHTNING(seed_point = POINT{0, 100, 0}, ground = 0, metres_per_unit = 10,\n  conductor = MAST{POINT{30, 0, 0}, 10, 0.5}, conductor = MODEL{"haystack.soft"})\n' >"$T/model.zap"
cp tests/strike/haystack.soft "$T/"
$ZAP stats "$T/model.zap" --seeds 1-200 --spread 40 >"$T/model.out"
awk '/^struck conductor 1 / { one = $4 } /^struck conductor 2 / { two = 1 } END { exit !(one > 0 && !two) }' "$T/model.out" &&
	ok "a model conductor is struck as one conductor ($(awk '/^struck conductor 1 / { print $4 }' "$T/model.out") of 200)" ||
	bad "a model conductor is struck as one conductor" "$(cat "$T/model.out")"
# The joined bolt: a mast right under the seed point strikes it (P_Struck
# 0: conductors are counted apart from the obstacle before it); its main
# channel is one chain of equal widths and lives from the seed point
# to P_Strike_Point, which lies on the mast (radius 0.5, from z = 0 to 20
# at x = 5, y = 3: the spec is z up).
printf 'LIGHTNING(seed_point = POINT{5, 3, 100}, ground = 0, up = VECTOR{0, 0, 1}, metres_per_unit = 2,\n  twist = NORMAL{0.1, 0.05}, segment_length = UNIFORM{1, 3}, branch_probability = 0.05,\n  obstacle = SPHERE{POINT{60, 60, 50}, 3}, conductor = MAST{POINT{5, 3, 0}, 20, 0.5})\n' >"$T/join.zap"
$ZAP bolt "$T/join.zap" -o "$T/join.inc"
awk 'BEGIN { struck = -99 } /_Struck = / { struck = $4 + 0 } /_Strike_Point = </ { sp = $4 }
	/^#declare Zap_[A-Za-z]* = array/ { a = $2; i = 0; next } a != "" && /^}/ { a = ""; next }
	a != "" { v[a, i++] = $0; n[a] = i }
	END { m = 0; while (m < n["Zap_Level"] && v["Zap_Level", m] + 0 == 0) m++
		for (i = 1; i < m; i++) if (v["Zap_Start", i] != "Zap_End[" i - 1 "],") { print "segment " i " not joined"; bad = 1 }
		for (i = 0; i < m; i++) if (v["Zap_W", i] != v["Zap_W", 0] || v["Zap_Life", i] + 0 != 1) { print "segment " i "'"'"'s w or l"; bad = 1 }
		e = v["Zap_End", m - 1]; sub(/,$/, "", e); s = sp; sub(/;$/, "", s)
		same = e == s; gsub(/[<>]/, "", s); split(s, p, ",")
		r = sqrt((p[1] - 5) ^ 2 + (p[2] - 3) ^ 2)
		on = (p[3] >= -1e-9 && p[3] <= 20 + 1e-9 && r <= 0.5 + 1e-6) && (r >= 0.5 - 1e-6 || p[3] >= 20 - 1e-6)
		if (struck != 0 || !on || !same) { print "struck " struck ", strike point " sp ", main end " e; bad = 1 }
		print m " main segments"; exit bad }' "$T/join.inc" >"$T/join.out" &&
	ok "the leader joins the mast's connecting leader: one chain, w and l kept, ending on the mast ($(tail -1 "$T/join.out"))" ||
	bad "the leader joins the mast's connecting leader" "$(cat "$T/join.out")"
# A straight leader that meets a roof head on (a box 80 wide under its
# seed point) slides off it on its way, not at random over it: the main
# channel under 1.7 times the drop, for seeds 1-5 (the way round is at
# least 1.4). A flat bolt strikes a ball across its plane in the plane.
printf 'LIGHTNING(seed_point = POINT{0, 100, 0}, ground = 0, twist = NORMAL{0.02, 0.01}, segment_length = UNIFORM{1, 3},\n  branch_probability = 0, style = paper, obstacle = BOX{POINT{-40, 40, -40}, POINT{40, 50, 40}})\n' >"$T/roof.zap"
long=""
for s in 1 2 3 4 5; do
	l=$($ZAP stats "$T/roof.zap" --seed $s | awk '/^main channel length/ { print $4 }')
	awk -v l="$l" 'BEGIN { exit !(l != "" && l < 170) }' || long="$long seed $s: $l;"
done
[ -z "$long" ] && ok "a leader meeting a roof head on slides off it (main channel under 1.7 times the drop)" ||
	bad "a leader meeting a roof head on slides off it" "$long"
printf 'LIGHTNING(seed_point = POINT{0, 100, 0}, ground = 0, flat = 1, metres_per_unit = 5,\n  conductor = SPHERE{POINT{10, 20, 5}, 8})\n' >"$T/flat.zap"
$ZAP bolt "$T/flat.zap" -o "$T/flat.inc"
off=$(awk '/_End = array/ { f = 1; next } f && /^}/ { exit } f { gsub(/[<>]/, ""); split($0, p, ","); if (p[3] + 0 != 0) n++ } END { print n + 0 }' "$T/flat.inc")
grep -q '^#declare Zap_Struck = 0;' "$T/flat.inc" && [ "$off" = 0 ] &&
	ok "a flat bolt strikes a ball across its plane at a point in the plane" ||
	bad "a flat bolt strikes a ball across its plane at a point in the plane" "$off ends off the plane; $(grep _Struck "$T/flat.inc")"
# Without conductors or obstacles nothing changes: Figure 4's segments
# (the golden text, below) and every scene's goldens hold them.
# A model's path beside a spec deep in folders, past what zap holds: an
# error at the model's name, not a shorter path opened.
deep=$T/$(awk 'BEGIN { for (i = 0; i < 6; i++) { for (j = 0; j < 200; j++) printf "d"; printf "/" } }')
mkdir -p "$deep" && printf 'LIGHTNING(seed_point = POINT{0, 100, 0}, ground = 0,\n  obstacle = MODEL{"%s.soft"})\n' \
	"$(awk 'BEGIN { for (j = 0; j < 1000; j++) printf "m" }')" >"$deep/deep.zap"
expect "a model's path too long beside its spec is bad input" 1 $ZAP bolt "$deep/deep.zap" -o "$T/deep.inc"
grep -q "deep.zap:2:20: expected a .soft model's path of fewer than 2048 bytes beside the spec, found a longer one$" "$T/err" &&
	[ ! -e "$T/deep.inc" ] && ok "a model's path too long says so at the model's name" ||
	bad "a model's path too long says so at the model's name" "$(cat "$T/err")"
expect "zap stats --seeds without zap stats' spec is a usage error" 2 $ZAP stats "$T/join.zap" --spread 3
expect "zap stats --seeds 5-2 is a usage error" 2 $ZAP stats "$T/join.zap" --seeds 5-2
expect "zap stats --spread -1 is a usage error" 2 $ZAP stats "$T/join.zap" --seeds 1-2 --spread -1

# Every message in gen/ is one the suite triggers: each format, made a
# pattern, matches a case file's message or a line the suite saw on
# standard error. Left out: running out of memory past the first
# allocation (one such failure is triggered above), and the rename and
# fdopen failures and an unreadable /proc/self/exe that no test can force.
awk '/[^a-z_](warnf|locf|lex_error|usage_error)\(/ { want = 1 }
	want && /"/ { s = $0; sub(/^[^"]*"/, "", s); sub(/".*/, "", s); print FILENAME ": " s; want = 0 }' gen/*.c |
	grep -v ': out of memory\|cannot rename\|cannot find where zap is installed\|: %s$' | sort -u >"$M/formats"
cat tests/spec/*.err tests/model/*.err "$T/stderr" >"$M/seen"
missing=""
while IFS= read -r line; do
	re=$(printf '%s' "${line#*: }" | sed 's/%[-+ #0-9.*]*\(zu\|[sdgf]\)/@ANY@/g; s/[][\.*^$]/\\&/g; s/@ANY@/.*/g')
	grep -q -- "$re" "$M/seen" || missing="$missing
$line"
done <"$M/formats"
[ -z "$missing" ] && ok "each of the $(wc -l <"$M/formats") message formats in gen/ is triggered by the suite" ||
	bad "each message format in gen/ is triggered by the suite" "not triggered:$missing"

echo "# determinism: the same spec and seed give the same bytes"
# A user's CFLAGS, CPPFLAGS and LDFLAGS reach the compiler, and C11 and
# -ffp-contract=off come after them whatever they say.
cmd=$(${MAKE:-make} --no-print-directory -n -B build/zap CFLAGS='-O3 -ffp-contract=fast' CPPFLAGS=-DZAP_CPP LDFLAGS=-Wl,-O1 | grep ' -o build/zap ')
case $cmd in
*"-DZAP_CPP -O3 -ffp-contract=fast -std=c11 -ffp-contract=off -Wl,-O1 "*)
	ok "make CFLAGS=-O3 keeps -ffp-contract=off after it, with CPPFLAGS and LDFLAGS" ;;
*) bad "make CFLAGS=-O3 keeps -ffp-contract=off after it" "$cmd" ;;
esac
# Building zap asks only for the compiler's packages: a POV-Ray that is
# not there is not looked for (it would be installed, or asked for)
out=$(${MAKE:-make} --no-print-directory build/zap POVRAY=/nonexistent/povray 2>&1)
st=$?
[ $st -eq 0 ] && ! printf '%s' "$out" | grep -q 'povray' &&
	ok "make build/zap needs only the compiler's packages, not POV-Ray" ||
	bad "make build/zap needs only the compiler's packages" "exit $st: $out"
same=1
for spec in scenes/light.zap scenes/figure2.zap tests/spec/named-fields.zap scenes/default.zap scenes/rods.zap; do
	for s in 1 2 3; do
		build/zap bolt $spec --seed $s -o "$T/a.inc"
		build/zap bolt $spec --seed $s -o "$T/b.inc"
		build/O0/zap bolt $spec --seed $s -o "$T/c.inc"
		build/asan/zap bolt $spec --seed $s -o "$T/d.inc"
		cmp -s "$T/a.inc" "$T/b.inc" && cmp -s "$T/a.inc" "$T/c.inc" && cmp -s "$T/a.inc" "$T/d.inc" || same=0
	done
done
for z in zap O0/zap asan/zap; do
	build/$z thunder scenes/default.zap --listener -380,10,-1250 --look-at 0,300,0 -o "$T/th-$(echo $z | tr / -).wav"
done
cmp -s "$T/th-zap.wav" "$T/th-O0-zap.wav" && cmp -s "$T/th-zap.wav" "$T/th-asan-zap.wav" || same=0
[ $same = 1 ] && ok "two runs, -O0 (plain stdio), -O2 and sanitizer builds agree byte for byte (includes and thunder)" ||
	bad "two runs, -O0 (plain stdio), -O2 and sanitizer builds agree byte for byte (includes and thunder)"

echo "# valgrind: full generations under memcheck, no error and no leak"
for args in "bolt scenes/light.zap -o $T/vg.inc" "bolt scenes/figure6.zap --frame 9 -o $T/vg.inc" \
	"timeline scenes/light.zap" "model scenes/coach.soft --bolt Zap -o $T/vg.inc" \
	"render scenes/figure7.soft --width 32 --height 24 -o $T/vg.pfm" "bolt tests/examples/sunset.zap -o $T/vg.inc" \
	"bolt tests/spec/terrain-text.zap -o $T/vg.inc" "storm scenes/storm.zap --frame 238 -o $T/vg.inc" "bolt scenes/rods.zap --seed 7 -o $T/vg.inc" \
	"thunder scenes/default.zap --listener -380,10,-1250 --look-at 0,300,0 -o $T/vg.wav"; do
	valgrind -q --error-exitcode=99 --leak-check=full --show-leak-kinds=all --errors-for-leak-kinds=all \
		$ZAP $args >"$T/vg.stdout" 2>"$T/vg.err"
	status=$?
	# a spec error exits 1 with its message alone
	want=0
	case $args in *terrain-text*) want=1 ;; esac
	[ $status -eq $want ] && ! grep -v '^zap: ' "$T/vg.err" | grep -q . && ok "valgrind: zap $args is clean" ||
		bad "valgrind: zap $args is clean" "exit $status: $(head -30 "$T/vg.err")"
done

echo "# golden text"
$ZAP bolt tests/golden/small.zap -o "$T/small.inc"
if diff -u tests/golden/small.inc "$T/small.inc" >"$T/small.diff"; then
	ok "small.inc matches its golden"
else
	bad "small.inc matches its golden" "$(head -40 "$T/small.diff")"
fi

echo "# POV-Ray"
$ZAP bolt scenes/light.zap -o "$T/light.inc"
$ZAP bolt scenes/strike.zap -o "$T/strike.inc"
golden_includes
for g in $GOLDEN_IMAGES; do
	IFS=: read -r name scene w h opt <<EOF
$g
EOF
	if render "$scene" "$T/$name.png" "$w" "$h" "$T" "$opt"; then
		idiff $IDIFF "tests/golden/$name.png" "$T/$name.png" >"$T/idiff.out" 2>&1
		case $? in
		0 | 1) ok "$name renders and matches its golden (idiff)" ;;
		*)
			idiff -abs -scale 16 -od -o "$T/$name-diff.png" "tests/golden/$name.png" "$T/$name.png" >/dev/null 2>&1
			bad "$name renders and matches its golden (idiff)" "$(cat "$T/idiff.out"); difference: $T/$name-diff.png"
			;;
		esac
	else
		bad "$name renders and matches its golden (idiff)" "$(tail -20 "$T/$name.png.log")"
	fi
done
# A bolt dropped into three of Debian's example scenes (tests/examples:
# each includes the scene as it is, then the bolt and its lights): a z-up
# terrain (up = z in the spec), a foggy one, and islands of a height_field
# the bolt is grown onto (terrain in the spec). Each adds no warning to
# the scene's own, and the bolt is where its spec put it: the pixels of
# its channel in zap render, through the scene's camera, are brightened
# (the render less the scene's own) 5 times the rest of the image or more.
for ex in "landscape advanced/landscape.pov --location 3,2.3,0.3 --look-at 0,0,0.1 --sky 0,0,1 --up 0,0,1 --angle 32" \
	"fog interior/fog_std.pov --location 0,20,-100 --look-at 0,20,0 --angle 67.38" \
	"sunset advanced/sunsethf.pov --location 0,80,-300 --look-at 0,30,200 --angle 65"; do
	set -- $ex
	name=$1 scene=$2
	shift 2
	render "$EXAMPLES/$scene" "$T/$name-alone.png" 96 72 "$EXAMPLES" "" &&
		$ZAP render "tests/examples/$name.zap" --width 96 --height 72 "$@" --no-glow -o "$T/$name-ref.pfm" &&
		oiiotool --dumpdata "$T/examples-$name.png" >"$T/$name-with.txt" &&
		oiiotool --dumpdata "$T/$name-alone.png" >"$T/$name-alone.txt" &&
		oiiotool --dumpdata "$T/$name-ref.pfm" >"$T/$name-ref.txt"
	new=$(grep -i 'warning' "$T/examples-$name.png.log" | grep -vxF -f "$T/$name-alone.png.log")
	ratio=$(awk 'FNR == 1 { f++ } /Pixel \(/ { gsub(/[(,):]/, " "); v[f, $2, $3] = $4 + $5 + $6; if (f == 3 && v[f, $2, $3] > top) top = v[f, $2, $3] }
		END { for (k in v) { split(k, i, SUBSEP); if (i[1] != 3) continue; d = v[1, i[2], i[3]] - v[2, i[2], i[3]]
			if (v[3, i[2], i[3]] > 0.1 * top) { on += d; non++ } else { off += d; noff++ } }
			printf "%.1f", (non && off > 0) ? (on / non) / (off / noff) : 0 }' "$T/$name-with.txt" "$T/$name-alone.txt" "$T/$name-ref.txt")
	if [ -z "$new" ] && awk -v r="$ratio" 'BEGIN { exit !(r >= 5) }'; then
		ok "a bolt in Debian's $scene: no warning of its own, its channel where the spec put it ($ratio times the rest)"
	else
		bad "a bolt in Debian's $scene: no warning of its own, its channel where the spec put it" "ratio $ratio; new warnings: $new"
	fi
done
# The default scene is a photograph, not a saturated tube: at most 1% of
# its pixels clipped; Figure 4's still, the paper's eq. (2), clips 6%.
clipped() { oiiotool --dumpdata "$1" | awk '/Pixel/ { n++; if ($4 >= 255 || $5 >= 255 || $6 >= 255) c++ } END { printf "%.2f", 100 * c / n }'; }
cd_=$(clipped "$T/default.png") cf=$(clipped "$T/figure4.png")
awk -v d="$cd_" -v f="$cf" 'BEGIN { exit !(d <= 1 && f > 3) }' &&
	ok "the default scene clips $cd_% of its pixels (at most 1%), Figure 4's still $cf%" ||
	bad "the default scene clips at most 1% of its pixels" "default $cd_%, figure4 $cf%"
# make FORMAT=exr: the bolt alone, alpha 0 everywhere, so the README's
# oiiotool line lays it over a photograph by adding its light: the result
# is the photograph where there is no bolt, the photograph plus the bolt
# (both linear) where there is.
C=$T/composite
mkdir -p "$C"
oiiotool --pattern constant:color=0.5,0.25,0.1 160x120 3 -d uint8 -o "$C/photo.png"
if ${MAKE:-make} --no-print-directory FORMAT=exr WIDTH=160 HEIGHT=120 >"$C/make.log" 2>&1 &&
	oiiotool build/default.exr "$C/photo.png" --colorconvert sRGB linear --ch R,G,B,A=1.0 --over --ch R,G,B \
		--colorconvert linear sRGB -o "$C/over.png" &&
	oiiotool build/default.exr --ch R,G,B "$C/photo.png" --colorconvert sRGB linear --add --colorconvert linear sRGB \
		-o "$C/add.png"; then
	alpha=$(oiiotool build/default.exr --ch A --printstats | awk '/Stats Max/ { print $3 }')
	lit=$(oiiotool --dumpdata "$C/over.png" | awk '/Pixel/ && $6 > 26 + 20 { n++ } END { print n + 0 }')
	if [ "$alpha" = 0.000000 ] && idiff -warn 0.004 -fail 0.004 "$C/add.png" "$C/over.png" >/dev/null 2>&1 &&
		[ "$(oiiotool --dumpdata "$C/over.png" | sed -n 's/^ *Pixel (0, 0): \([0-9 ]*\) (.*/\1/p')" = "128 64 26" ] &&
		[ "$lit" -ge 20 ]; then
		ok "make FORMAT=exr: alpha 0, and laid over a photograph it adds its light ($lit pixels brighter by 20 of 255)"
	else
		bad "make FORMAT=exr: alpha 0, and laid over a photograph it adds its light" "alpha max $alpha, $lit pixels lit"
	fi
else
	bad "make FORMAT=exr: alpha 0, and laid over a photograph it adds its light" "$(tail -5 "$C/make.log")"
fi
# up = VECTOR{0, 0, 1}: zap turns the bolt, its lights and the points it
# exports as POV-Ray's rotate x * 90 turns a y-up scene into a z-up one
# (tests/up/zup.zap is tests/up/yup.zap with its points turned by hand),
# so the z-up scene renders the y-up one's image, lights, ground and ball
# included; and Zap_Frame_Camera_Up frames it as --frame-view does.
U=$T/up
mkdir -p "$U/y" "$U/z"
cp tests/up/up.pov "$U/y/" && cp tests/up/up.pov "$U/z/"
upcmp=""
for view in free frame; do
	for s in y z; do
		turn=$([ $s = z ] && echo 1 || echo 0)
		if [ $view = free ]; then
			$ZAP bolt tests/up/${s}up.zap -o "$U/$s/bolt.inc"
			flags="+A0.0 +AM1 +R3"
		else
			$ZAP bolt tests/up/${s}up.zap --frame-view 96,72,0.06 -o "$U/$s/bolt.inc"
			flags="-A"
		fi
		# shellcheck disable=SC2086
		$POVRAY +I"$U/$s/up.pov" +O"$U/$view-$s.png" +W96 +H72 +Q9 $flags -J -D +WT2 +L"$U/$s" +Ltemplates \
			Declare=Turn=$turn Declare=Frame=$([ $view = frame ] && echo 1 || echo 0) >"$U/$view-$s.log" 2>&1
	done
	idiff -fail 0.004 -failpercent 0.2 "$U/$view-y.png" "$U/$view-z.png" >"$U/$view.idiff" 2>&1
	[ $? -le 1 ] || upcmp="$upcmp $view: $(grep 'pixels\|Max error' "$U/$view.idiff" | tr '\n' ' ')"
done
# ... and the macro's camera is the one --frame-view prefiltered for
$POVRAY +I"$U/z/up.pov" +O"$U/camera-z.png" +W96 +H72 $FASTFLAGS +L"$U/z" +Ltemplates Declare=Turn=1 Declare=Frame=2 \
	>"$U/camera-z.log" 2>&1
idiff -fail 0.004 -failpercent 0.2 "$U/frame-z.png" "$U/camera-z.png" >"$U/camera.idiff" 2>&1
[ $? -le 1 ] || upcmp="$upcmp Zap_Camera: $(grep 'pixels\|Max error' "$U/camera.idiff" | tr '\n' ' ')"
if [ -z "$upcmp" ] && grep -q '^#declare Zap_Up = <0,0,1>;$' "$U/z/bolt.inc" &&
	grep -q '^#declare Zap_Target = <0.5,-0.2,0>;$' "$U/z/bolt.inc" && grep -q '^#declare Zap_Seed_Point = <0,0,3>;$' "$U/z/bolt.inc"; then
	ok "up = z: the z-up scene renders the y-up scene's image, by hand and by Zap_Frame_Camera_Up; its points are the scene's"
else
	bad "up = z: the z-up scene renders the y-up scene's image, by hand and by Zap_Frame_Camera_Up" \
		"$upcmp $(tail -3 "$U/free-z.log")"
fi
# --target, --seed-point, --ground and --scene-up give the include of the
# spec that says the same (a scene's build step can aim a bolt).
sed '/target = \|up = /d; s/POINT{0, 0, 3}, 42, 0,/POINT{9, 9, 9}, 42, 7,/' tests/up/zup.zap >"$U/bare.zap"
$ZAP bolt tests/up/zup.zap -o "$U/zup.inc"
$ZAP bolt "$U/bare.zap" --target 0.5,-0.2,0 --seed-point 0,0,3 --ground 0 --scene-up 0,0,2 -o "$U/over.inc" &&
	[ "$(sed 1d "$U/over.inc")" = "$(sed 1d "$U/zup.inc")" ] && ! grep -q 'target\|up =' "$U/bare.zap" &&
	ok "zap bolt --target --seed-point --ground --scene-up: the include of the spec with those fields" ||
	bad "zap bolt --target --seed-point --ground --scene-up: the include of the spec with those fields" "$(diff "$U/over.inc" "$U/zup.inc" | head -5)"
# Zap_Place: a bolt placed by scale 3 translate <5, 0, 2> renders as the
# same bolt written at that scale and place (a placement-only spec grows
# the same bolt at any drop), lights included: its emission divided by
# the scale, its lights' fade multiplied, its points the scene's. A scale
# that differs between axes stops the parse.
PL=$T/place
mkdir -p "$PL/unit" "$PL/scaled"
for v in unit scaled; do
	cp tests/place/place.pov "$PL/$v/"
	$ZAP bolt tests/place/$v.zap -o "$PL/$v/bolt.inc"
	$POVRAY +I"$PL/$v/place.pov" +O"$PL/$v.png" +W128 +H96 $POVFLAGS +L"$PL/$v" +Ltemplates \
		Declare=Placed=$([ $v = unit ] && echo 1 || echo 0) >"$PL/$v.log" 2>&1
done
$POVRAY +I"$PL/unit/place.pov" +O"$PL/skew.png" +W16 +H12 -D +L"$PL/unit" +Ltemplates Declare=Placed=2 >"$PL/skew.log" 2>&1
st=$?
idiff -fail 0.01 -failpercent 0.3 -warn 0.01 -warnpercent 0.3 "$PL/scaled.png" "$PL/unit.png" >"$PL/idiff.out" 2>&1
if [ $? -le 1 ] && [ $st -ne 0 ] && grep -q "a bolt's placement must scale every axis alike" "$PL/skew.log"; then
	ok "Zap_Place scale 3 translate <5, 0, 2> renders as the spec written there; a skewed scale is refused"
else
	bad "Zap_Place scale 3 translate <5, 0, 2> renders as the spec written there; a skewed scale is refused" \
		"$(grep 'pixels\|Max error' "$PL/idiff.out" | tr '\n' ' ') $(grep -A2 'Error' "$PL/unit.log" "$PL/skew.log" | head -6)"
fi
# terrain: a bolt grown onto a height_field (POV-Ray's fract003.png, a
# palette PNG, turned 10 degrees) never dips below it, and its main channel
# ends on it, as POV-Ray's own height_field has it (tests/terrain/check.pov
# traces it): seeds 1-50; aimed at a target on a slope, seeds 1-10; z-up;
# and the 16- and 8-bit grey hill of tests/spec/terrain-valid.zap.
TR=$T/terrain
mkdir -p "$TR"
cp /usr/share/povray-3.7/include/fract003.png tests/spec/hill.png tests/terrain/check.pov "$TR/"
oiiotool tests/spec/hill.png -d uint8 -o "$TR/hill8.png"
trbad=""
terrain_check() { # NAME SPEC DECLARE
	$ZAP bolt "$2" -o "$TR/bolt.inc" 2>"$TR/zap.err" &&
		$POVRAY +I"$TR/check.pov" +O"$TR/x.png" +W1 +H1 -D +L"$TR" +Ltemplates $3 >"$TR/pov.log" 2>&1
	said=$(sed -n 's/^terrain: //p' "$TR/pov.log")
	case $said in
	"0 below, main end off by 0.00000"*) ;;
	*) trbad="$trbad
$1: ${said:-$(cat "$TR/zap.err") $(grep -A2 Error "$TR/pov.log")}" ;;
	esac
}
for k in $(seq 1 50); do
	sed "s/seed = 1,/seed = $k,/" tests/terrain/terrain.zap >"$TR/s.zap"
	terrain_check "seed $k" "$TR/s.zap" ""
	if [ $k -le 10 ]; then
		sed "s/seed = 1,/seed = $k, target = POINT{120, 0, 60},/" tests/terrain/terrain.zap >"$TR/s.zap"
		terrain_check "seed $k aimed" "$TR/s.zap" ""
	fi
done
sed 's/POINT{0, 160, 0}/POINT{0, 0, 160}/; s/ground = -100,/ground = -100, up = VECTOR{0, 0, 1},/
	s/rotate VECTOR{0, 10, 0}}/rotate VECTOR{0, 10, 0}, rotate VECTOR{90, 0, 0}}/' tests/terrain/terrain.zap >"$TR/z.zap"
terrain_check "z-up" "$TR/z.zap" Declare=Zup=1
cp tests/spec/terrain-valid.zap "$TR/h16.zap"
terrain_check "16-bit grey" "$TR/h16.zap" Declare=Hill=16
sed 's/"hill.png"/"hill8.png"/' tests/spec/terrain-valid.zap >"$TR/h8.zap"
terrain_check "8-bit grey" "$TR/h8.zap" Declare=Hill=8
# and a bolt grown without the terrain does dip below it
sed '/terrain\|rotate VECTOR/d' tests/terrain/terrain.zap >"$TR/flat.zap"
before=$trbad
terrain_check "flat" "$TR/flat.zap" ""
if [ "$trbad" = "$before" ]; then
	trbad="$trbad
the check passes a bolt grown without the terrain"
else
	trbad=$before
fi
[ -z "$trbad" ] && ok "terrain: 64 bolts stay above POV-Ray's height_field and end on it (palette, grey 8 and 16 bits, z-up, aimed)" ||
	bad "terrain: bolts stay above POV-Ray's height_field and end on it" "$trbad"
# A still's include leaves zap.inc's Zap_Frame as the scene set it.
printf '#version 3.7;\n#declare Zap_Frame = 5;\n#include "zap.inc"\n#include "small.inc"\n#if (Zap_Frame != 5 | Zap_Bolt_Frame != 0) #error "Zap_Frame clobbered" #end\n' >"$U/frame.pov"
cp tests/golden/small.inc "$U/"
$POVRAY +I"$U/frame.pov" +O"$U/frame.png" +W8 +H8 -D +L"$U" +Ltemplates >"$U/frame.log" 2>&1 &&
	ok "a still's include leaves Zap_Frame as the scene declared it (its own is Zap_Bolt_Frame)" ||
	bad "a still's include leaves Zap_Frame as the scene declared it" "$(grep -A2 'Error' "$U/frame.log")"
# Zap_Light_Media on: the line light's media light is its N samples' as
# faded point lights (POV-Ray 3.7 leaves an area_illumination light
# unfaded in media), against the single-scattering integral of those N
# lights along each ray (no extinction; POV-Ray's isotropic scattering
# adds sigma times the light, measured), within 1%; the wall it lights is
# lit as with the lights off for media.
LM=$T/lightmedia
mkdir -p "$LM"
for m in 0 1; do
	$POVRAY +Itests/light/media.pov +O"$LM/m$m.exr" +FE +W64 +H64 -A -J -D +WT2 +Ltemplates Declare=Media=$m >"$LM/m$m.log" 2>&1
	oiiotool --dumpdata "$LM/m$m.exr" >"$LM/m$m.txt"
done
far=$(awk 'FNR == 1 { f++ } /Pixel \(/ { gsub(/[(,):]/, " "); v[f, $2, $3] = $4 }
	END { ax = -1; ay = 1; bx = 1; by = 1.5; N = 5
		for (c = 16; c <= 48; c += 16) {
			x = -2 + (c + 0.5) / 64 * 4; y = 2 - (38 + 0.5) / 64 * 4; s = 0; n = 2000
			for (i = 0; i < n; i++) {
				z = -1 + (i + 0.5) / n * 2
				for (k = 0; k < N; k++) {
					lx = ax + (bx - ax) * (k + 0.5) / N; ly = ay + (by - ay) * (k + 0.5) / N
					s += 0.1 / N * 2 / (1 + (x - lx) ^ 2 + (y - ly) ^ 2 + z * z) * 2 / n
				}
			}
			got = v[2, c, 38] - v[1, c, 38]
			if (got < 0.99 * s || got > 1.01 * s) printf "pixel (%d, 38): %.5f against %.5f; ", c, got, s
		}
		if (v[1, 32, 10] != v[2, 32, 10] || v[1, 10, 50] != v[2, 10, 50] || !(v[1, 32, 10] > 0.1)) printf "the wall differs"
	}' "$LM/m0.txt" "$LM/m1.txt")
[ -z "$far" ] && [ -s "$LM/m1.txt" ] && ok "Zap_Light_Media on lights media as the line's N faded samples do, within 1%, and the wall as before" ||
	bad "Zap_Light_Media on lights media as the line's N faded samples do, within 1%, and the wall as before" "$far $(tail -2 "$LM/m1.log")"
# glow_sum = channel, the default spec's: the glow of the channel, not of
# each segment. Its glow alone, every segment halved (zap bolt --split 2),
# stays within 2% in POV-Ray; with the paper's sum (glow_sum = segments)
# the same halving doubles it (zap render).
G=$T/glowsum
mkdir -p "$G/1" "$G/2"
gcam="--orthographic --location -40,330,-2000 --look-at -40,330,0 --right 700,0,0 --up 0,700,0"
{ sed '$d' scenes/default.zap; printf '  glow_sum = segments,\n)\n'; } >"$G/segments.zap"
for n in 1 2; do
	cp tests/media.pov "$G/$n/"
	# shellcheck disable=SC2086
	$ZAP bolt scenes/default.zap --split $n -o "$G/$n/bolt.inc" &&
		$ZAP render "$G/segments.zap" --split $n -o "$G/paper$n.pfm" --width 64 --height 64 $gcam --no-channel \
			--pov-camera "$G/$n/camera.inc" && oiiotool --dumpdata "$G/paper$n.pfm" >"$G/paper$n.txt" &&
		$POVRAY +I"$G/$n/media.pov" +O"$G/pov$n.exr" +FE +W64 +H64 $FASTFLAGS +L"$G/$n" +Ltemplates \
			Declare=Part=2 >"$G/pov.log" 2>&1 && oiiotool --dumpdata "$G/pov$n.exr" >"$G/pov$n.txt"
done
build/imgcmp verify "$G/pov1.txt" "$G/pov2.txt" 0.02 0.005 0.99 0.02 >"$G/cmp.out" 2>&1 &&
	ok "the default spec's glow, its segments halved, within 2% (POV-Ray): $(cat "$G/cmp.out")" ||
	bad "the default spec's glow, its segments halved, within 2% (POV-Ray)" "$(cat "$G/cmp.out"; tail -3 "$G/pov.log")"
build/imgcmp verify "$G/paper1.txt" "$G/paper2.txt" 0.02 0.005 0.99 0.02 >"$G/cmp.out" 2>&1
sed -n 's/.*light \([0-9.]*\) of the reference.*/\1/p' "$G/cmp.out" | awk '{ exit !($1 > 1.8 && $1 < 2.1) }' &&
	ok "the same with eq. (2)'s sum (glow_sum = segments) doubles: $(cat "$G/cmp.out")" ||
	bad "the same with eq. (2)'s sum (glow_sum = segments) doubles" "$(cat "$G/cmp.out")"
# Two bolts in one scene: each include under its own prefix.
$ZAP bolt tests/golden/small.zap --prefix Left -o "$T/left.inc"
$ZAP bolt tests/golden/small.zap --prefix Right --seed 9 -o "$T/right.inc"
if render tests/two-bolts.pov "$T/two.png" 64 48 "$T" && grep -q "two bolts: 2 " "$T/two.png.log"; then
	ok "two bolts with their own prefixes render in one scene"
else
	bad "two bolts with their own prefixes render in one scene" "$(tail -20 "$T/two.png.log")"
fi
# zap.inc's macros are called once per include, not per container: every
# call from the include reopens zap.inc, which made the calls a fifth of a
# 1,000-segment include's parse time. Figure 4's include has 52 containers.
calls="$(grep -cF 'Zap_Container()' "$T/light.inc") $(grep -cF 'Zap_Channel_Media(' "$T/light.inc")"
calls="$calls $(grep -cF 'Zap_Glow_Media()' "$T/light.inc")"
if [ "$calls" = "2 1 1" ] && [ "$(grep -c '^merge{' "$T/light.inc")" -gt 40 ]; then
	ok "Figure 4's include calls the container and media macros once each ($calls)"
else
	bad "Figure 4's include calls the container and media macros once each" "calls: $calls"
fi
# ... and redefined, they still reach every container: hidden from the
# camera, or with the channel's or the glow's media zeroed, the bolt (or
# that part of it) leaves no light (tests/restyle.pov).
mkdir -p "$T/restyle"
$ZAP bolt tests/golden/small.zap -o "$T/restyle/bolt.inc"
for style in 0 1 2 3; do
	$POVRAY +Itests/restyle.pov +O"$T/restyle/$style.exr" +FE +W32 +H24 $POVFLAGS +L"$T/restyle" +Ltemplates \
		Declare=Style=$style >"$T/restyle/$style.log" 2>&1
	peak=$(oiiotool "$T/restyle/$style.exr" --printstats 2>/dev/null |
		awk '/Stats Max:/ { m = $3; for (i = 4; i <= 5; i++) if ($i > m) m = $i; print m }')
	case $style in
	0) what="the bolt as it comes is lit" want=lit ;;
	1) what="no_image in Zap_Container() hides every container" want=dark ;;
	2) what="a zero density in Zap_Channel_Media() darkens every channel container" want=dark ;;
	3) what="a zero density in Zap_Glow_Media() darkens every glow container" want=dark ;;
	esac
	if [ -z "$peak" ]; then
		bad "$what" "$(tail -5 "$T/restyle/$style.log")"
	elif awk -v p="$peak" -v w=$want 'BEGIN { exit !(w == "lit" ? p > 0.5 : p == 0) }'; then
		ok "$what (brightest pixel $peak)"
	else
		bad "$what" "brightest pixel $peak"
	fi
done
# The skeleton's arrays hold what the generator made: POV-Ray reads back
# the count and the main channel's end on the ground.
if render tests/arrays.pov "$T/arrays.png" 8 8 "$T" && grep -q "arrays agree" "$T/arrays.png.log"; then
	ok "POV-Ray reads the arrays back (count, ground, joins)"
else
	bad "POV-Ray reads the arrays back (count, ground, joins)" "$(grep -i -A3 'error\|arrays' "$T/arrays.png.log" | head -20)"
fi

echo "# shading: POV-Ray's media against zap render (the paper's algorithm)"
S=$T/shade
mkdir -p "$S"
# against SPEC W H CAMERA...: the bolt rendered both ways at W x H, linear
# and unclamped, without anti-aliasing (zap render samples pixel centres);
# leaves $S/ref.txt and $S/pov.txt for build/imgcmp.
# (POVX: more of POV-Ray's options)
against() {
	spec=$1 w=$2 h=$3
	shift 3
	rm -f "$S/ref.txt" "$S/pov.txt"
	$ZAP bolt "$spec" -o "$S/bolt.inc" &&
		$ZAP render "$spec" -o "$S/ref.pfm" --width "$w" --height "$h" "$@" --pov-camera "$S/camera.inc" &&
		$POVRAY +Itests/media.pov +O"$S/pov.exr" +FE +W"$w" +H"$h" $FASTFLAGS \
			+L"$S" +Ltemplates +Ltests ${POVX:-} >"$S/pov.log" 2>&1 &&
		oiiotool --dumpdata "$S/ref.pfm" >"$S/ref.txt" && oiiotool --dumpdata "$S/pov.exr" >"$S/pov.txt"
}
# compare NAME MODE LIMITS...: build/imgcmp on the last pair
compare() {
	name=$1 mode=$2
	shift 2
	if [ -s "$S/ref.txt" ] && [ -s "$S/pov.txt" ] &&
		build/imgcmp "$mode" "$S/ref.txt" "$S/pov.txt" "$@" >"$S/cmp.out" 2>&1; then
		ok "$name: $(tr '\n' ';' <"$S/cmp.out")"
	else
		bad "$name" "$(cat "$S/cmp.out" 2>/dev/null; tail -5 "$S/pov.log")"
	fi
}
# one segment with n = 10, 4, 2 in r, g, b, then rotated: every n in every channel
for seg in segment:10,4,2 segment-b:4,2,10 segment-c:2,10,4; do
	against "tests/shade/${seg%%:*}.zap" 240 24 --orthographic --location 0,0.5,-5 --look-at 0,0.5,0 \
		--right 1.2,0,0 --up 0,0.12,0
	compare "one segment side on, n = ${seg#*:}: within 0.02 of the peak, sum within 1%" profile 12 0.02 0.01
done
against tests/shade/bent.zap 120 120 --orthographic --location 0.15,0.8,-5 --look-at 0.15,0.8,0 \
	--right 1.8,0,0 --up 0,1.8,0
compare "a 30-degree joint: 99% of pixels within max(3%, 0.01)" match 0.03 0.01 0.99
against tests/shade/plane.zap 90 360 --orthographic --location 831.66,1102.5,3700 \
	--look-at 831.66,1102.5,3800 --right 30,0,0 --up 0,120,0
compare "Figure 4 in a plane: 99% of pixels within max(3%, 0.01)" match 0.03 0.01 0.99
# A section of more than 2048 segments names its terms and frames as array
# elements (Figure 4, its segments cut into 20: three such sections, low
# on the main channel, where a 4-unit window sees the channel 3 pixels wide).
rm -f "$S/ref.txt" "$S/pov.txt"
$ZAP bolt scenes/light.zap --split 20 -o "$S/bolt.inc" &&
	$ZAP render scenes/light.zap --split 20 -o "$S/ref.pfm" --width 32 --height 32 --orthographic \
		--location 829.8,1066,3700 --look-at 829.8,1066,3800 --right 4,0,0 --up 0,4,0 --media \
		--pov-camera "$S/camera.inc" &&
	$POVRAY +Itests/media.pov +O"$S/pov.exr" +FE +W32 +H32 $FASTFLAGS +L"$S" +Ltemplates >"$S/pov.log" 2>&1 &&
	oiiotool --dumpdata "$S/ref.pfm" >"$S/ref.txt" && oiiotool --dumpdata "$S/pov.exr" >"$S/pov.txt"
if [ "$(grep -c '^#local Zap_E = array\[' "$S/bolt.inc")" -ge 3 ]; then
	compare "Figure 4 cut 20 times, its terms in arrays, against zap render --media" verify 0.03 0.01 0.99 0.01
else
	bad "Figure 4 cut 20 times, its terms in arrays, against zap render --media" "fewer than 3 sections in arrays"
fi
# The worst views for POV-Ray's limits: straight up the main channel from
# ground zero, for Figure 4 and for ten times its segments.
for spec in scenes/light.zap tests/shade/tenfold.zap; do
	$ZAP bolt $spec -o "$S/bolt.inc"
	if $POVRAY +Itests/upward.pov +O"$S/up.png" +W16 +H12 $FASTFLAGS +L"$S" +Ltemplates >"$S/up.log" 2>&1 &&
		! grep -qi 'limit\|exceeded' "$S/up.log"; then
		ok "$spec renders looking up the channel from ground zero"
	else
		bad "$spec renders looking up the channel from ground zero" "$(tail -5 "$S/up.log")"
	fi
done

# The shading issue's measured cases at their sizes: a straight channel of
# equal segments under Figure 4's w, m, n, g and W, side on, 160x160 over
# 16 units; Figure 2's bolt in perspective; one segment at 45 degrees,
# where the media are 1/sin 45 = 1.414 times the paper's formula.
for L in 0.25 0.5 1 2 4; do
	printf 'LIGHTNING(POINT{0, 16, 0}, 2, 0, VECTOR{0.4, 0.4, 0.64}, VECTOR{0.7, 1.0, 0.7}, VECTOR{10, 10, 4},
  COLOUR{0.1, 0.05, 0.07}, 3.84, NORMAL{0, 0}, UNIFORM{%s, %s}, DISC_UNIFORM{10, 20},
  UNIFORM{0.18, 0.75}, UNIFORM{0.45, 0.6}, 0)\n' $L $L >"$S/straight.zap"
	for mode in "" --media; do
		against "$S/straight.zap" 160 160 --orthographic --location 0,8,-20 --look-at 0,8,0 --right 16,0,0 --up 0,16,0 $mode
		compare "a straight channel of $L-unit segments side on against zap render ${mode:-(the paper)}: 99% within max(3%, 1% of the peak), light within 1%" \
			verify 0.03 0.01 0.99 0.01
	done
done
sed 's/POINT{0, 100, 0}, 1, 0,/POINT{0, 100, 0}, 5, 0,/' scenes/figure2.zap >"$S/figure2-5.zap"
against "$S/figure2-5.zap" 200 200 --location 30,60,-120 --look-at 0,50,0 --angle 50 --right 1,0,0 --up 0,1,0 --media
compare "Figure 2's bolt (seed 5) in perspective against zap render --media" verify 0.03 0.01 0.99 0.01
printf 'LIGHTNING(POINT{0, 10, 0}, 1, 0, VECTOR{0.4, 0.4, 0.64}, VECTOR{0.7, 1.0, 0.7}, VECTOR{10, 10, 4},
  COLOUR{0.1, 0.05, 0.07}, 3.84, NORMAL{0, 0}, UNIFORM{10, 10}, DISC_UNIFORM{1, 1},
  UNIFORM{0.2, 0.3}, UNIFORM{0.5, 0.5}, 0)\n' >"$S/oblique.zap"
against "$S/oblique.zap" 80 80 --orthographic --location 0,20,-15 --look-at 0,5,0 --right 4,0,0 --up 0,4,0 --media
compare "one segment at 45 degrees against zap render --media" verify 0.03 0.01 0.99 0.01
cp "$S/pov.txt" "$S/pov45.txt"
against "$S/oblique.zap" 80 80 --orthographic --location 0,20,-15 --look-at 0,5,0 --right 4,0,0 --up 0,4,0
ratio=$(paste "$S/ref.txt" "$S/pov45.txt" | awk '/Pixel \([0-9]*, 40\)/ { r += $4 + $5 + $6; p += $10 + $11 + $12 } END { printf "%.4f", p / r }')
awk -v r="$ratio" 'BEGIN { exit !(r > 1.40 && r < 1.43) }' &&
	ok "one segment at 45 degrees: its middle row is $ratio times the paper's formula (1/sin 45 = 1.414)" ||
	bad "one segment at 45 degrees: its middle row is 1/sin 45 times the paper's formula" "ratio $ratio"
# In fog (the issue's measured case): the fog example's bolt through
# fog_std.pov's camera, 165 units off, in black fog of distance 150 and in
# an absorbing atmosphere as dense. POV-Ray dims a stretch's light as if
# it all came from the stretch's far end; without the include's cuts its
# glow was 4.8% too dim.
for absorb in "" Declare=Absorb=1; do
	POVX="Declare=Fog=150 $absorb" against tests/examples/fog.zap 160 120 --location 0,20,-100 --look-at 0,20,0 \
		--angle 67.38 --media --fog 150
	compare "the fog example's bolt in $([ -n "$absorb" ] && echo "an absorbing atmosphere" || echo "black fog") of distance 150 against zap render --media --fog 150" \
		verify 0.03 0.01 0.99 0.01
done
# a fog distance without the camera stops the parse, saying what is missing
POVX="Declare=Zap_Fog_Distance=50" against tests/examples/fog.zap 16 12 --location 0,20,-100 --look-at 0,20,0
grep -q 'Zap_Fog_Distance needs Zap_Fog_Camera' "$S/pov.log" && [ ! -s "$S/pov.txt" ] &&
	ok "Zap_Fog_Distance without Zap_Fog_Camera stops the parse with an #error that says so" ||
	bad "Zap_Fog_Distance without Zap_Fog_Camera stops the parse with an #error that says so" "$(tail -3 "$S/pov.log")"
# The randomized comparison (tests/verify.sh): cases 1-20 and every case
# that make verify once found failing, each seen side on, oblique
# (orthographic and perspective), up the channel, from inside the glow,
# prefiltered for coarse and distant cameras, and (cases 1-10) in fog.
# A regression's line is its case and, if only some, its cameras.
for range in 1:20:side,oblique,perspective,up,inside,coarse,distant 1:10:fog $(grep -v '^#' tests/verify/regressions | awk '{ k = $1; $1 = ""; sub(/^ /, ""); gsub(/ /, ","); print k ":1:" $0 }'); do
	first=${range%%:*} rest=${range#*:}
	kinds=$(echo "${rest#*:}" | tr ',' ' ')
	# a regression, kept for a view without fog, is seen without it
	[ -z "$kinds" ] && kinds="side oblique perspective up inside coarse distant"
	KINDS=$kinds ZAP=$ZAP POVRAY=$POVRAY sh tests/verify.sh "$first" "${rest%%:*}" >"$S/verify.out" 2>&1
	grep -q '^[0-9]* passed, [0-9]* failed$' "$S/verify.out" || bad "tests/verify.sh $range runs to its end" "$(tail -5 "$S/verify.out")"
	grep '^ok - \|^FAIL - ' "$S/verify.out" | sed 's/^ok - /ok - verify /; s/^FAIL - /FAIL - verify /'
	pass=$((pass + $(grep -c '^ok - ' "$S/verify.out")))
	fail=$((fail + $(grep -c '^FAIL - ' "$S/verify.out")))
	grep '^known - ' "$S/verify.out" | sed 's/^known - /# known failure (tests\/verify\/known): verify /'
	grep '^# worst' "$S/verify.out"
done
echo "# prefilter: a bolt drawn for one camera's pixels, rendered without anti-aliasing"
P=$T/prefilter
mkdir -p "$P/px" "$P/aa"
$ZAP bolt scenes/light.zap -o "$P/aa/light.inc"
$ZAP bolt scenes/light.zap --frame-view 320,240,0.06 -o "$P/px/light.inc"
grep -q '^#declare Zap_Prefiltered = false;$' "$P/aa/light.inc" && grep -q '^#declare Zap_Prefiltered = true;$' "$P/px/light.inc" &&
	grep -q '^#declare Zap_Prefilter_Width = 320;$' "$P/px/light.inc" && grep -q '^camera { perspective$' "$P/px/light.inc" &&
	ok "the include says whether it is prefiltered, and for which camera" ||
	bad "the include says whether it is prefiltered, and for which camera"
# Two bolts under one prefix stop the parse naming --prefix; the same
# include read twice is harmless.
$ZAP bolt scenes/light.zap --seed 3 -o "$P/aa/other.inc"
for two in light other; do
	printf '#version 3.7;\n#include "light.inc"\n#include "%s.inc"\ncamera { location <830, 1100, 3700> look_at <830, 1100, 3800> }\nobject { Zap_Bolt }\n' \
		"$two" >"$P/aa/$two-twice.pov"
	$POVRAY +I"$P/aa/$two-twice.pov" +O"$P/aa/twice.png" +W16 +H12 -D +L"$P/aa" +Ltemplates >"$P/aa/$two-twice.log" 2>&1
	eval "st_$two=$?"
done
[ "$st_light" -eq 0 ] && [ "$st_other" -ne 0 ] &&
	tr '\n' ' ' <"$P/aa/other-twice.log" | sed 's/  */ /g' | grep -q 'zap: a second bolt under the prefix Zap: give each bolt its own, zap bolt --prefix NAME' &&
	ok "a second bolt under one prefix stops the parse naming --prefix; the same include twice renders" ||
	bad "a second bolt under one prefix stops the parse naming --prefix; the same include twice renders" \
		"exit $st_light and $st_other: $(grep -A2 'Parse Error' "$P/aa/other-twice.log")"
# make strike prefilters its bolt for the Makefile's STRIKE_CAMERA: it must
# be the camera scenes/strike.pov makes from strike.zap's target and ground
cam=$(makevar STRIKE_CAMERA)
$ZAP bolt scenes/strike.zap -o "$P/strike.inc"
want=$(awk '/^#declare Zap_Target = / { gsub(/[<>;,]/, " "); x = $4; y = $5; z = $6 }
	/^#declare Zap_Ground = / { sub(/;/, ""); g = $4 }
	END { printf "--location %g,%g,%g --look-at %g,%g,%g --angle 50", x + 14, g + 5, z - 42, x - 6, g + 0.6 * (y - g), z }' \
	"$P/strike.inc")
[ "$cam" = "$want" ] && ok "make strike's camera is scenes/strike.pov's ($cam)" ||
	bad "make strike's camera is scenes/strike.pov's" "Makefile: $cam; strike.pov: $want"
cam=$(makevar FIGURE6_CAMERA)
want="--location $(sed -n 's/^#declare Eye = <\(.*\)>;$/\1/p' scenes/figure6.pov | tr -d ' ')"
want="$want --look-at $(sed -n 's/^ *look_at <\(.*\)>$/\1/p' scenes/figure6.pov | tr -d ' ')"
want="$want --angle $(sed -n 's/^ *angle \([0-9.]*\)$/\1/p' scenes/figure6.pov)"
[ "$cam" = "$want" ] && ok "make figure6's camera is scenes/figure6.pov's ($cam)" ||
	bad "make figure6's camera is scenes/figure6.pov's" "Makefile: $cam; figure6.pov: $want"
cam=$(makevar FIGURE8_CAMERA)
want=$(awk '/^#declare Zap_Target = / { gsub(/[<>;,]/, " "); x = $4; z = $6 }
	/^#declare Zap_Ground = / { sub(/;/, ""); g = $4 }
	END { printf "--location %g,%g,%g --look-at %g,%g,%g --angle 52", x - 40, g + 8, z - 200, x - 5, g + 22, z }' \
	"$P/aa/light.inc")
[ "$cam" = "$want" ] && ok "make figure8's camera is scenes/figure8.pov's ($cam)" ||
	bad "make figure8's camera is scenes/figure8.pov's" "Makefile: $cam; figure8.pov: $want"
$POVRAY +Iscenes/figure4.pov +O"$P/other.png" +W80 +H60 $FASTFLAGS +L"$P/px" +Ltemplates >"$P/other.log" 2>&1
tr '\n' ' ' <"$P/other.log" | sed 's/  */ /g' | grep -q 'Parse Warning: zap: this bolt is prefiltered for 320x240 pixels' &&
	ok "rendered at another size, the include warns" || bad "rendered at another size, the include warns" "$(tail -3 "$P/other.log")"
# Figure 4's still at 320x240 (its main channel 1.8 pixels wide, its
# branches under one) and the channel alone: prefiltered and without
# anti-aliasing, and as make renders a bolt for any view (3 x 3 rays a
# pixel), each against zap render --media averaged over 4 x 4 rays.
$ZAP render scenes/light.zap --frame-view 1280,960,0.06 --media -o "$P/fine.pfm" &&
	oiiotool "$P/fine.pfm" --resize:filter=box 320x240 -o "$P/ref.exr" && oiiotool --dumpdata "$P/ref.exr" >"$P/ref.txt"
$ZAP render scenes/light.zap --frame-view 1280,960,0.06 --media --no-glow -o "$P/fine-c.pfm" &&
	oiiotool "$P/fine-c.pfm" --resize:filter=box 320x240 -o "$P/ref-c.exr" && oiiotool --dumpdata "$P/ref-c.exr" >"$P/ref-c.txt"
for run in "px:-A" "aa:+A0.0 +AM1 +R3"; do
	dir=${run%%:*}
	for part in 0 1; do
		# shellcheck disable=SC2086
		$POVRAY +Itests/prefilter.pov +O"$P/$dir-$part.exr" +FE +W320 +H240 +Q9 ${run#*:} -J -D +WT2 +L"$P/$dir" +Ltemplates \
			Declare=Part=$part >"$P/pov.log" 2>&1 && oiiotool --dumpdata "$P/$dir-$part.exr" >"$P/$dir-$part.txt"
		what="Figure 4's still at 320x240$([ $part = 1 ] && echo ', its channel alone,') $([ $dir = px ] && echo 'prefiltered, one ray a pixel' || echo 'for any view, 3 x 3 rays a pixel')"
		if build/imgcmp verify "$P/ref$([ $part = 1 ] && echo -c).txt" "$P/$dir-$part.txt" 0.03 0.01 0.99 0.01 >"$P/cmp.out" 2>&1; then
			ok "$what, against zap render --media over 4 x 4 rays: $(cat "$P/cmp.out")"
		else
			bad "$what, against zap render --media over 4 x 4 rays" "$(cat "$P/cmp.out"; tail -3 "$P/pov.log")"
		fi
	done
done
# make preview's settings: half the media samples, its light within 10%
$POVRAY +Itests/prefilter.pov +O"$P/preview.exr" +FE +W320 +H240 $FASTFLAGS +L"$P/px" +Ltemplates \
	Declare=Zap_Channel_Samples=5 Declare=Zap_Glow_Samples=3 >"$P/pov.log" 2>&1 && oiiotool --dumpdata "$P/preview.exr" >"$P/preview.txt"
if build/imgcmp verify "$P/ref.txt" "$P/preview.txt" 0.03 0.01 0 0.1 >"$P/cmp.out" 2>&1; then
	ok "make preview's samples keep Figure 4's still's light within 10%: $(cat "$P/cmp.out")"
else
	bad "make preview's samples keep Figure 4's still's light within 10%" "$(cat "$P/cmp.out")"
fi
same=1
for z in build/O0/zap build/asan/zap; do
	$z bolt scenes/light.zap --frame-view 320,240,0.06 -o "$P/again.inc" && cmp -s "$P/again.inc" "$P/px/light.inc" || same=0
done
$ZAP bolt scenes/figure2.zap --seed 3 --location 20,60,-150 --look-at 0,50,0 --angle 40 --width 200 --height 150 -o "$P/a.inc"
build/O0/zap bolt scenes/figure2.zap --seed 3 --location 20,60,-150 --look-at 0,50,0 --angle 40 --width 200 --height 150 -o "$P/b.inc"
cmp -s "$P/a.inc" "$P/b.inc" || same=0
[ $same = 1 ] && ok "prefiltered includes agree byte for byte across -O0, -O2 and sanitizer builds" ||
	bad "prefiltered includes agree byte for byte across -O0, -O2 and sanitizer builds"

echo "# lights: POV-Ray's line lights against the integral they stand for"
L=$T/light
mkdir -p "$L/line" "$L/each" "$L/k"
# lit DIR SIZE W H OPTIONS...: tests/lights.pov for DIR/bolt.inc, dumped to DIR/plane.txt
lit() {
	dir=$1 w=$2 h=$3
	shift 3
	$POVRAY +Itests/lights.pov +O"$dir/plane.exr" +FE +W"$w" +H"$h" $FASTFLAGS +L"$dir" +Ltemplates \
		"$@" >"$dir/pov.log" 2>&1 && oiiotool --dumpdata "$dir/plane.exr" >"$dir/plane.txt"
}
$ZAP bolt tests/light/line.zap -o "$L/line/bolt.inc"
if lit "$L/line" 12 2 Declare=View_X0=-4 Declare=View_Z0=1 Declare=View_S=12 Declare=Plane_Y=-1 &&
	awk -v ax=0 -v ay=5 -v az=0 -v bx=3 -v by=0 -v bz=0 -v py=-1 -v fd=2 -v x0=-4 -v z0=1 -v s=12 -v w=12 \
		-f tests/light/expect.awk "$L/line/plane.txt" >"$L/line/cmp.out" &&
	awk '/^worst/ { exit !($2 < 0.01) }' "$L/line/cmp.out"; then
	ok "a line light on a plane is the integral of its attenuation and cosine within 1% ($(tail -1 "$L/line/cmp.out"))"
else
	bad "a line light on a plane is the integral of its attenuation and cosine within 1%" \
		"$(cat "$L/line/cmp.out" 2>/dev/null; tail -5 "$L/line/pov.log")"
fi
# Figure 4's bolt over a diffuse plane 200 units wide: the default K lights
# against one light per segment (the paper's reference).
{ sed '$d' scenes/light.zap; printf 'lights = 0,\n)\n'; } >"$L/each.zap"
$ZAP bolt "$L/each.zap" -o "$L/each/bolt.inc"
$ZAP bolt scenes/light.zap -o "$L/k/bolt.inc"
if lit "$L/each" 64 64 Declare=View_S=200 && lit "$L/k" 64 64 Declare=View_S=200 &&
	[ "$(grep -c '^Zap_Line_Light' "$L/each/bolt.inc")" -gt 1000 ] &&
	build/imgcmp mean "$L/each/plane.txt" "$L/k/plane.txt" 0.02 >"$L/cmp.out"; then
	ok "Figure 4 on a plane: K lights within 2% of one per segment ($(cat "$L/cmp.out"))"
else
	bad "Figure 4 on a plane: K lights within 2% of one per segment" "$(cat "$L/cmp.out" 2>/dev/null; tail -5 "$L/k/pov.log")"
fi
# Light groups: the square inside Zap_Light_Group is lit and the one
# outside is not; the bolt's media and skeleton above them cast no shadow.
for B in 0 1; do
	$POVRAY +Itests/light-group.pov +O"$L/group$B.exr" +FE +W2 +H1 $FASTFLAGS +L"$L/k" +Ltemplates \
		Declare=Bolt=$B >"$L/group.log" 2>&1 && oiiotool --dumpdata "$L/group$B.exr" >"$L/group$B.txt"
done
if awk '/Pixel \(0/ { lit[FILENAME] = $4 } /Pixel \(1/ { dark[FILENAME] = $4 }
	END { for (f in lit) { if (!(lit[f] > 0.1 && dark[f] < 1e-4)) exit 1; v[++n] = lit[f] }
	      exit !(n == 2 && v[1] == v[2]) }' "$L/group0.txt" "$L/group1.txt"; then
	ok "Zap_Light_Group lights its object only; the bolt casts no shadow of its own light"
else
	bad "Zap_Light_Group lights its object only; the bolt casts no shadow of its own light" \
		"$(cat "$L/group0.txt" "$L/group1.txt" 2>/dev/null; tail -5 "$L/group.log")"
fi

echo "# glowing objects: POV-Ray's shells against zap render's eq. (5)-(6)"
G=$T/glow
mkdir -p "$G"
# glow [OPTIONS]: tests/glow.pov for $G/model.inc at 240x3, dumped to $G/pov.txt
glow() {
	$POVRAY +Itests/glow.pov +O"$G/pov.exr" +FE +W240 +H3 $FASTFLAGS +L"$G" +Ltemplates "$@" \
		>"$G/pov.log" 2>&1 && oiiotool --dumpdata "$G/pov.exr" >"$G/pov.txt"
}
$ZAP model tests/glow/sphere.soft -o "$G/model.inc"
if $ZAP render tests/glow/sphere.soft -o "$G/ref.pfm" --width 240 --height 3 --orthographic \
	--location 0,0,-10 --look-at 0,0,0 --right 6,0,0 --up 0,0.075,0 --pov-camera "$G/camera.inc" &&
	oiiotool --dumpdata "$G/ref.pfm" >"$G/ref.txt" && glow &&
	build/imgcmp profile "$G/ref.txt" "$G/pov.txt" 1 0.06 0.03 >"$G/cmp.out"; then
	# 0.06 of the peak k m is 0.03 of m
	ok "one sphere's glow across its silhouette: within 0.03 of m ($(tr '\n' ';' <"$G/cmp.out"))"
else
	bad "one sphere's glow across its silhouette: within 0.03 of m" "$(cat "$G/cmp.out" 2>/dev/null; tail -5 "$G/pov.log")"
fi
# A rotated ellipsoid in perspective: the blob's matrix is the one zap
# render inverts.
$ZAP model tests/glow/ellipsoid.soft -o "$G/model.inc"
if $ZAP render tests/glow/ellipsoid.soft -o "$G/ref.pfm" --width 90 --height 60 --location 0,0,-10 \
	--look-at 0,0,0 --angle 40 --pov-camera "$G/camera.inc" &&
	oiiotool --dumpdata "$G/ref.pfm" >"$G/ref.txt" &&
	$POVRAY +Itests/glow.pov +O"$G/pov.exr" +FE +W90 +H60 $FASTFLAGS +L"$G" +Ltemplates >"$G/pov.log" 2>&1 &&
	oiiotool --dumpdata "$G/pov.exr" >"$G/pov.txt" &&
	build/imgcmp match "$G/ref.txt" "$G/pov.txt" 0 0.03 1 >"$G/cmp.out"; then
	ok "a rotated ellipsoid's glow: every pixel within 0.03 of m ($(cat "$G/cmp.out"))"
else
	bad "a rotated ellipsoid's glow: every pixel within 0.03 of m" "$(cat "$G/cmp.out" 2>/dev/null; tail -5 "$G/pov.log")"
fi
$ZAP model tests/glow/sphere.soft -o "$G/model.inc"
# Struck by tests/anim/tiny.zap (contact at frame 2): dark at frame 1, then
# the main channel's intensity (0.1768 at frame 3) times k m at the middle.
centre() { awk '/Pixel \(120, 1\)/ { print $4 }' "$G/pov.txt"; }
$ZAP bolt tests/anim/tiny.zap --frame 1 -o "$G/bolt.inc" && glow Declare=Bolt=1 && before=$(awk '/Pixel/ && $4 > m { m = $4 } END { print m + 0 }' "$G/pov.txt")
$ZAP bolt tests/anim/tiny.zap --frame 3 -o "$G/bolt.inc" && glow Declare=Bolt=1 && after=$(centre)
main3=$($ZAP timeline tests/anim/tiny.zap | awk '$1 == 3 { print $2 }')
if awk -v b="${before:-1}" -v a="${after:-0}" -v m="$main3" 'BEGIN { exit !(b == 0 && a > 0 && (a / (0.5 * m) - 1) ^ 2 < 1e-4) }'; then
	ok "the struck glow is dark before the contact and follows the main channel after ($after = 0.5 x $main3)"
else
	bad "the struck glow is dark before the contact and follows the main channel after" \
		"before $before, after $after, main $main3; $(tail -5 "$G/pov.log")"
fi

# The glow drawn for one camera (Zap_Glow_Camera) against zap render:
# random models (tests/glow/verify.sh cases 1-12), each seen in
# perspective, orthographic and from inside its glow.
GLOW_DIR=$G/verify ZAP=$ZAP POVRAY=$POVRAY sh tests/glow/verify.sh 1 12 >"$G/verify.out" 2>&1
grep -q '^[0-9]* passed, [0-9]* failed$' "$G/verify.out" || bad "tests/glow/verify.sh 1 12 runs to its end" "$(tail -5 "$G/verify.out")"
grep '^ok - \|^FAIL - ' "$G/verify.out"
pass=$((pass + $(grep -c '^ok - ' "$G/verify.out")))
fail=$((fail + $(grep -c '^FAIL - ' "$G/verify.out")))
# POV-Ray skips a blob's surface within 0.01 of where a ray starts: the
# surface seen through the shells must be the surface seen alone
for soft in scenes/figure7.soft tests/glow/ellipsoid.soft; do
	$ZAP model "$soft" -o "$G/model.inc" && for shells in 0 1; do
		$POVRAY +Itests/glow-surface.pov +O"$G/surface$shells.exr" +FE +W320 +H240 $FASTFLAGS +L"$G" +Ltemplates \
			Declare=Shells=$shells >"$G/pov.log" 2>&1 && oiiotool --dumpdata "$G/surface$shells.exr" >"$G/surface$shells.txt"
	done
	if build/imgcmp match "$G/surface0.txt" "$G/surface1.txt" 0.001 0.001 1 >"$G/cmp.out" 2>&1; then
		ok "$soft: its surface through the camera glow's shells is its surface alone ($(cat "$G/cmp.out"))"
	else
		bad "$soft: its surface through the camera glow's shells is its surface alone" "$(cat "$G/cmp.out"; tail -3 "$G/pov.log")"
	fi
done
# ... and the include without Zap_Glow_Camera keeps its shells
$ZAP model tests/glow/sphere.soft -o "$G/model.inc"
grep -q '^#ifdef (Zap_Glow_Camera)$' "$G/model.inc" && grep -q 'Zap_Shell(Model_Glow_M' "$G/model.inc" &&
	grep -q 'Zap_Camera_Glow_Texture(Model_Shell_0,' "$G/model.inc" &&
	ok "a model's include holds both glows: the shells, and one drawn for Zap_Glow_Camera" ||
	bad "a model's include holds both glows: the shells, and one drawn for Zap_Glow_Camera"

echo "# animation: frames through make"
A=$T/anim
mkdir -p "$A"
cp tests/anim/tiny.zap "$A/tiny.zap"
# anim DIR [MAKE ARGS]: tests/anim/tiny.pov as a 6-frame animation at 80x60;
# --no-silent, as renders() counts the recipes make echoes (make -s test)
anim() {
	dir=$1
	shift
	${MAKE:-make} --no-print-directory --no-silent anim SCENE=tiny ANIM_POV=tests/anim/tiny.pov ANIM_SPEC="$A/tiny.zap" \
		ANIM_DIR="$dir" ANIM_WIDTH=80 ANIM_HEIGHT=60 "$@"
}
# the recipes make echoes that run POV-Ray (after the Makefile's POVENV)
renders() { grep -c '^\([A-Z_]*=[^ ]* \)*povray ' "$1"; }
if anim "$A/out" >"$A/run1.log" 2>&1 && [ "$(ls "$A"/out/frame-*.png | wc -l)" -eq 6 ] &&
	[ -s "$A/out/tiny.gif" ] && [ -s "$A/out/tiny.mp4" ] && [ -s "$A/out/sheet.png" ]; then
	ok "make anim renders 6 frames, the GIF, the MP4 and the contact sheet"
else
	bad "make anim renders 6 frames, the GIF, the MP4 and the contact sheet" "$(tail -20 "$A/run1.log")"
fi
streams=$(ffprobe -v error -show_entries stream=codec_name -of csv=p=0 "$A/out/tiny.mp4" 2>&1 | tr '\n' ' ')
[ "$streams" = "h264 " ] && grep -q "^zap: note: the MP4 has no thunder: no ANIM_LISTENER=X,Y,Z nor a --location in ANIM_CAMERA" "$A/run1.log" &&
	ok "make anim without a camera to hear from: no sound, and a note that says why" ||
	bad "make anim without a camera to hear from: no sound, and a note" "streams $streams; $(grep thunder "$A/run1.log")"
want=$($ZAP timeline "$A/tiny.zap" | awk '!/^#/ && $5 > best { best = $5; f = sprintf("%03d", $1) } END { print f }')
got=$(for f in "$A"/out/frame-*.png; do
	oiiotool "$f" --printstats | awk -v f="$f" '/Stats Avg/ { print f, $3 + $4 + $5 }'
done | awk '$2 > best { best = $2; f = $1 } END { print f }')
if [ "$got" = "$A/out/frame-$want.png" ]; then
	ok "the brightest frame is the timeline's brightest, frame $want"
else
	bad "the brightest frame is the timeline's brightest, frame $want" "brightest rendered: $got"
fi
anim "$A/out" >"$A/run2.log" 2>&1
if [ "$(renders "$A/run2.log")" -eq 0 ]; then
	ok "a second make anim renders nothing"
else
	bad "a second make anim renders nothing" "$(cat "$A/run2.log")"
fi
# The same frames over a real one-node Slurm cluster (tests/farm.sh).
sh tests/farm.sh "$T/farm" "$A/out" "$A/tiny.zap" >"$T/farm.out" 2>&1
sed -n 's/^ok - /ok - farm: /p' "$T/farm.out"
pass=$((pass + $(grep -c '^ok - ' "$T/farm.out")))
n=$(grep -c '^not ok' "$T/farm.out")
if [ "$n" -gt 0 ] || ! grep -q '^ok - the daemons it started are stopped' "$T/farm.out"; then
	fail=$((fail + (n > 0 ? n : 1)))
	grep -v '^ok - ' "$T/farm.out" | sed 's/^/FAIL - farm: /'
fi
sleep 1
touch "$A/tiny.zap"
anim "$A/out" >"$A/run3.log" 2>&1
if [ "$(renders "$A/run3.log")" -eq 6 ]; then
	ok "touching the spec re-renders every frame"
else
	bad "touching the spec re-renders every frame" "$(cat "$A/run3.log")"
fi
# POV-Ray's own animation loop over the same includes renders the same frames.
same=0
if $POVRAY tests/anim/tiny.ini >"$A/ini.log" 2>&1; then
	for i in 1 2 3 4 5 6; do
		idiff -fail 0 "$A/out/frame-00$i.png" "$A/out/pov-$i.png" >/dev/null 2>&1 && same=$((same + 1))
	done
fi
if [ $same -eq 6 ]; then
	ok "tests/anim/tiny.ini (+KFI/+KFF) renders the 6 frames make renders, pixel for pixel"
else
	bad "tests/anim/tiny.ini (+KFI/+KFF) renders the 6 frames make renders, pixel for pixel" \
		"$same of 6 the same; $(tail -5 "$A/ini.log")"
fi
# A frame that fails stops make with POV-Ray's message, the scene and the
# frame, and leaves no frame behind.
sed 's|^Zap_Include("tiny").*|&\n#if (Zap_Frame = 3) #error "frame 3 is broken on purpose" #end|' tests/anim/tiny.pov >"$A/broken.pov"
${MAKE:-make} --no-print-directory anim SCENE=tiny ANIM_POV="$A/broken.pov" ANIM_SPEC="$A/tiny.zap" \
	ANIM_DIR="$A/broken" ANIM_WIDTH=80 ANIM_HEIGHT=60 -j1 >"$A/broken.log" 2>&1
st=$?
if [ $st -ne 0 ] && grep -q 'frame 3 is broken on purpose' "$A/broken.log" &&
	grep -q "failed rendering $A/broken.pov to $A/broken/frame-003.png (frame 003)" "$A/broken.log" &&
	[ ! -e "$A/broken/frame-003.png" ] && [ ! -e "$A/broken/frame-003.png.tmp.png" ]; then
	ok "a failing frame stops make with POV-Ray's message and names the scene and frame"
else
	bad "a failing frame stops make with POV-Ray's message and names the scene and frame" "exit $st: $(tail -8 "$A/broken.log")"
fi
# Stopped in the middle of frame 2: interrupted (SIGINT to make's process
# group), POV-Ray killed (make notices and stops), or make's whole group
# killed at once (nothing can clean up). What is left counts as done only
# if it is whole, and the next run renders the rest. (A background job of a
# shell without job control starts with SIGINT ignored: env restores it.)
for how in interrupt kill-povray kill-make; do
	setsid env --default-signal=INT ${MAKE:-make} --no-print-directory anim SCENE=tiny ANIM_POV=tests/anim/tiny.pov \
		ANIM_SPEC="$A/tiny.zap" ANIM_DIR="$A/$how" ANIM_WIDTH=80 ANIM_HEIGHT=60 -j1 >"$A/$how.log" 2>&1 &
	pid=$!
	i=0
	while [ ! -e "$A/$how/frame-002.png.log" ] && [ $i -lt 600 ]; do sleep 0.05; i=$((i + 1)); done
	case $how in
	interrupt) kill -INT -$pid 2>/dev/null ;;
	kill-povray) pkill -KILL -s $pid -x povray ;;
	kill-make) kill -KILL -$pid ;;
	esac
	{ wait $pid; } 2>/dev/null
	left=$(ls "$A/$how"/frame-*.png 2>/dev/null | wc -l)
	anim "$A/$how" >"$A/$how-2.log" 2>&1
	if [ "$left" -lt 6 ] && [ "$(renders "$A/$how-2.log")" -eq $((6 - left)) ] &&
		[ "$(ls "$A/$how"/frame-*.png | wc -l)" -eq 6 ] && ! ls "$A/$how"/*.tmp.* >/dev/null 2>&1; then
		ok "$how mid-frame leaves $left whole frames and the next run renders the other $((6 - left))"
	else
		bad "$how mid-frame leaves whole frames and the next run renders the rest" \
			"left $left; $(tail -5 "$A/$how-2.log")"
	fi
done
# Frames prefiltered for the scene's camera (ANIM_CAMERA): includes made
# for it at the frames' size, rendered with OBJECTFLAGS, about the light of
# the frames drawn for any view; a new size makes every frame again.
cam="--location 0,1.5,-8 --look-at 0,1.2,0 --angle 40"
anim "$A/pf" ANIM_CAMERA="$cam" >"$A/pf1.log" 2>&1
flags=$(makevar OBJECTFLAGS)
light() { oiiotool "$1" --printstats | awk '/Stats Avg/ { print $3 + $4 + $5 }'; }
far=$(for i in 1 2 3 4 5 6; do echo "$(light "$A/out/frame-00$i.png") $(light "$A/pf/frame-00$i.png")"; done |
	awk '{ r = $2 / $1; if (r < 0.97 || r > 1.03) printf "frame %d: %.3f; ", NR, r }')
if [ "$(renders "$A/pf1.log")" -eq 6 ] && [ "$(grep -c -- "--frame 00[1-6] $cam --width 80 --height 60 -o" "$A/pf1.log")" -eq 6 ] &&
	[ "$(grep -c -- "+W80 +H60 $flags " "$A/pf1.log")" -eq 6 ] && grep -q '^#declare Zap_Prefilter_Width = 80;$' "$A/pf/tiny-004.inc" &&
	! grep -q 'prefiltered for' "$A"/pf/frame-*.png.log && [ -z "$far" ]; then
	ok "make anim ANIM_CAMERA=... prefilters each frame for the camera, its mean pixel within 3%"
else
	bad "make anim ANIM_CAMERA=... prefilters each frame for the camera, its mean pixel within 3%" "$far $(tail -5 "$A/pf1.log")"
fi
# with a camera, the sound is on by default: tiny.zap has no scale, so
# it is silence of the animation's length (and a note)
streams=$(ffprobe -v error -show_entries stream=codec_name -of csv=p=0 "$A/pf/tiny.mp4" 2>&1 | tr '\n' ' ')
loud=$(ffmpeg -nostdin -v error -i "$A/pf/thunder.wav" -f s16le - 2>/dev/null | od -An -v -td2 | tr -s ' ' '\n' | grep -cv '^0*$')
wd=$(ffprobe -v error -show_entries format=duration -of csv=p=0 "$A/pf/thunder.wav" 2>/dev/null)
[ "$streams" = "h264 aac " ] && [ "$loud" -eq 0 ] && [ "$wd" = 0.200000 ] &&
	grep -q "^zap: note: $A/tiny.zap gives no metres_per_unit, so its thunder is 0.2 s of silence$" "$A/pf1.log" &&
	ok "make anim with a camera and a spec of no scale: 0.2 s of silence in the MP4, and a note" ||
	bad "make anim with a camera and a spec of no scale: silence and a note" "streams $streams, $loud samples not 0, $wd s; $(grep thunder "$A/pf1.log")"
# THUNDER=1 then asks for the scale: the silence is made again, and fails
anim "$A/pf" ANIM_CAMERA="$cam" THUNDER=1 >"$A/pf1t.log" 2>&1
st=$?
[ $st -ne 0 ] && grep -q "tiny.zap: expected metres_per_unit in the spec for zap thunder" "$A/pf1t.log" &&
	[ "$(renders "$A/pf1t.log")" -eq 0 ] &&
	ok "make anim THUNDER=1 after a silent default run stops: the spec has no scale" ||
	bad "make anim THUNDER=1 after a silent default run stops" "exit $st; $(tail -3 "$A/pf1t.log")"
# THUNDER=1: the MP4 carries the thunder (AAC) and lasts as long as it.
mkdir -p "$A/snd"
sed 's/^  strokes = 2,$/  strokes = 2, metres_per_unit = 20,/' "$A/tiny.zap" >"$A/snd/tiny.zap"
${MAKE:-make} --no-print-directory anim SCENE=tiny ANIM_POV=tests/anim/tiny.pov ANIM_SPEC="$A/snd/tiny.zap" ANIM_DIR="$A/snd/out" \
	ANIM_WIDTH=80 ANIM_HEIGHT=60 ANIM_CAMERA="$cam" THUNDER=1 >"$A/snd.log" 2>&1
streams=$(ffprobe -v error -show_entries stream=codec_name -of csv=p=0 "$A/snd/out/tiny.mp4" 2>&1 | tr '\n' ' ')
vd=$(ffprobe -v error -select_streams v -show_entries stream=duration -of csv=p=0 "$A/snd/out/tiny.mp4" 2>/dev/null)
wd=$(ffprobe -v error -show_entries format=duration -of csv=p=0 "$A/snd/out/thunder.wav" 2>/dev/null)
[ "$streams" = "h264 aac " ] && awk -v v="$vd" -v w="$wd" 'BEGIN { exit !(w > 0.5 && v >= w - 1 / 30 && v <= w + 1 / 15) }' &&
	ok "make anim THUNDER=1 puts the thunder into the MP4, which lasts until it ends ($vd s for $wd s of sound)" ||
	bad "make anim THUNDER=1 puts the thunder into the MP4" "streams $streams, video $vd s, sound $wd s; $(tail -3 "$A/snd.log")"
# ANIM_LISTENER moves the listener: the sound is made again, no frame
wd1=$wd
${MAKE:-make} --no-print-directory anim SCENE=tiny ANIM_POV=tests/anim/tiny.pov ANIM_SPEC="$A/snd/tiny.zap" ANIM_DIR="$A/snd/out" \
	ANIM_WIDTH=80 ANIM_HEIGHT=60 ANIM_CAMERA="$cam" ANIM_LISTENER=0,1.5,-800 >"$A/snd3.log" 2>&1
wd=$(ffprobe -v error -show_entries format=duration -of csv=p=0 "$A/snd/out/thunder.wav" 2>/dev/null)
[ "$(renders "$A/snd3.log")" -eq 0 ] && grep -q -- "--listener 0,1.5,-800 " "$A/snd3.log" &&
	awk -v a="$wd1" -v b="$wd" 'BEGIN { exit !(b > a + 2) }' &&
	ok "make anim ANIM_LISTENER=X,Y,Z: the thunder heard there, 792 units (15.8 km) farther ($wd1 s, then $wd s), no frame rendered" ||
	bad "make anim ANIM_LISTENER=X,Y,Z: the thunder heard there" "$wd1 s, $wd s; $(tail -3 "$A/snd3.log")"
# set before zap.mk is read (here from the environment, as a Makefile
# would), ANIM_LISTENER and THUNDER are kept
ANIM_LISTENER=0,2,-900 THUNDER=1 ${MAKE:-make} --no-print-directory -n anim SCENE=tiny ANIM_POV=tests/anim/tiny.pov \
	ANIM_SPEC="$A/snd/tiny.zap" ANIM_DIR="$A/snd/out" ANIM_WIDTH=80 ANIM_HEIGHT=60 >"$A/snd7.log" 2>&1
grep -q -- "--listener 0,2,-900 " "$A/snd7.log" && ! grep -q -- "--or-silence" "$A/snd7.log" &&
	ok "ANIM_LISTENER and THUNDER set before zap.mk is read are kept" ||
	bad "ANIM_LISTENER and THUNDER set before zap.mk is read are kept" "$(grep -A1 'zap thunder' "$A/snd7.log")"
${MAKE:-make} --no-print-directory -n anim ANIM_LISTENER='1,2,3 --peak 0.1' >"$A/snd8.log" 2>&1
grep -q "zap: expected ANIM_LISTENER as one X,Y,Z, found '1,2,3 --peak 0.1'" "$A/snd8.log" &&
	ok "make anim ANIM_LISTENER='1,2,3 --peak 0.1' stops: one X,Y,Z" ||
	bad "make anim ANIM_LISTENER='1,2,3 --peak 0.1' stops" "$(cat "$A/snd8.log")"
${MAKE:-make} --no-print-directory -n anim ANIM_LISTENER='0,0,$(shell touch "$A/snd/hacked")' >"$A/snd4.log" 2>&1
[ ! -e "$A/snd/hacked" ] && grep -q "zap: expected ANIM_LISTENER as words of letters, digits, commas" "$A/snd4.log" &&
	ok "make anim ANIM_LISTENER='\$(shell ...)' stops before any recipe" ||
	bad "make anim ANIM_LISTENER='\$(shell ...)' stops before any recipe" "$(cat "$A/snd4.log")"
# a shipped scene's camera is set after zap.mk is read: its thunder is
# still made, first
${MAKE:-make} --no-print-directory -n anim SCENE=figure6 >"$A/snd5.log" 2>&1
first=$(grep -n '^build/zap \(thunder\|bolt\)' "$A/snd5.log" | head -1)
case $first in
*"build/zap thunder scenes/figure6.zap --location "*) ok "make -n anim SCENE=figure6 makes the thunder first, at the scene's camera" ;;
*) bad "make -n anim SCENE=figure6 makes the thunder first" "$first" ;;
esac
${MAKE:-make} --no-print-directory -n anim THUNDER=yes >"$A/snd2.log" 2>&1
grep -q "expected THUNDER=1, THUNDER=0 or none, found 'yes'" "$A/snd2.log" && ok "make anim THUNDER=yes stops with a message" ||
	bad "make anim THUNDER=yes stops with a message" "$(cat "$A/snd2.log")"
anim "$A/pf" ANIM_CAMERA="$cam" >"$A/pf2.log" 2>&1
anim "$A/pf" ANIM_CAMERA="$cam" ANIM_WIDTH=96 ANIM_HEIGHT=72 >"$A/pf3.log" 2>&1
w96=$(grep -c '^#declare Zap_Prefilter_Width = 96;$' "$A/pf/tiny-004.inc")
anim "$A/pf" >"$A/pf4.log" 2>&1
if [ "$(renders "$A/pf2.log")" -eq 0 ] && [ "$(renders "$A/pf3.log")" -eq 6 ] && [ "$w96" -eq 1 ] &&
	[ "$(renders "$A/pf4.log")" -eq 6 ] && grep -q '^#declare Zap_Prefiltered = false;$' "$A/pf/tiny-004.inc" &&
	[ "$(oiiotool --info "$A/pf/frame-006.png" | grep -c ' 80 x  *60')" -eq 1 ]; then
	ok "an animation is made again for a new size or camera, and only then"
else
	bad "an animation is made again for a new size or camera, and only then" "$(tail -3 "$A/pf2.log") / $(tail -3 "$A/pf3.log") / $(tail -3 "$A/pf4.log")"
fi
# make -j4: every file is written by one job, once.
anim "$A/j4" -j4 >"$A/j4.log" 2>&1
dups=$(grep -o ' +O[^ ]*\| -o [^ ]*' "$A/j4.log" | sort | uniq -d)
if [ "$(renders "$A/j4.log")" -eq 6 ] && [ -z "$dups" ] && [ "$(ls "$A"/j4/frame-*.png | wc -l)" -eq 6 ]; then
	ok "make -j4 anim writes each include and frame once ($(grep -c ' +O[^ ]*\| -o [^ ]*' "$A/j4.log") outputs)"
else
	bad "make -j4 anim writes each include and frame once" "twice: $dups; $(tail -5 "$A/j4.log")"
fi

# A scene of one's own, away from scenes/: its outputs are named after it,
# nothing a shipped scene needs is built, and each frame prints its time
# and the time left.
sed 's/^Zap_Include("tiny")/Zap_Include("land")/' tests/anim/tiny.pov >"$A/land.pov"
cp tests/anim/tiny.zap "$A/land.zap"
${MAKE:-make} --no-print-directory --no-silent anim ANIM_POV="$A/land.pov" ANIM_SPEC="$A/land.zap" \
	ANIM_DIR="$A/land" ANIM_WIDTH=80 ANIM_HEIGHT=60 >"$A/land.log" 2>&1
st=$?
if [ $st -eq 0 ] && [ -s "$A/land/land.gif" ] && [ -s "$A/land/land.mp4" ] && ! grep -q 'coach\|loco\|figure6' "$A/land.log" &&
	[ "$(grep -c '^zap: frame 00[1-6] in [0-9.]* s, [1-6] of 6 done, about [0-9]* min [0-9][0-9] s left$' "$A/land.log")" -eq 6 ] &&
	grep -q '^zap: frame 006 in [0-9.]* s, 6 of 6 done, about 0 min 00 s left$' "$A/land.log"; then
	ok "make anim ANIM_POV=elsewhere/land.pov writes land.gif and land.mp4, builds nothing of figure6's, and prints each frame's time and the time left"
else
	bad "make anim ANIM_POV=elsewhere/land.pov writes land.gif and land.mp4, builds nothing of figure6's, and prints each frame's time and the time left" \
		"exit $st: $(grep -v '^GLIBC\|^	' "$A/land.log" | tail -8)"
fi
# New flags for POV-Ray render the frames again, and only then.
flags="+Q9 +A0.0 +AM1 +R2 -J -D +WT2"
anim "$A/out" POVFLAGS="$flags" >"$A/flags1.log" 2>&1
anim "$A/out" POVFLAGS="$flags" >"$A/flags2.log" 2>&1
anim "$A/out" >"$A/flags3.log" 2>&1
if [ "$(renders "$A/flags1.log")" -eq 6 ] && grep -q -- "+W80 +H60 $flags " "$A/flags1.log" &&
	[ "$(renders "$A/flags2.log")" -eq 0 ] && [ "$(renders "$A/flags3.log")" -eq 6 ]; then
	ok "an animation is rendered again for new POVFLAGS, back to the old ones too, and only then"
else
	bad "an animation is rendered again for new POVFLAGS, back to the old ones too, and only then" \
		"renders: $(renders "$A/flags1.log") $(renders "$A/flags2.log") $(renders "$A/flags3.log")"
fi

# The manual renders with no warning from groff.
MANWIDTH=80 man --warnings -E UTF-8 -l gen/zap.1 >"$T/man.out" 2>"$T/man.err"
[ ! -s "$T/man.err" ] && grep -q '^ *zap - lightning for POV-Ray' "$T/man.out" &&
	ok "man -l gen/zap.1 renders the manual without a warning" ||
	bad "man -l gen/zap.1 renders the manual without a warning" "$(head -5 "$T/man.err")"

echo "# a scene of one's own: make install, zap new, and its folder's make"
# installed into a prefix of its own, used from a folder outside the
# repository: only installed files
O=$(mktemp -d /tmp/zap-own.XXXXXX)
P=$O/prefix
if ${MAKE:-make} --no-print-directory install PREFIX="$P" >"$O/install.log" 2>&1 &&
	[ -x "$P/bin/zap" ] && [ -s "$P/share/zap/zap.inc" ] && [ -s "$P/share/zap/zap.mk" ] &&
	[ -s "$P/share/zap/starter/Makefile" ] && [ -s "$P/share/man/man1/zap.1" ] &&
	[ "$("$P/bin/zap" --library)" = "$(realpath "$P/share/zap")" ]; then
	ok "make install PREFIX=... installs zap, zap.inc, zap.mk, the starter and the manual; zap --library names them"
else
	bad "make install PREFIX=... installs zap, zap.inc, zap.mk, the starter and the manual" "$(tail -5 "$O/install.log")"
fi
L=$O/land
"$P/bin/zap" new land "$L" >"$O/new.log" 2>&1
st=$?
[ $st -eq 0 ] && [ "$(LC_ALL=C ls "$L" | tr '\n' ' ')" = "Makefile land.ini land.pov land.zap " ] &&
	grep -q "^ZAP    = $(realpath "$P")/bin/zap$" "$L/Makefile" && grep -q '^Zap_Include("land")$' "$L/land.pov" &&
	ok "zap new land DIR writes land.zap, land.pov, land.ini and a Makefile of the installed zap" ||
	bad "zap new land DIR writes land.zap, land.pov, land.ini and a Makefile of the installed zap" "exit $st: $(cat "$O/new.log")"
cp "$L/land.pov" "$O/land.pov.was"
echo "// mine" >>"$L/land.pov"
"$P/bin/zap" new land "$L" >"$O/new2.log" 2>&1
st=$?
"$P/bin/zap" new 'x;y' "$O/bad" >"$O/new3.log" 2>&1
st3=$?
[ $st -eq 1 ] && grep -q "land.zap is there already: zap new writes only a folder's new files, so nothing was written" "$O/new2.log" && tail -1 "$L/land.pov" | grep -q '^// mine$' &&
	[ $st3 -eq 2 ] && grep -q "expected NAME as a letter" "$O/new3.log" && [ ! -e "$O/bad" ] &&
	ok "zap new over a folder's own files writes nothing (exit 1), and a name that is not a word is refused (exit 2)" ||
	bad "zap new over a folder's own files writes nothing (exit 1), and a name that is not a word is refused (exit 2)" \
		"exit $st: $(cat "$O/new2.log"); exit $st3: $(cat "$O/new3.log")"
cp "$O/land.pov.was" "$L/land.pov"
# its make: the still, golden and check, and the animation
own() { (cd "$L" && ${MAKE:-make} --no-print-directory WIDTH=96 HEIGHT=72 ANIM_WIDTH=64 ANIM_HEIGHT=48 "$@"); }
if own >"$O/still.log" 2>&1 && [ "$(oiiotool --info "$L/build/land.png" | grep -c ' 96 x  *72,')" -eq 1 ] &&
	grep -q "^zap: rendered build/land.png$" "$O/still.log" &&
	grep -q "^// It needs zap.inc: POV-Ray's +L with the folder zap --library prints.$" "$L/build/still/96x72/land.inc"; then
	bright=$(oiiotool --dumpdata "$L/build/land.png" | awk '/Pixel/ && $6 >= 200 { n++ } END { print n + 0 }')
	[ "$bright" -ge 4 ] && ok "its make renders build/land.png at WIDTH x HEIGHT, the bolt in it ($bright bright pixels), its include saying it needs zap.inc" ||
		bad "its make renders build/land.png at WIDTH x HEIGHT, the bolt in it" "$bright bright pixels"
else
	bad "its make renders build/land.png at WIDTH x HEIGHT, its include saying it needs zap.inc" "$(tail -5 "$O/still.log")"
fi
own golden >"$O/golden.log" 2>&1
own check >"$O/check1.log" 2>&1
st1=$?
oiiotool "$L/build/land.png" --mulc 0.5 -o "$L/golden/land.png"
own check >"$O/check2.log" 2>&1
st2=$?
[ $st1 -eq 0 ] && grep -q 'matches golden/land.png' "$O/check1.log" && [ $st2 -ne 0 ] &&
	grep -q 'differs from golden/land.png' "$O/check2.log" && [ -s "$L/build/land-diff.png" ] &&
	ok "make golden keeps the still; make check passes on it and fails on another, with a picture of the difference" ||
	bad "make golden keeps the still; make check passes on it and fails on another" \
		"exit $st1: $(tail -3 "$O/check1.log"); exit $st2: $(tail -3 "$O/check2.log")"
# a new CAMERA makes the still's bolt again, for that camera, and only then
cam2="--location -150,15,-700 --look-at 0,200,0 --angle 50"
own CAMERA="$cam2" >"$O/cam1.log" 2>&1
own CAMERA="$cam2" >"$O/cam2.log" 2>&1
[ "$(grep -c "bolt land.zap $cam2 --width 96 --height 72 -o" "$O/cam1.log")" -eq 1 ] && ! grep -q 'bolt land.zap' "$O/cam2.log" &&
	ok "its make makes the still's bolt again for a new CAMERA, and only then" ||
	bad "its make makes the still's bolt again for a new CAMERA, and only then" "$(tail -3 "$O/cam1.log") / $(tail -3 "$O/cam2.log")"
frames=$("$P/bin/zap" timeline "$L/land.zap" | grep -vc '^#')
if own anim -j2 >"$O/anim.log" 2>&1 && [ -s "$L/build/anim/land.gif" ] && [ -s "$L/build/anim/land.mp4" ] &&
	[ "$(ls "$L/build/anim" | grep -c '^frame-[0-9]*\.png$')" -eq "$frames" ] &&
	[ "$(grep -c '^zap: frame [0-9]* in ' "$O/anim.log")" -eq "$frames" ]; then
	ok "its make anim renders the $frames frames, land.gif and land.mp4"
else
	bad "its make anim renders the frames, land.gif and land.mp4" "$(grep -v '^GLIBC' "$O/anim.log" | tail -5)"
fi
# its thunder (metres_per_unit = 2: 800 m of bolt 1.6 km away) in the MP4
streams=$(ffprobe -v error -show_entries stream=codec_name -of csv=p=0 "$L/build/anim/land.mp4" 2>&1 | tr '\n' ' ')
wd=$(ffprobe -v error -show_entries format=duration -of csv=p=0 "$L/build/anim/thunder.wav" 2>/dev/null)
[ "$streams" = "h264 aac " ] && ! grep -q "note:" "$O/anim.log" && awk -v d="$wd" 'BEGIN { exit !(d > 4 && d < 8) }' &&
	ok "its make anim puts the bolt's thunder into land.mp4 ($wd s)" ||
	bad "its make anim puts the bolt's thunder into land.mp4" "streams $streams, $wd s; $(grep -i 'thunder\|note' "$O/anim.log")"
# an installed farm.mk: make farm-status in the scene's folder works
own farm-status >"$O/farm.log" 2>&1 && grep -q "^zap: $frames frames: $frames done, 0 running" "$O/farm.log" &&
	ok "its make farm-status reports the $frames frames done" ||
	bad "its make farm-status reports the frames done" "$(cat "$O/farm.log")"
# uninstall takes away every file install wrote
if ${MAKE:-make} --no-print-directory uninstall PREFIX="$P" >"$O/uninstall.log" 2>&1 && [ -d "$P/bin" ] &&
	[ -z "$(find "$P" ! -type d)" ]; then
	ok "make uninstall PREFIX=... removes every file make install wrote"
else
	bad "make uninstall PREFIX=... removes every file make install wrote" "left: $(find "$P" ! -type d | head -5)"
fi
rm -rf "$O"

# A still is rendered again for a new size, and only then (build/size).
got=""
rm -f build/figure7.png
for size in 64x48 64x48 80x60 64x48; do
	${MAKE:-make} --no-print-directory --no-silent figure7 WIDTH=${size%x*} HEIGHT=${size#*x} >"$T/size.log" 2>&1
	got="$got $(renders "$T/size.log")$(oiiotool --info build/figure7.png | grep -c " ${size%x*} x  *${size#*x},")"
done
[ "$got" = " 11 01 11 11" ] && ok "make figure7 renders again for a new size, back to an old one too, and only then" ||
	bad "make figure7 renders again for a new size, back to an old one too, and only then" "renders and sizes:$got"
# ... and for new flags (build/flags/full), and only then; a still of
# other flags (figure4's, build/flags/fast) is not rendered again.
${MAKE:-make} --no-print-directory figure4 WIDTH=64 HEIGHT=48 >/dev/null 2>&1
got=""
for f in "+Q9 +A0.0 +AM1 +R2 -J -D +WT2" "+Q9 +A0.0 +AM1 +R2 -J -D +WT2" ""; do
	${MAKE:-make} --no-print-directory --no-silent figure7 figure4 WIDTH=64 HEIGHT=48 ${f:+POVFLAGS="$f"} >"$T/flags.log" 2>&1
	got="$got $(renders "$T/flags.log")"
done
[ "$got" = " 1 0 1" ] && ok "make figure7 renders again for new POVFLAGS, back to the old ones too, and only then; figure4 (FASTFLAGS) never" ||
	bad "make figure7 renders again for new POVFLAGS, back to the old ones too, and only then; figure4 (FASTFLAGS) never" "renders:$got"

echo "$pass passed, $fail failed"
[ $fail -eq 0 ]
