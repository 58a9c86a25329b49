/*
** Skeletal implicit models (paper section 7): primitives whose fields
** c_i F_i(p), F_i = (1 - (r/R)^2)^2 as in POV-Ray's blob, sum to F; the
** surface is F = k and the glow (eq. (5)-(6)) fills F in (0, k).
*/
#ifndef ZAP_MODEL_H
#define ZAP_MODEL_H

#include <stdio.h>

#include "vec.h"

enum { PRIM_SPHERE, PRIM_ELLIPSOID, PRIM_CYLINDER };

#define MODEL_MAX_PRIMS 10000

typedef struct {
	int kind;
	Vec centre;          /* sphere, ellipsoid */
	Vec radii;           /* ellipsoid: the field's reach along its axes */
	Vec rotate;          /* ellipsoid: degrees about x, then y, then z */
	Vec start, end;      /* cylinder */
	double radius;       /* sphere, cylinder: the field's reach R */
	double strength;     /* c_i, may be negative */
	double m[4][3];      /* ellipsoid: p = q m + centre, q in the unit ball */
} Prim;

typedef struct {
	double threshold;    /* k */
	Vec glow;            /* m per r, g, b */
	double match_bolt;   /* 1: m is the bolt's glow colour g */
	double shells;       /* glow shells in POV-Ray */
	Prim *prim;
	int n;
	const char *file;
} Model;

int model_parse(Model *m, const char *file, const char *text);
int model_load(Model *m, const char *path);
void model_free(Model *m);

/* c_i F_i at p, and the largest c_i F_i along the line o + t d (d a unit
 * vector): the paper's v_i at the point of the ray closest to primitive i. */
double prim_field(const Prim *p, Vec at);
double prim_ray_max(const Prim *p, Vec o, Vec d);

/* The include: P_Components(), P_Surface, P_Glow, P_Surface_Glow,
 * P_Struck(Texture); bolt is the prefix of the bolt whose g and timing it
 * follows. -1 when out of memory. */
int model_write(FILE *f, const Model *m, const char *prefix, const char *bolt);

#endif
