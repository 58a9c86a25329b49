/*
** Where lightning strikes (README, "Strike points"): the spec's
** conductors, which a leader within the striking distance is drawn to,
** and obstacles, which every channel goes round. Convex shapes: a
** vertical mast, a sphere and a box, and a .soft model's primitives as a
** sphere, a capsule or an ellipsoid each.
*/
#ifndef ZAP_SOLID_H
#define ZAP_SOLID_H

#include "lex.h"
#include "vec.h"

enum { SOLID_MAST, SOLID_SPHERE, SOLID_BOX, SOLID_CAPSULE, SOLID_ELLIPSOID };
#define SOLID_MAX 256   /* conductors and obstacles in one spec */

typedef struct {
	int kind;          /* SOLID_MAST ... SOLID_ELLIPSOID */
	int conductor;     /* 1: it can be struck; 0: an obstacle */
	int more;          /* 1: a model's primitive after its first, the same item */
	Vec c;             /* a mast's base centre; a capsule's start; else the centre */
	Vec ax[3];         /* a box's or ellipsoid's axes, a capsule's ax[0] (unit) */
	Vec h;             /* half sides; semi-axes; a mast's radius, height, radius;
	                      a capsule's radius, length; a sphere's radius */
	int line, col;     /* where the spec gives it */
} Solid;

/* After "conductor =" or "obstacle =": MAST{POINT{x, y, z}, height,
 * radius}, SPHERE{POINT{x, y, z}, radius}, BOX{POINT{x, y, z}, POINT{x,
 * y, z}} (two opposite corners) or MODEL{"file.soft"} (beside the spec),
 * into at most room solids. Returns how many, or -1 after the error. */
int solid_parse(Lexer *lx, Solid *s, int room, int conductor);
/* The distance from p to the shape; below 0 inside (an ellipsoid's is
 * then only a bound). */
double solid_dist(const Solid *s, Vec p);
/* A length of the shape's size, and the fraction of it within which a
 * point is on its surface (a target there is the shape's). */
double solid_size(const Solid *s);
#define SOLID_ON 1e-9
/* The shape's point nearest p (p itself inside). */
Vec solid_nearest(const Solid *s, Vec p);
/* Whether segment a-b meets the shape (touching counts). */
int solid_hits(const Solid *s, Vec a, Vec b);
/* The striking distance, 10 I^0.65 metres for a peak current of I kA
 * (the electrogeometric model, IEC 62305), in scene units. */
double solid_striking_distance(double peak_current, double metres_per_unit);

#endif
