# The randomized shading comparison's cases (tests/verify.sh). Case K is
# drawn from mawk's srand(K) alone (Debian's awk; another awk's rand()
# draws other cases):
#   mawk -v cs=K -v what=spec -f draw.awk             a spec
#   mawk -v cs=K -v what=KIND -f draw.awk BOLT.inc    zap render's camera
#                                                     options of KIND
# The spec: w 0.1 to 0.5 (blue 1 to 2 times red and green's), segments
# 0.05 w to 20 w long (log-uniform), n 1.5 to 20 (red and green share
# theirs), W 2 w to 15 w, twist mean 0 to 0.3 and sd 0 to 0.15, branching
# in 3 cases of 5, flat in 2 of 5, the glow of the channel (glow_sum =
# channel) in 1 of 2; 20 to 60 main segments from y = H to 0.
# A camera frames a 64 x 64 window whose pixels are at most 2w/3, so the
# channel is 3 pixels wide or more where it is looked at: side (side on,
# orthographic), oblique (orthographic, 20 to 70 degrees of elevation),
# perspective (oblique), up (from ground zero up the main channel) and
# inside (perspective, from within the glow, across the channel). Two
# more see the bolt through pixels w/4 to 2w wide at the point looked
# at, its channel prefiltered to them (zap bolt with the camera's
# options): coarse (orthographic, oblique) and distant (perspective,
# oblique).
function logu(lo, hi) { return lo * exp(rand() * log(hi / lo)) }
function num(x) { return sprintf("%.6g", x) }
function vec3(x, y, z) { return num(x) "," num(y) "," num(z) }
BEGIN {
	srand(cs)
	w = 0.1 * exp(rand() * log(5)); wb = w * (1 + rand())
	L = w * logu(0.05, 20); Lhi = L * (1 + 0.5 * rand())
	n = logu(1.5, 20); nb = logu(1.5, 20)
	W = w * (2 + 13 * rand())
	K = 20 + int(rand() * 41)
	H = K * (L + Lhi) / 2
	branch = rand() < 0.6 ? 0.01 + 0.06 * rand() : 0
	flat = rand() < 0.4
	twist = 0.3 * rand(); sd = 0.15 * rand()
	m1 = 0.3 + 0.7 * rand(); m2 = 0.3 + 0.7 * rand(); m3 = 0.3 + 0.7 * rand()
	g1 = 0.02 + 0.2 * rand(); g2 = 0.02 + 0.2 * rand(); g3 = 0.02 + 0.2 * rand()
	once = rand() < 0.5
	# the camera's own draws, after the spec's
	srand(cs * 1000 + length(what))
	p = 2 * w / 3 * (0.5 + 0.5 * rand())
	if (what == "spec") {
		printf "-- verify case %d: L/w %.3g, n %.3g and %.3g, W/w %.3g, %s, branch %.3g\n", cs, L / w, n, nb, W / w, flat ? "flat" : "3-D", branch
		printf "LIGHTNING(\n  POINT{0, %s, 0}, %d, 0,\n", num(H), cs
		printf "  VECTOR{%s}, VECTOR{%s}, VECTOR{%s},\n", vec3(w, w, wb), vec3(m1, m2, m3), vec3(n, n, nb)
		printf "  COLOUR{%s}, %s,\n", vec3(g1, g2, g3), num(W)
		printf "  NORMAL{%s, %s}, UNIFORM{%s, %s}, DISC_UNIFORM{3, 10},\n", num(twist), num(sd), num(L), num(Lhi)
		printf "  UNIFORM{0.2, 0.7}, UNIFORM{0.45, 0.6}, %s,\n  max_depth = 2, flat = %d,\n", num(branch), flat
		printf "  glow_sum = %s,\n)\n", once ? "channel" : "segments"
		exit
	}
}
/^#declare Zap_End = / { in_end = 1; next }
/^#declare Zap_Level = / { in_level = 1; next }
/^}/ { in_end = in_level = 0 }
in_end { gsub(/[<>,]/, " "); split($0, v, " "); ex[ne] = v[1]; ey[ne] = v[2]; ez[ne] = v[3]; ne++ }
in_level { sub(/,/, ""); lv[nl++] = $1 + 0 }
END {
	if (what == "spec")
		exit
	for (i = 0; i < ne; i++)
		if (lv[i] == 0)
			main[nm++] = i
	# fog: one of the five views in black fog 10 W to 316 W deep
	fog = 0
	if (what == "fog") {
		what = substr("side       oblique    perspectiveup         inside     ", 11 * int(rand() * 5) + 1, 11)
		sub(/ +$/, "", what)
		fog = W * 10 ^ (1 + 1.5 * rand())
	}
	k = main[int(rand() * nm)]
	px = ex[k]; py = ey[k]; pz = ez[k]
	last = main[nm - 1]
	e = (20 + 50 * rand()) * 3.14159265 / 180 * (rand() < 0.5 ? 1 : -1)
	a = rand() * 2 * 3.14159265
	dx = cos(e) * sin(a); dy = sin(e); dz = cos(e) * cos(a)
	D = H + 10 * W
	# an orthographic camera's distance changes nothing but the fog's
	# dimming: in fog it stands 2 fog distances off, within the cuts'
	# reach (zap.inc, 4 fog distances), not 20 (a picture below a half
	# float's range, case 16073)
	if (fog > 0 && D > 2 * fog)
		D = 2 * fog
	s = 64 * p
	if (what == "coarse" || what == "distant") {
		p = w * logu(0.25, 2)
		s = 64 * p
		D = what == "coarse" ? H + 10 * W : (20 + 80 * rand()) * W
		loc = vec3(px - D * dx, py - D * dy, pz - D * dz)
		if (what == "coarse")
			out = sprintf("--orthographic --location %s --look-at %s --right %s,0,0 --up 0,%s,0", loc, vec3(px, py, pz), num(s), num(s))
		else
			out = sprintf("--location %s --look-at %s --angle %s --right 1,0,0 --up 0,1,0", loc, vec3(px, py, pz), num(2 * atan2(s / 2, D) * 180 / 3.14159265))
	} else if (what == "side")
		out = sprintf("--orthographic --location %s --look-at %s --right %s,0,0 --up 0,%s,0", vec3(px, py, pz - D), vec3(px, py, pz), num(s), num(s))
	else if (what == "oblique")
		out = sprintf("--orthographic --location %s --look-at %s --right %s,0,0 --up 0,%s,0", vec3(px - D * dx, py - D * dy, pz - D * dz), vec3(px, py, pz), num(s), num(s))
	else if (what == "perspective") {
		D = (3 + 10 * rand()) * W
		out = sprintf("--location %s --look-at %s --angle %s --right 1,0,0 --up 0,1,0", vec3(px - D * dx, py - D * dy, pz - D * dz), vec3(px, py, pz), num(2 * atan2(s / 2, D) * 180 / 3.14159265))
	} else if (what == "up")
		out = sprintf("--location %s --look-at %s --angle %s --right 1,0,0 --up 0,1,0", vec3(ex[last] + w * rand(), 0.01 * w, ez[last] + w * rand()), vec3(0, H, 0), num(30 + 30 * rand()))
	else if (what == "inside") {
		r = W * (0.3 + 0.7 * rand()) + 2 * w
		out = sprintf("--location %s --look-at %s --angle 60 --right 1,0,0 --up 0,1,0", vec3(px + r * cos(a), py, pz + r * sin(a)), vec3(px, py - W * rand(), pz))
	}
	print out (fog > 0 ? " --fog " num(fog) : "")
}
