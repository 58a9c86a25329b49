#!/bin/sh
# make bench: generation speed and POV-Ray's parse time for generated
# includes. Measures and prints; never fails the build. Each figure is the
# median of 3 runs with the spread (min-max) beside it.
set -u
cd "$(dirname "$0")/.." || exit 3
B=build/bench
mkdir -p "$B"

now() { date +%s.%N; }
median3() { printf '%s\n' "$@" | sort -g | sed -n 2p; }
spread3() { printf '%s\n' "$@" | sort -g | sed -n '1p;3p' | tr '\n' ' ' | awk '{printf "%.3g-%.3g", $1, $2}'; }

# A main channel only, straight down, of about N segments of length 0.1.
spec() {
	drop=$(awk "BEGIN{print $1 * 0.1 * 0.955}")
	printf 'LIGHTNING(POINT{0, %s, 0}, 1, 0, segment_length = UNIFORM{0.1, 0.1}, max_depth = 0, max_segments = 10000000)\n' "$drop" >"$B/n$1.zap"
}

echo "machine: $(nproc) cores, $(awk '/MemTotal/{printf "%.0f GiB", $2/1048576}' /proc/meminfo), $(sed -n 's/^model name[^:]*: //p' /proc/cpuinfo | head -1)"
echo
printf '%-28s %12s %14s %14s\n' "generation (zap bolt)" segments "seconds" "segments/s"
for n in 10000 100000 1000000; do
	spec $n
	t=""
	for i in 1 2 3; do
		t0=$(now); build/zap bolt "$B/n$n.zap" -o "$B/n$n.inc"; t1=$(now)
		t="$t $(awk "BEGIN{print $t1 - $t0}")"
	done
	segs=$(sed -n 's/^#declare Zap_Count = \(.*\);/\1/p' "$B/n$n.inc")
	m=$(median3 $t)
	printf '%-28s %12s %8.3f %-5s %14.0f\n' "" "$segs" "$m" "($(spread3 $t))" "$(awk "BEGIN{print $segs / $m}")"
done
echo
printf '%-28s %12s %14s %16s\n' "POV-Ray parse (shaded)" segments "seconds" "s per 10k"
for n in 1000 4000 10000; do
	spec $n
	build/zap bolt "$B/n$n.zap" -o "$B/bolt.inc"
	segs=$(sed -n 's/^#declare Zap_Count = \(.*\);/\1/p' "$B/bolt.inc")
	t=""
	for i in 1 2 3; do
		povray +Itests/parse.pov +O"$B/parse.png" +W1 +H1 -D +L"$B" +Ltemplates >"$B/parse.log" 2>&1
		t="$t $(sed -n 's/.*Parse Time:.*(\([0-9.]*\) seconds).*/\1/p' "$B/parse.log")"
	done
	m=$(median3 $t)
	printf '%-28s %12s %8.3f %-5s %16.3f\n' "" "$segs" "$m" "($(spread3 $t))" "$(awk "BEGIN{print $m / $segs * 10000}")"
done
echo
# Lights: Figure 4's K lights against one per segment, lighting a white
# plane 200 units wide seen from above (tests/lights.pov), 160x160; the
# runs alternate so drift hits both sides alike.
printf '%-28s %12s %14s %16s\n' "lights on a plane (trace)" lights "seconds" "vs per segment"
{ sed '$d' scenes/light.zap; printf 'lights = 0,\n)\n'; } >"$B/each.zap"
mkdir -p "$B/each" "$B/k"
build/zap bolt "$B/each.zap" -o "$B/each/bolt.inc"
build/zap bolt scenes/light.zap -o "$B/k/bolt.inc"
te="" tk=""
for i in 1 2 3; do
	for d in each k; do
		povray +Itests/lights.pov +O"$B/$d/plane.exr" +FE +W160 +H160 +Q9 -A -J -D +WT2 +L"$B/$d" +Ltemplates \
			Declare=View_S=200 >"$B/$d/pov.log" 2>&1
		v=$(sed -n 's/.*Trace Time:.*(\([0-9.]*\) seconds).*/\1/p' "$B/$d/pov.log")
		if [ $d = each ]; then te="$te $v"; else tk="$tk $v"; fi
	done
done
oiiotool --dumpdata "$B/each/plane.exr" >"$B/each/plane.txt"
oiiotool --dumpdata "$B/k/plane.exr" >"$B/k/plane.txt"
me=$(median3 $te) mk=$(median3 $tk)
printf '%-28s %12s %8.3f %-5s\n' "" "$(sed -n 's/^#declare Zap_Light_Count = \(.*\);/\1/p' "$B/each/bolt.inc")" "$me" "($(spread3 $te))"
printf '%-28s %12s %8.3f %-5s %15.1fx\n' "" "$(sed -n 's/^#declare Zap_Light_Count = \(.*\);/\1/p' "$B/k/bolt.inc")" "$mk" "($(spread3 $tk))" "$(awk "BEGIN{print $me / $mk}")"
echo "  image difference: $(build/imgcmp mean "$B/each/plane.txt" "$B/k/plane.txt" 1)"
