/*
** Where lightning strikes (README, "Strike points"): the spec's
** conductors, which a leader within the striking distance is drawn to,
** and obstacles, which every channel goes round. Three solid shapes,
** convex each: a vertical mast, a sphere and a box.
*/
#ifndef ZAP_SOLID_H
#define ZAP_SOLID_H

#include "lex.h"
#include "vec.h"

enum { SOLID_MAST, SOLID_SPHERE, SOLID_BOX };
#define SOLID_MAX 256   /* conductors and obstacles in one spec */

typedef struct {
	int kind;          /* SOLID_MAST, SOLID_SPHERE or SOLID_BOX */
	int conductor;     /* 1: it can be struck; 0: an obstacle */
	Vec c;             /* a mast's base centre; a sphere's or box's centre */
	Vec ax[3];         /* a box's axes (unit) in zap's space */
	Vec h;             /* a box's half sides; a mast's radius, height; a sphere's radius */
	int line, col;     /* where the spec gives it */
} Solid;

/* After "conductor =" or "obstacle =": MAST{POINT{x, y, z}, height,
 * radius}, SPHERE{POINT{x, y, z}, radius} or BOX{POINT{x, y, z},
 * POINT{x, y, z}} (two opposite corners). -1 after the error. */
int solid_parse(Lexer *lx, Solid *s, int conductor);
/* The signed distance from p to the shape (below 0 inside). */
double solid_dist(const Solid *s, Vec p);
/* The shape's point nearest p (p itself inside). */
Vec solid_nearest(const Solid *s, Vec p);
/* Whether segment a-b meets the shape (touching counts). */
int solid_hits(const Solid *s, Vec a, Vec b);
/* The striking distance, 10 I^0.65 metres for a peak current of I kA
 * (the electrogeometric model, IEC 62305), in scene units. */
double solid_striking_distance(double peak_current, double metres_per_unit);

#endif
