#!/bin/sh
# The randomized comparison of glowing objects: a model's glow drawn for
# its camera (Zap_Glow_Camera) against zap render's eq. (5)-(6), case by
# case (tests/glow/draw.awk draws each model and its cameras).
#   sh tests/glow/verify.sh FIRST COUNT     cases FIRST .. FIRST+COUNT-1
# A pixel passes within max(3% of the reference, 1% of its peak); an
# image passes with 99% of its pixels and its summed light within 1%.
# Prints "ok - ..." or "FAIL - ..." per image, then "N passed, N failed".
set -u
cd "$(dirname "$0")/../.." || exit 3
ZAP=${ZAP:-build/zap}
POVRAY=${POVRAY:-povray}
AWK=${AWK:-$(command -v mawk || echo awk)}
G=${GLOW_DIR:-build/verify-glow}
first=${1:-1} count=${2:-10}
pass=0 fail=0
mkdir -p "$G"
cp tests/glow.pov "$G/glow.pov"
k=$first
while [ "$k" -lt $((first + count)) ]; do
	$AWK -v cs=$k -v what=model -f tests/glow/draw.awk >"$G/case.soft" &&
		$ZAP model "$G/case.soft" -o "$G/model.inc" || { fail=$((fail + 1)); echo "FAIL - glow case $k: zap model"; k=$((k + 1)); continue; }
	for kind in perspective orthographic inside; do
		$AWK -v cs=$k -v what=$kind -f tests/glow/draw.awk >"$G/camera.txt"
		args=$(sed -n 1p "$G/camera.txt") declares=$(sed -n 2p "$G/camera.txt")
		rm -f "$G/ref.pfm" "$G/pov.exr" "$G/cmp.out" "$G/pov.log"
		# shellcheck disable=SC2086
		$ZAP render "$G/case.soft" -o "$G/ref.pfm" --width 64 --height 48 $args --pov-camera "$G/camera.inc" &&
			$POVRAY +I"$G/glow.pov" +O"$G/pov.exr" +FE +W64 +H48 +Q9 -A -J -D +WT2 +L"$G" +Ltemplates \
				$declares >"$G/pov.log" 2>&1 &&
			oiiotool --dumpdata "$G/ref.pfm" >"$G/ref.txt" && oiiotool --dumpdata "$G/pov.exr" >"$G/pov.txt" &&
			build/imgcmp verify "$G/ref.txt" "$G/pov.txt" 0.03 0.01 0.99 0.01 >"$G/cmp.out" 2>&1
		if [ $? -eq 0 ]; then
			pass=$((pass + 1))
			echo "ok - glow case $k $kind: $(cat "$G/cmp.out")"
		else
			fail=$((fail + 1))
			echo "FAIL - glow case $k $kind: $(if [ -s "$G/cmp.out" ]; then cat "$G/cmp.out"; else tail -3 "$G/pov.log"; fi)"
			cp "$G/case.soft" "$G/fail-$k.soft" && cp "$G/camera.txt" "$G/fail-$k-$kind.camera"
		fi
	done
	k=$((k + 1))
done
echo "$pass passed, $fail failed"
[ $fail -eq 0 ]
