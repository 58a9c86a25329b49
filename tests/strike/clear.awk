# awk -f clear.awk -v solids="kind,numbers;..." BOLT.inc: the segments of
# a bolt's include (its P_Start and P_End arrays) that meet a solid,
# tested here apart from zap's own geometry: a box is "b,x0,y0,z0,x1,y1,z1"
# (its corners, x0 < x1 and so on), a sphere "s,x,y,z,r", a mast
# "m,x,y,z,height,radius", a capsule "c,x0,y0,z0,x1,y1,z1,r" (its axis's
# ends, its radius), an ellipsoid "e,x,y,z,rx,ry,rz,ax,ay,az" (its centre,
# semi-axes, and a .soft's rotate in degrees: about x, then y, then z).
# Prints the count of segments, then each that meets one; exits 1 if any
# does.
function point(s, v,   t) {
	gsub(/[<> ,]+/, " ", s); split(s, t, " ")
	v[1] = t[1] + 0; v[2] = t[2] + 0; v[3] = t[3] + 0
}
# the segment a-b (of length > 0) against box lo-hi: slabs
function hits_box(a, b, lo, hi,   k, t0, t1, d, u, v, w) {
	t0 = 0; t1 = 1
	for (k = 1; k <= 3; k++) {
		d = b[k] - a[k]
		if (d == 0) { if (a[k] < lo[k] || a[k] > hi[k]) return 0; continue }
		u = (lo[k] - a[k]) / d; v = (hi[k] - a[k]) / d
		if (u > v) { w = u; u = v; v = w }
		if (u > t0) t0 = u
		if (v < t1) t1 = v
		if (t0 > t1) return 0
	}
	return 1
}
# the squared distance from c to segment a-b, and its nearest point q
function dist2(c, a, b, q,   k, e, ee, u) {
	ee = 0; u = 0
	for (k = 1; k <= 3; k++) { e[k] = b[k] - a[k]; ee += e[k] * e[k]; u += (c[k] - a[k]) * e[k] }
	u = ee > 0 ? u / ee : 0; u = u < 0 ? 0 : u > 1 ? 1 : u
	d = 0
	for (k = 1; k <= 3; k++) { q[k] = a[k] + u * e[k]; d += (c[k] - q[k]) ^ 2 }
	return d
}
# a mast: where the segment is within its heights, the nearest approach
# of that part to its axis, in x and z
function hits_mast(a, b, m,   t0, t1, d, u, v, w, p, q, k, axa, axb, zz, c) {
	t0 = 0; t1 = 1; d = b[2] - a[2]
	if (d == 0) { if (a[2] < m[3] || a[2] > m[3] + m[5]) return 0 }
	else {
		u = (m[3] - a[2]) / d; v = (m[3] + m[5] - a[2]) / d
		if (u > v) { w = u; u = v; v = w }
		if (u > t0) t0 = u
		if (v < t1) t1 = v
		if (t0 > t1) return 0
	}
	for (k = 1; k <= 3; k += 2) { p[k] = a[k] + t0 * (b[k] - a[k]); q[k] = a[k] + t1 * (b[k] - a[k]) }
	p[2] = q[2] = 0; c[1] = m[2]; c[2] = 0; c[3] = m[4]
	return dist2(c, p, q, zz) <= m[6] * m[6]
}
# a capsule: the squared distance from the segment's point at u to the
# axis is convex in u; its least by ternary search
function hits_capsule(a, b, f,   lo, hi, k, m1, m2, p, q, c0, c1, zz, l2) {
	c0[1] = f[2]; c0[2] = f[3]; c0[3] = f[4]; c1[1] = f[5]; c1[2] = f[6]; c1[3] = f[7]
	# far from its middle: out of the ball round it
	along(c0, c1, 0.5, p); l2 = 0
	for (k = 1; k <= 3; k++) l2 += (c1[k] - c0[k]) ^ 2
	if (dist2(p, a, b, zz) > (sqrt(l2) / 2 + f[8]) ^ 2) return 0
	lo = 0; hi = 1
	for (k = 0; k < 80; k++) {
		m1 = lo + (hi - lo) / 3; m2 = hi - (hi - lo) / 3
		along(a, b, m1, p); along(a, b, m2, q)
		if (dist2(p, c0, c1, zz) < dist2(q, c0, c1, zz)) hi = m2; else lo = m1
	}
	along(a, b, lo, p)
	return dist2(p, c0, c1, zz) <= f[8] * f[8]
}
function along(a, b, u, p,   k) { for (k = 1; k <= 3; k++) p[k] = a[k] + u * (b[k] - a[k]) }
# v turned by -deg about axis k (1 x, 2 y, 3 z): undoes POV-Ray's rotate
function unturn(v, k, deg,   i, j, c, s, t) {
	i = k % 3 + 1; j = i % 3 + 1; c = cos(-deg * 3.14159265358979 / 180); s = sin(-deg * 3.14159265358979 / 180)
	t = v[i] * c - v[j] * s; v[j] = v[i] * s + v[j] * c; v[i] = t
}
# an ellipsoid: both ends into the frame where it is the unit ball
function hits_ellipsoid(a, b, f,   p, q, k, o, zz) {
	for (k = 1; k <= 3; k++) { p[k] = a[k] - f[k + 1]; q[k] = b[k] - f[k + 1] }
	for (k = 3; k >= 1; k--) { unturn(p, k, f[k + 7]); unturn(q, k, f[k + 7]) }
	for (k = 1; k <= 3; k++) { p[k] /= f[k + 4]; q[k] /= f[k + 4]; o[k] = 0 }
	return dist2(o, p, q, zz) <= 1
}
BEGIN { ns = split(solids, S, ";") }
/^#declare [A-Za-z_0-9]*_End = array/ { arr = "end"; i = 0; next }
/^#declare [A-Za-z_0-9]*_Start = array/ { arr = "start"; i = 0; next }
arr != "" && /^}/ { arr = ""; next }
arr == "end" { E[i++] = $0; next }
arr == "start" { St[i++] = $0; n = i; next }
END {
	bad = 0
	for (i = 0; i < n; i++) {
		s = St[i]
		if (s ~ /_End\[/) { k = s; sub(/.*\[/, "", k); sub(/\].*/, "", k); s = E[k + 0] }
		point(s, a); point(E[i], b)
		for (j = 1; j <= ns; j++) {
			split(S[j], f, ",")
			if (f[1] == "b") { lo[1] = f[2]; lo[2] = f[3]; lo[3] = f[4]; hi[1] = f[5]; hi[2] = f[6]; hi[3] = f[7]; h = hits_box(a, b, lo, hi) }
			else if (f[1] == "s") { c[1] = f[2]; c[2] = f[3]; c[3] = f[4]; h = dist2(c, a, b, q) <= f[5] * f[5] }
			else if (f[1] == "c") h = hits_capsule(a, b, f)
			else if (f[1] == "e") h = hits_ellipsoid(a, b, f)
			else h = hits_mast(a, b, f)
			if (h) { bad++; print "segment " i " meets solid " j }
		}
	}
	print n " segments"
	exit bad > 0
}
