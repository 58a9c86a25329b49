# The line-light known answer (tests/run.sh): reads `oiiotool --dumpdata`
# of tests/lights.pov (red channel) and prints, per pixel, the plane's
# illuminance from the line A-B (ax..bz) with zap's light per unit length,
# 1 / (2 sqrt(2) ln(1 + sqrt(2)) fd), integrated along the line with
# POV-Ray's attenuation 2 / (1 + (d / fd)^2) times the cosine on the plane
# y = py; the view is given as for tests/lights.pov (x0, z0, s, w). Ends
# with the worst relative difference.
#
# illum(x, z): the integral by the midpoint rule in 20000 steps
function illum(x, z,   k, t, px, py2, pz, dx, dy, dz, d2, e) {
	e = 0
	for (k = 0; k < 20000; k++) {
		t = (k + 0.5) / 20000
		dx = ax + t * (bx - ax) - x; dy = ay + t * (by - ay) - py; dz = az + t * (bz - az) - z
		d2 = dx * dx + dy * dy + dz * dz
		e += 2 / (1 + d2 / (fd * fd)) * dy / sqrt(d2)
	}
	return e * lam * len / 20000
}
BEGIN {
	len = sqrt((bx - ax) ^ 2 + (by - ay) ^ 2 + (bz - az) ^ 2)
	lam = 1 / (2 * sqrt(2) * log(1 + sqrt(2)) * fd)
}
/Pixel/ {
	split($2, c, /[(,)]/); split($3, c2, /[,)]/)
	i = c[2] + 0; j = c2[1] + 0
	x = x0 + (i + 0.5) * s / w; z = z0 - (j + 0.5) * s / w
	v = $4 + 0; e = illum(x, z); r = v / e - 1
	if (r < 0) r = -r
	if (r > worst) worst = r
	printf "at (%g, %g) povray %.5f, integral %.5f\n", x, z, v, e
}
END { printf "worst %.4f\n", worst }
