#!/bin/sh
# The randomized shading comparison: POV-Ray's media against zap render,
# case by case (tests/verify/draw.awk draws each spec and its cameras).
#   sh tests/verify.sh FIRST COUNT     cases FIRST .. FIRST+COUNT-1
# (KINDS="coarse distant" sees them through those cameras only; POVX
# passes POV-Ray more options)
# Every camera's image is compared with zap render --media (the line
# integrals of the include's densities); side on, a flat bolt's also with
# the paper's eq. (1)-(3). A pixel passes within max(3% of the reference,
# 1% of its peak); an image passes with 99% of its pixels and its summed
# light within 1%. The coarse and distant cameras see the bolt prefiltered
# to their pixels (zap bolt with their options), without anti-aliasing,
# against zap render --media averaged over 16 x 16 rays a pixel for the
# channel (4 x 4 missed 3% of a sharp channel's light: case 10048
# coarse) and 4 x 4 for the glow, smooth on a pixel's scale. The fog
# camera is one of the first five in black fog 10 W to 316 W deep (an
# absorbing atmosphere as dense in odd cases), against zap render --fog
# (its worst.camera's --fog D is POV-Ray's Declare=Fog=D). Prints
# "ok - ..." or "FAIL - ..." per image, the worst image's spec and camera
# (build/verify/worst.*), then "N passed, N failed". A failure listed in
# tests/verify/known (case, camera, why) is printed "known - ..." and not
# counted.
set -u
cd "$(dirname "$0")/.." || exit 3
ZAP=${ZAP:-build/zap}
POVRAY=${POVRAY:-povray}
# the cases are mawk's (Debian's awk) srand(K): another awk draws others
AWK=${AWK:-$(command -v mawk || echo awk)}
V=${VERIFY_DIR:-build/verify}
first=${1:-1} count=${2:-20}
pass=0 fail=0 worst=101 worst_what=""
mkdir -p "$V/px"
cp tests/media.pov "$V/media.pov"
cp tests/media.pov "$V/px/media.pov"
# compare CASE KIND MODE: the last pair of images ($V/$ref and
# $V/pov.exr); keeps the worst
compare() {
	what="case $1 $2 against $3"
	oiiotool --dumpdata "$V/$ref" >"$V/ref.txt" && oiiotool --dumpdata "$V/pov.exr" >"$V/pov.txt" &&
		build/imgcmp verify "$V/ref.txt" "$V/pov.txt" 0.03 0.01 0.99 0.01 >"$V/cmp.out" 2>&1
	status=$?
	if [ $status -ne 0 ] && grep -q "^$1 $2 " tests/verify/known; then
		echo "known - $what: $(cat "$V/cmp.out") ($(grep "^$1 $2 " tests/verify/known | sed 's/^[0-9]* [a-z]* *# *//'))"
	elif [ $status -eq 0 ]; then
		pass=$((pass + 1))
		echo "ok - $what: $(cat "$V/cmp.out")$(grep -q "^$1 $2 " tests/verify/known &&
			echo ' (listed in tests/verify/known, and passes: take it out)')"
	else
		fail=$((fail + 1))
		echo "FAIL - $what: $(if [ -s "$V/cmp.out" ]; then cat "$V/cmp.out"; else tail -3 "$V/pov.log"; fi)"
	fi
	share=$(sed -n 's/^\([0-9.]*\)% of pixels.*/\1/p' "$V/cmp.out")
	if [ -n "$share" ] && awk -v s="$share" -v w="$worst" 'BEGIN { exit !(s < w) }'; then
		worst=$share worst_what=$what
		cp "$V/case.zap" "$V/worst.zap" && printf '%s%s\n' "$args" "$([ "$3" = media ] && echo ' --media')" >"$V/worst.camera"
		cp "$V/$ref" "$V/worst-$ref" && cp "$V/pov.exr" "$V/worst-pov.exr"
	fi
}
k=$first
while [ "$k" -lt $((first + count)) ]; do
	$AWK -v cs=$k -v what=spec -f tests/verify/draw.awk >"$V/case.zap" &&
		$ZAP bolt "$V/case.zap" -o "$V/bolt.inc" || { fail=$((fail + 1)); echo "FAIL - case $k: zap bolt"; k=$((k + 1)); continue; }
	for kind in ${KINDS:-side oblique perspective up inside coarse distant fog}; do
		args=$($AWK -v cs=$k -v what=$kind -f tests/verify/draw.awk "$V/bolt.inc")
		# the fog kind's POV-Ray scene takes its --fog as Fog
		# (and odd cases' in an absorbing atmosphere instead)
		fog=$(printf '%s\n' "$args" | sed -n 's/.* --fog \([^ ]*\).*/Declare=Fog=\1/p')
		[ -n "$fog" ] && [ $((k % 2)) -eq 1 ] && fog="$fog Declare=Absorb=1"
		modes="--media"
		[ $kind = side ] && grep -q 'flat = 1' "$V/case.zap" && modes="--media paper"
		if [ $kind = coarse ] || [ $kind = distant ]; then
			ref=ref.exr
			rm -f "$V/ref.exr" "$V/pov.exr" "$V/cmp.out" "$V/pov.log" "$V/px/bolt.inc"
			# shellcheck disable=SC2086
			$ZAP bolt "$V/case.zap" -o "$V/px/bolt.inc" --width 64 --height 64 $args &&
				$ZAP render "$V/case.zap" -o "$V/fine.pfm" --width 1024 --height 1024 $args --media --no-glow \
					--pov-camera "$V/px/camera.inc" &&
				$ZAP render "$V/case.zap" -o "$V/glow.pfm" --width 256 --height 256 $args --media --no-channel &&
				oiiotool "$V/fine.pfm" --resize:filter=box 64x64 "$V/glow.pfm" --resize:filter=box 64x64 --add \
					-o "$V/ref.exr" &&
				$POVRAY +I"$V/px/media.pov" +O"$V/pov.exr" +FE +W64 +H64 +Q9 -A -J -D +WT2 +L"$V/px" \
					+Ltemplates >"$V/pov.log" 2>&1
			compare $k $kind "media, prefiltered"
			continue
		fi
		ref=ref.pfm
		for mode in $modes; do
			rm -f "$V/ref.pfm" "$V/pov.exr" "$V/cmp.out" "$V/pov.log"
			# shellcheck disable=SC2086
			$ZAP render "$V/case.zap" -o "$V/ref.pfm" --width 64 --height 64 $args \
				$([ $mode = --media ] && echo --media) --pov-camera "$V/camera.inc" &&
				$POVRAY +I"$V/media.pov" +O"$V/pov.exr" +FE +W64 +H64 +Q9 -A -J -D +WT2 +L"$V" +Ltemplates \
					$fog ${POVX:-} >"$V/pov.log" 2>&1
			compare $k $kind ${mode#--}
		done
	done
	k=$((k + 1))
done
[ -n "$worst_what" ] && echo "# worst: $worst_what, $worst% of pixels; spec $V/worst.zap, camera $(cat "$V/worst.camera")"
echo "$pass passed, $fail failed"
[ $fail -eq 0 ]
