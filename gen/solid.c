/* Conductors and obstacles: their spec syntax and exact geometry; see
 * solid.h. */
#define _POSIX_C_SOURCE 200809L  /* fileno */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>

#include "lex.h"
#include "model.h"
#include "msg.h"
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

/* A model's primitive whose strength c is above the threshold k, as the
 * solid its field alone bounds: c F = k at sqrt(1 - sqrt(k / c)) of its
 * reach. Where primitives blend, the model's surface stands outside these;
 * a weaker or negative primitive adds none. 0 if it adds none. */
static int
prim_solid(const Prim *p, double k, Solid *s)
{
	double f;
	int i;

	if (!(p->strength > k))
		return 0;
	f = sqrt(1 - sqrt(k / p->strength));
	switch (p->kind) {
	case PRIM_SPHERE:
		s->kind = SOLID_SPHERE, s->c = p->centre, s->h = vec_scale(vec(1, 1, 1), f * p->radius);
		break;
	case PRIM_CYLINDER:
		s->kind = SOLID_CAPSULE, s->c = p->start, s->ax[0] = vec_unit(vec_sub(p->end, p->start));
		s->h = vec(f * p->radius, vec_len(vec_sub(p->end, p->start)), 0);
		break;
	default:
		/* row i of the model's matrix is radius i times axis i */
		s->kind = SOLID_ELLIPSOID, s->c = p->centre;
		s->h = vec_scale(p->radii, f);
		for (i = 0; i < 3; i++)
			s->ax[i] = vec_unit(vec(p->m[i][0], p->m[i][1], p->m[i][2]));
	}
	return 1;
}

/* MODEL{"file.soft"}, the lexer past MODEL: its primitives' solids. */
static int
model_solids(Lexer *lx, Solid *s, int room, Token at)
{
	static const Field name_f = {"MODEL", T_STRING, 0, 0, 0, 0, "", NULL};
	char name[LEX_STRING_MAX], path[2 * LEX_STRING_MAX];
	Token file;
	Solid base = *s, t;
	struct stat st;
	Value v;
	Model m;
	FILE *f;
	int i, n = 0, regular;

	if (lex_expect_punct(lx, '{', "'{'") < 0)
		return -1;
	file = lx->tok;
	if (lex_value(lx, &name_f, &v) < 0 || lex_store(lx, &name_f, &v, name) < 0)
		return -1;
	if (path_beside(path, sizeof path, lx->file, name) >= (int)sizeof path) {
		lex_error(lx, file.line, file.col, "expected a .soft model's path of fewer than %d bytes beside the spec, "
		          "found a longer one", (int)sizeof path);
		return -1;
	}
	if (!(f = fopen(path, "rb"))) {
		lex_error(lx, file.line, file.col, "expected a readable .soft model, found '%s', which cannot be "
		          "opened: %s", path, strerror(errno));
		return -1;
	}
	regular = fstat(fileno(f), &st) == 0 && S_ISREG(st.st_mode);
	fclose(f);
	if (!regular) {
		lex_error(lx, file.line, file.col, "expected a readable .soft model, found '%s', which is not a "
		          "regular file", path);
		return -1;
	}
	if (model_load(&m, path) != 0)
		return -1;
	for (i = 0; i < m.n; i++) {
		t = base;
		t.more = n > 0;
		if (!prim_solid(&m.prim[i], m.threshold, &t))
			continue;
		if (n == room) {
			lex_error(lx, at.line, at.col, "expected at most %d conductors and obstacles (a model's "
			          "primitives count one each), found more", SOLID_MAX);
			model_free(&m);
			return -1;
		}
		s[n++] = t;
	}
	model_free(&m);
	if (n == 0) {
		lex_error(lx, file.line, file.col, "expected a model with a primitive of strength above its threshold "
		          "(its surface), found none in '%s'", path);
		return -1;
	}
	return lex_expect_punct(lx, '}', "'}'") < 0 ? -1 : n;
}

int
solid_parse(Lexer *lx, Solid *s, int room, int conductor)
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
	else if (lex_is_word(&at, "MODEL")) {
		lex_next(lx);
		return model_solids(lx, s, room, at);
	} else {
		lex_error(lx, at.line, at.col, "expected MAST{POINT{x, y, z}, height, radius}, SPHERE{POINT{x, y, z}, radius}, "
		          "BOX{POINT{x, y, z}, POINT{x, y, z}} or MODEL{\"file.soft\"} for %s, found %s",
		          conductor ? "conductor" : "obstacle", lex_found(&at));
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
	return lex_expect_punct(lx, '}', "'}'") < 0 ? -1 : 1;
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

/* A capsule's axis point nearest p. */
static Vec
axis_nearest(const Solid *s, Vec p)
{
	double t = fmin(fmax(vec_dot(vec_sub(p, s->c), s->ax[0]), 0), s->h.y);

	return vec_add(s->c, vec_scale(s->ax[0], t));
}

/* The point nearest y (local, outside) on the ellipsoid of semi-axes e:
 * x_i = e_i^2 y_i / (t + e_i^2) for the t > 0 that puts x on it, where
 * sum (e_i y_i / (t + e_i^2))^2 falls through 1; bisected, as it falls
 * monotonically from above 1 at t = 0 to at most 1 at |y| max e_i. */
static Vec
ellipsoid_foot(Vec e, Vec y)
{
	double E[3] = {e.x, e.y, e.z}, Y[3] = {fabs(y.x), fabs(y.y), fabs(y.z)}, S[3] = {y.x, y.y, y.z}, x[3];
	double lo = 0, hi = vec_len(y) * fmax(e.x, fmax(e.y, e.z)), t = hi, g;
	int it, i;

	for (it = 0; it < 160; it++) {
		t = (lo + hi) / 2;
		for (g = 0, i = 0; i < 3; i++)
			g += (E[i] * Y[i] / (t + E[i] * E[i])) * (E[i] * Y[i] / (t + E[i] * E[i]));
		if (g > 1)
			lo = t;
		else
			hi = t;
	}
	for (i = 0; i < 3; i++)
		x[i] = copysign(E[i] * E[i] * Y[i] / (hi + E[i] * E[i]), S[i]);
	return vec(x[0], x[1], x[2]);
}

static double
ellipsoid_dist(const Solid *s, Vec q)
{
	Vec u = vec(q.x / s->h.x, q.y / s->h.y, q.z / s->h.z);

	if (vec_dot(u, u) <= 1)
		return (vec_len(u) - 1) * fmin(s->h.x, fmin(s->h.y, s->h.z));
	return vec_len(vec_sub(q, ellipsoid_foot(s->h, q)));
}

double
solid_size(const Solid *s)
{
	return vec_len(s->h);
}

double
solid_dist(const Solid *s, Vec p)
{
	Vec q = local(s, p);
	double r, dr, dy;

	switch (s->kind) {
	case SOLID_SPHERE:
		return vec_len(q) - s->h.x;
	case SOLID_CAPSULE:
		return vec_len(vec_sub(p, axis_nearest(s, p))) - s->h.x;
	case SOLID_ELLIPSOID:
		return ellipsoid_dist(s, q);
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
	case SOLID_CAPSULE: {
		Vec o = axis_nearest(s, p);
		return vec_add(o, vec_scale(vec_unit(vec_sub(p, o)), s->h.x));
	}
	case SOLID_ELLIPSOID:
		return world(s, ellipsoid_foot(s->h, q));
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

static double
clamp01(double t)
{
	return fmin(fmax(t, 0), 1);
}

/* The squared distance between segments p1-q1 and p2-q2 (Ericson,
 * Real-Time Collision Detection, 5.1.9). */
static double
seg_seg_dist2(Vec p1, Vec q1, Vec p2, Vec q2)
{
	Vec d1 = vec_sub(q1, p1), d2 = vec_sub(q2, p2), r = vec_sub(p1, p2), w;
	double a = vec_dot(d1, d1), e = vec_dot(d2, d2), f = vec_dot(d2, r), c, b, den, u = 0, t = 0;

	if (a == 0 && e == 0)
		return vec_dot(r, r);
	if (a == 0) {
		t = clamp01(f / e);
	} else {
		c = vec_dot(d1, r);
		if (e == 0) {
			u = clamp01(-c / a);
		} else {
			b = vec_dot(d1, d2), den = a * e - b * b;
			u = den != 0 ? clamp01((b * f - c * e) / den) : 0;
			t = (b * u + f) / e;
			if (t < 0)
				t = 0, u = clamp01(-c / a);
			else if (t > 1)
				t = 1, u = clamp01((b - c) / a);
		}
	}
	w = vec_sub(vec_add(p1, vec_scale(d1, u)), vec_add(p2, vec_scale(d2, t)));
	return vec_dot(w, w);
}

int
solid_hits(const Solid *s, Vec a, Vec b)
{
	Vec o = local(s, a), d = vec_sub(local(s, b), o);
	double t0 = 0, t1 = 1, A, B, C, disc;

	switch (s->kind) {
	case SOLID_SPHERE:
		return vec_seg_dist2(s->c, a, b) <= s->h.x * s->h.x;
	case SOLID_CAPSULE:
		return seg_seg_dist2(a, b, s->c, vec_add(s->c, vec_scale(s->ax[0], s->h.y))) <= s->h.x * s->h.x;
	case SOLID_ELLIPSOID: {
		/* in the frame where it is the unit ball */
		Vec e = vec(1 / s->h.x, 1 / s->h.y, 1 / s->h.z);
		Vec u = vec(o.x * e.x, o.y * e.y, o.z * e.z), v = vec(d.x * e.x, d.y * e.y, d.z * e.z);
		return vec_seg_dist2(vec(0, 0, 0), u, vec_add(u, v)) <= 1;
	}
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
