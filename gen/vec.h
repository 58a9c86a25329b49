/*
** 3-vectors of doubles, the little arithmetic the particle system needs.
*/
#ifndef ZAP_VEC_H
#define ZAP_VEC_H

#include <math.h>

#define PI 3.14159265358979323846

typedef struct {
	double x, y, z;
} Vec;

static inline Vec vec(double x, double y, double z) { Vec v = {x, y, z}; return v; }
static inline Vec vec_add(Vec a, Vec b) { return vec(a.x + b.x, a.y + b.y, a.z + b.z); }
static inline Vec vec_sub(Vec a, Vec b) { return vec(a.x - b.x, a.y - b.y, a.z - b.z); }
static inline Vec vec_scale(Vec a, double s) { return vec(a.x * s, a.y * s, a.z * s); }
static inline int vec_eq(Vec a, Vec b) { return a.x == b.x && a.y == b.y && a.z == b.z; }
static inline double vec_dot(Vec a, Vec b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
static inline double vec_len(Vec a) { return sqrt(vec_dot(a, a)); }
/* component c: 0 x, 1 y, 2 z */
static inline double vec_comp(Vec v, int c) { return c == 0 ? v.x : c == 1 ? v.y : v.z; }
static inline Vec vec_unit(Vec a) { return vec_scale(a, 1.0 / vec_len(a)); }
static inline Vec vec_min(Vec a, Vec b) { return vec(fmin(a.x, b.x), fmin(a.y, b.y), fmin(a.z, b.z)); }
static inline Vec vec_max(Vec a, Vec b) { return vec(fmax(a.x, b.x), fmax(a.y, b.y), fmax(a.z, b.z)); }
static inline Vec
vec_cross(Vec a, Vec b)
{
	return vec(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x);
}

/* Angle between two unit vectors, robust near 0 and pi. */
/* The squared distance from p to segment a-b (to a where a is b). */
static inline double
vec_seg_dist2(Vec p, Vec a, Vec b)
{
	Vec e = vec_sub(b, a), r = vec_sub(p, a);
	double l2 = vec_dot(e, e), u = l2 > 0 ? vec_dot(r, e) / l2 : 0;

	u = u < 0 ? 0 : u > 1 ? 1 : u;
	r = vec_sub(r, vec_scale(e, u));
	return vec_dot(r, r);
}
static inline double
vec_angle(Vec a, Vec b)
{
	return atan2(vec_len(vec_cross(a, b)), vec_dot(a, b));
}

/* An affine map p -> x p.x + y p.y + z p.z + o (a POV-Ray transform). */
typedef struct {
	Vec x, y, z, o;
} Affine;

static inline Vec
affine_apply(const Affine *a, Vec p)
{
	return vec_add(vec_add(vec_add(vec_scale(a->x, p.x), vec_scale(a->y, p.y)), vec_scale(a->z, p.z)), a->o);
}

/* first, then then */
static inline Affine
affine_then(const Affine *first, const Affine *then)
{
	Affine r;
	Vec o = {0, 0, 0};
	Affine lin = *then;

	lin.o = o;
	r.x = affine_apply(&lin, first->x);
	r.y = affine_apply(&lin, first->y);
	r.z = affine_apply(&lin, first->z);
	r.o = affine_apply(then, first->o);
	return r;
}

static inline int
affine_invert(const Affine *a, Affine *inv)
{
	Vec cx = vec_cross(a->y, a->z), cy = vec_cross(a->z, a->x), cz = vec_cross(a->x, a->y);
	double det = vec_dot(a->x, cx);
	Affine r;

	if (!(fabs(det) > 1e-300))
		return -1;
	/* the inverse's rows are the cross products over det */
	r.x = vec(cx.x / det, cy.x / det, cz.x / det);
	r.y = vec(cx.y / det, cy.y / det, cz.y / det);
	r.z = vec(cx.z / det, cy.z / det, cz.z / det);
	r.o = vec(0, 0, 0);
	r.o = vec_scale(affine_apply(&r, a->o), -1);
	*inv = r;
	return 0;
}

#endif
