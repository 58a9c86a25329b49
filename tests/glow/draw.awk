# The randomized comparison of glowing objects (tests/glow/verify.sh).
# Case K is drawn from mawk's srand(K) alone:
#   mawk -v cs=K -v what=model -f draw.awk     a model (.soft)
#   mawk -v cs=K -v what=KIND -f draw.awk      a camera of KIND: one line
#       of zap render's options, then one of POV-Ray's Declare=s for
#       Zap_Glow_Camera (and Zap_Glow_Direction)
# The model: 1 to 5 primitives (spheres, ellipsoids, cylinders) within 2
# of the origin, reach 0.4 to 3, strength 0.5 to 1.5, or -0.2 to -0.8 for
# one in four after the first; k 0.2 to 0.8. The cameras: perspective and
# orthographic from a random direction outside every primitive's reach,
# and inside (perspective, from within the glow).
function u(lo, hi) { return lo + (hi - lo) * rand() }
function num(x) { return sprintf("%.6g", x) }
function vec3(x, y, z) { return num(x) "," num(y) "," num(z) }
BEGIN {
	srand(cs)
	n = 1 + int(rand() * 5)
	k = u(0.2, 0.8)
	model = sprintf("-- glow case %d\nMODEL(\n  threshold = %s,\n  glow_colour = COLOUR{%s},\n", cs, num(k),
		vec3(u(0.2, 1), u(0.2, 1), u(0.2, 1)))
	for (i = 0; i < n; i++) {
		s = (i > 0 && rand() < 0.25) ? -u(0.2, 0.8) : u(0.5, 1.5)
		kind = int(rand() * 3)
		cx[i] = u(-2, 2); cy[i] = u(-2, 2); cz[i] = u(-2, 2)
		if (kind == 0)
			model = model sprintf("  SPHERE(centre = POINT{%s}, radius = %s, strength = %s),\n",
				vec3(cx[i], cy[i], cz[i]), num(u(0.4, 3)), num(s))
		else if (kind == 1)
			model = model sprintf("  ELLIPSOID(centre = POINT{%s}, radii = VECTOR{%s}, rotate = VECTOR{%s}, strength = %s),\n",
				vec3(cx[i], cy[i], cz[i]), vec3(u(0.4, 3), u(0.4, 3), u(0.4, 3)),
				vec3(u(0, 360), u(0, 360), u(0, 360)), num(s))
		else
			model = model sprintf("  CYLINDER(start = POINT{%s}, end = POINT{%s}, radius = %s, strength = %s),\n",
				vec3(cx[i], cy[i], cz[i]), vec3(u(-2, 2), u(-2, 2), u(-2, 2)), num(u(0.3, 1.5)), num(s))
	}
	model = model ")"
	if (what == "model") {
		print model
		exit
	}
	# the camera's own draws, after the model's
	srand(cs * 1000 + length(what))
	th = u(0, 2 * 3.14159265); ph = u(-1.2, 1.2)
	dx = cos(ph) * sin(th); dy = sin(ph); dz = -cos(ph) * cos(th)
	if (what == "inside") {
		# near a primitive's centre, looking at the origin
		i = int(rand() * n)
		ex = cx[i] + u(-0.3, 0.3); ey = cy[i] + u(-0.3, 0.3); ez = cz[i] + u(-0.3, 0.3)
		printf "--location %s --look-at 0,0,0.001 --angle %s\n", vec3(ex, ey, ez), num(u(50, 90))
		printf "Declare=Ex=%s Declare=Ey=%s Declare=Ez=%s\n", num(ex), num(ey), num(ez)
		exit
	}
	d = u(9, 20)
	ex = d * dx; ey = d * dy; ez = d * dz
	if (what == "perspective") {
		printf "--location %s --look-at %s --angle %s\n", vec3(ex, ey, ez), vec3(u(-1, 1), u(-1, 1), u(-1, 1)), num(u(30, 50))
		printf "Declare=Ex=%s Declare=Ey=%s Declare=Ez=%s\n", num(ex), num(ey), num(ez)
	} else {
		printf "--orthographic --location %s --look-at 0,0,0 --right 10,0,0 --up 0,7.5,0\n", vec3(ex, ey, ez)
		printf "Declare=Ex=%s Declare=Ey=%s Declare=Ez=%s Declare=Dx=%s Declare=Dy=%s Declare=Dz=%s\n",
			num(ex), num(ey), num(ez), num(-dx), num(-dy), num(-dz)
	}
}
