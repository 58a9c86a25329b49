/* Conductors and obstacles: their spec syntax and exact geometry; see
 * solid.h. */
#include <math.h>
#include <string.h>

#include "lex.h"
#include "solid.h"

static const Field base_f = {"the shape's point", T_POINT, 0, -INF, INF, 0, "", NULL};

/* one number of a shape, above 0 */
static int
size_of(Lexer *lx, const char *name, double *out)
{
	Field f = {name, T_REAL, 0, 0, INF, LO_OPEN, "", NULL};
	Value v;

	return lex_value(lx, &f, &v) < 0 || lex_store(lx, &f, &v, out) < 0 ? -1 : 0;
}

static int
point_of(Lexer *lx, Vec *out)
{
	double xyz[3];
	Value v;

	if (lex_value(lx, &base_f, &v) < 0 || lex_store(lx, &base_f, &v, xyz) < 0)
		return -1;
	*out = vec(xyz[0], xyz[1], xyz[2]);
	return 0;
}

int
solid_parse(Lexer *lx, Solid *s, int conductor)
{
	Token at = lx->tok;
	Vec p, q;
	double a, b;

	memset(s, 0, sizeof *s);
	s->conductor = conductor;
	s->line = at.line, s->col = at.col;
	s->ax[0] = vec(1, 0, 0), s->ax[1] = vec(0, 1, 0), s->ax[2] = vec(0, 0, 1);
	if (lex_is_word(&at, "MAST"))
		s->kind = SOLID_MAST;
	else if (lex_is_word(&at, "SPHERE"))
		s->kind = SOLID_SPHERE;
	else if (lex_is_word(&at, "BOX"))
		s->kind = SOLID_BOX;
	else {
		lex_error(lx, at.line, at.col, "expected MAST{POINT{x, y, z}, height, radius}, SPHERE{POINT{x, y, z}, radius} "
		          "or BOX{POINT{x, y, z}, POINT{x, y, z}} for %s, found %s", conductor ? "conductor" : "obstacle",
		          lex_found(&at));
		return -1;
	}
	lex_next(lx);
	if (lex_expect_punct(lx, '{', "'{'") < 0 || point_of(lx, &p) < 0 || lex_expect_punct(lx, ',', "','") < 0)
		return -1;
	switch (s->kind) {
	case SOLID_MAST:
		if (size_of(lx, "a mast's height", &a) < 0 || lex_expect_punct(lx, ',', "','") < 0 ||
		    size_of(lx, "a mast's radius", &b) < 0)
			return -1;
		s->c = p, s->h = vec(b, a, b);
		break;
	case SOLID_SPHERE:
		if (size_of(lx, "a sphere's radius", &a) < 0)
			return -1;
		s->c = p, s->h = vec(a, a, a);
		break;
	default:
		if (point_of(lx, &q) < 0)
			return -1;
		s->c = vec_scale(vec_add(p, q), 0.5);
		s->h = vec(fabs(q.x - p.x) / 2, fabs(q.y - p.y) / 2, fabs(q.z - p.z) / 2);
		if (!(s->h.x > 0 && s->h.y > 0 && s->h.z > 0)) {
			lex_error(lx, at.line, at.col, "expected a BOX's corners apart in x, y and z, found a flat box");
			return -1;
		}
	}
	return lex_expect_punct(lx, '}', "'}'");
}

/* p in the shape's own frame: a box's centre and axes; a mast's base
 * centre, y up */
static Vec
local(const Solid *s, Vec p)
{
	Vec d = vec_sub(p, s->c);

	return vec(vec_dot(d, s->ax[0]), vec_dot(d, s->ax[1]), vec_dot(d, s->ax[2]));
}

static Vec
world(const Solid *s, Vec q)
{
	return vec_add(s->c, vec_add(vec_scale(s->ax[0], q.x), vec_add(vec_scale(s->ax[1], q.y), vec_scale(s->ax[2], q.z))));
}

double
solid_dist(const Solid *s, Vec p)
{
	Vec q = local(s, p);
	double r, dr, dy;

	switch (s->kind) {
	case SOLID_SPHERE:
		return vec_len(q) - s->h.x;
	case SOLID_MAST:
		r = hypot(q.x, q.z);
		dr = r - s->h.x;
		dy = fmax(-q.y, q.y - s->h.y);
		return hypot(fmax(dr, 0), fmax(dy, 0)) + fmin(fmax(dr, dy), 0);
	default: {
		Vec d = vec(fabs(q.x) - s->h.x, fabs(q.y) - s->h.y, fabs(q.z) - s->h.z);
		return vec_len(vec_max(d, vec(0, 0, 0))) + fmin(fmax(d.x, fmax(d.y, d.z)), 0);
	}
	}
}

Vec
solid_nearest(const Solid *s, Vec p)
{
	Vec q = local(s, p);
	double r;

	if (solid_dist(s, p) <= 0)
		return p;
	switch (s->kind) {
	case SOLID_SPHERE:
		return world(s, vec_scale(q, s->h.x / vec_len(q)));
	case SOLID_MAST:
		r = hypot(q.x, q.z);
		if (r > s->h.x)
			q.x *= s->h.x / r, q.z *= s->h.x / r;
		q.y = fmin(fmax(q.y, 0), s->h.y);
		return world(s, q);
	default:
		q = vec_min(vec_max(q, vec_scale(s->h, -1)), s->h);
		return world(s, q);
	}
}

/* [t0, t1] narrowed to where lo <= o + t d <= hi; 0 if empty */
static int
slab(double o, double d, double lo, double hi, double *t0, double *t1)
{
	double u, v;

	if (d == 0)
		return o >= lo && o <= hi;
	u = (lo - o) / d, v = (hi - o) / d;
	if (u > v) {
		double w = u;
		u = v, v = w;
	}
	*t0 = fmax(*t0, u), *t1 = fmin(*t1, v);
	return *t0 <= *t1;
}

int
solid_hits(const Solid *s, Vec a, Vec b)
{
	Vec o = local(s, a), d = vec_sub(local(s, b), o);
	double t0 = 0, t1 = 1, A, B, C, disc;

	switch (s->kind) {
	case SOLID_SPHERE:
		return vec_seg_dist2(s->c, a, b) <= s->h.x * s->h.x;
	case SOLID_BOX:
		return slab(o.x, d.x, -s->h.x, s->h.x, &t0, &t1) && slab(o.y, d.y, -s->h.y, s->h.y, &t0, &t1) &&
		       slab(o.z, d.z, -s->h.z, s->h.z, &t0, &t1);
	default:
		/* within the mast's heights, then within its radius: the
		 * squared radius along the segment is a parabola in t */
		if (!slab(o.y, d.y, 0, s->h.y, &t0, &t1))
			return 0;
		A = d.x * d.x + d.z * d.z, B = 2 * (o.x * d.x + o.z * d.z), C = o.x * o.x + o.z * o.z - s->h.x * s->h.x;
		if (A == 0)
			return C <= 0;
		disc = B * B - 4 * A * C;
		if (disc < 0)
			return 0;
		disc = sqrt(disc);
		return (-B - disc) / (2 * A) <= t1 && (-B + disc) / (2 * A) >= t0;
	}
}

double
solid_striking_distance(double peak_current, double metres_per_unit)
{
	return 10 * pow(peak_current, 0.65) / metres_per_unit;
}
