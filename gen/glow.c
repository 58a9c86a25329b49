/* The glow of an implicit model drawn for one camera (README, "Glowing
 * objects"): eq. (5)-(6) as SDL functions of the camera's ray; see glow.h. */
#include <math.h>
#include <stdio.h>

#include "fmt.h"
#include "glow.h"
#include "vec.h"

#define NUM "%g"  /* zprintf's: as printf's %.10g */

/* An ellipsoid's local coordinates q_i = (p - centre) . row_i / |row_i|^2
 * of the point (o)x, (o)y, (o)z, or with dir of the direction (a, b, c):
 * three SDL expressions, comma-separated. */
static void
write_local(FILE *f, const Prim *p, const char *o, int dir)
{
	int i;

	for (i = 0; i < 3; i++) {
		double l2 = p->m[i][0] * p->m[i][0] + p->m[i][1] * p->m[i][1] + p->m[i][2] * p->m[i][2];
		if (dir)
			zprintf(f, "%sa*" NUM "+b*" NUM "+c*" NUM, i ? "," : "", p->m[i][0] / l2, p->m[i][1] / l2,
			        p->m[i][2] / l2);
		else
			zprintf(f, "%s(%sx-(" NUM "))*" NUM "+(%sy-(" NUM "))*" NUM "+(%sz-(" NUM "))*" NUM, i ? "," : "", o,
			        p->centre.x, p->m[i][0] / l2, o, p->centre.y, p->m[i][1] / l2, o, p->centre.z, p->m[i][2] / l2);
	}
}

/* Primitive p's c F at the point (x, y, z) (ray 0), or at the point of
 * the ray o (ox, oy, oz), d (a, b, c) closest to it (ray 1): an SDL
 * expression of zap.inc's Zap_Field_* and Zap_Ray_* functions. */
static void
write_prim_expr(FILE *f, const Prim *p, int ray)
{
	const char *o = ray ? "o" : "";

	if (p->kind == PRIM_ELLIPSOID) {
		zprintf(f, "Zap_%s_Ellipsoid(", ray ? "Ray" : "Field");
		write_local(f, p, o, 0);
		if (ray)
			fputc(',', f), write_local(f, p, o, 1);
		zprintf(f, "," NUM ")", p->strength);
	} else if (p->kind == PRIM_SPHERE)
		zprintf(f, "Zap_%s_Sphere(%s," NUM "," NUM "," NUM "," NUM "," NUM ")", ray ? "Ray" : "Field",
		        ray ? "ox,oy,oz,a,b,c" : "x,y,z", p->centre.x, p->centre.y, p->centre.z, 1 / (p->radius * p->radius),
		        p->strength);
	else {
		Vec e = vec_sub(p->end, p->start);
		zprintf(f, "Zap_%s_Cylinder(%s," NUM "," NUM "," NUM "," NUM "," NUM "," NUM "," NUM "," NUM ")",
		        ray ? "Ray" : "Field", ray ? "ox,oy,oz,a,b,c" : "x,y,z", p->start.x, p->start.y, p->start.z, e.x,
		        e.y, e.z, 1 / (p->radius * p->radius), p->strength);
	}
}

/* A shell stands this much outside its primitive's reach. */
#define PAD 1.001

/* A sphere about primitive p's reach (where its field is not 0): its
 * centre and radius; an ellipsoid's shell is the ellipsoid itself. */
static double
reach_sphere(const Prim *p, Vec *c)
{
	if (p->kind == PRIM_SPHERE)
		return *c = p->centre, p->radius;
	if (p->kind == PRIM_ELLIPSOID)
		return *c = p->centre, fmax(p->radii.x, fmax(p->radii.y, p->radii.z));
	*c = vec_scale(vec_add(p->start, p->end), 0.5);
	return vec_len(vec_sub(p->end, p->start)) / 2 + p->radius;
}

/* Primitive p's shell, an object (chord 0), or its chord along the ray o,
 * d: the t of its middle and its half-length, two SDL expressions (1). An
 * ellipsoid's shell is the ellipsoid, others' a sphere. */
static void
write_shell(FILE *f, const Prim *p, int chord)
{
	Vec c;
	double r = reach_sphere(p, &c) * PAD;
	int k;

	if (p->kind != PRIM_ELLIPSOID && !chord)
		zprintf(f, "sphere { <" NUM "," NUM "," NUM ">, " NUM " }", c.x, c.y, c.z, r);
	else if (p->kind != PRIM_ELLIPSOID)
		zprintf(f, "Zap_Chord_T(ox, oy, oz, a, b, c, " NUM "," NUM "," NUM "), Zap_Chord_H(ox, oy, oz, a, b, c, " NUM
		           "," NUM "," NUM "," NUM ")", c.x, c.y, c.z, c.x, c.y, c.z, r * r);
	else if (!chord)
		zprintf(f, "sphere { 0, " NUM " matrix <" NUM "," NUM "," NUM "," NUM "," NUM "," NUM "," NUM "," NUM ","
		           NUM "," NUM "," NUM "," NUM "> }", PAD, p->m[0][0], p->m[0][1], p->m[0][2], p->m[1][0],
		        p->m[1][1], p->m[1][2], p->m[2][0], p->m[2][1], p->m[2][2], p->m[3][0], p->m[3][1], p->m[3][2]);
	else
		for (k = 0; k < 2; k++) {
			fputs(k ? ", Zap_Chord_H_Local(" : "Zap_Chord_T_Local(", f);
			write_local(f, p, "o", 0);
			fputc(',', f);
			write_local(f, p, "o", 1);
			if (k)
				zprintf(f, "," NUM, PAD * PAD);
			fputc(')', f);
		}
}

/* An upper bound of |grad F|: about each primitive, the sum of the largest
 * slopes of the fields that reach it, 8 / (3 sqrt 3) |c| / R (the
 * thinnest R); the largest of those sums. */
static double
slope_bound(const Model *m)
{
	double worst = 0;
	int i, j;

	for (i = 0; i < m->n; i++) {
		Vec ci, cj;
		double ri = reach_sphere(&m->prim[i], &ci), g = 0;
		for (j = 0; j < m->n; j++) {
			const Prim *p = &m->prim[j];
			double rj = reach_sphere(p, &cj);
			double thin = p->kind == PRIM_ELLIPSOID ? fmin(p->radii.x, fmin(p->radii.y, p->radii.z)) : p->radius;
			if (vec_len(vec_sub(ci, cj)) < ri + rj)
				g += 1.5396 * fabs(p->strength) / thin;
		}
		worst = fmax(worst, g);
	}
	return worst;
}

static int
positive(const Model *m)
{
	int i, n = 0;

	for (i = 0; i < m->n; i++)
		n += m->prim[i].strength > 0;
	return n;
}

int
glow_trace_level(const Model *m)
{
	return 2 * positive(m) + 10 > 256 ? 256 : 2 * positive(m) + 10;
}

void
glow_write_camera(FILE *f, const Model *m, const char *P)
{
	/* per projection: what it is, the t of (x, y, z), the ray o, d at t L */
	static const char *proj[2][3] = {
		{"perspective: the ray from the camera through the point",
		 "sqrt((x-%s_Ex)*(x-%s_Ex)+(y-%s_Ey)*(y-%s_Ey)+(z-%s_Ez)*(z-%s_Ez))",
		 "%s_Ex,%s_Ey,%s_Ez,(x-%s_Ex)/L,(y-%s_Ey)/L,(z-%s_Ez)/L"},
		{"orthographic: the ray along D from the camera's plane",
		 "(x-%s_Ex)*%s_Dx+(y-%s_Ey)*%s_Dy+(z-%s_Ez)*%s_Dz",
		 "x-L*%s_Dx,y-L*%s_Dy,z-L*%s_Dz,%s_Dx,%s_Dy,%s_Dz"},
	};
	/* POV-Ray skips a blob's surface within 0.01 of where a ray starts
	 * (blob.cpp's DEPTH_TOLERANCE): no shell within 0.015 of the surface */
	double clip = fmax(m->threshold - 0.015 * slope_bound(m), m->threshold / 2);
	int i, j, first = 1;

	if (!positive(m)) {
		zprintf(f, "// no primitive is positive: no glow\n#declare %s_Glow = sphere { 0, 0 }\n"
		           "#declare %s_Surface_Glow = texture { pigment { rgbt 1 } }\n", P, P);
		return;
	}
	zprintf(f, "#local %s_E = Zap_Glow_Camera + <0, 0, 0>;\n"
	           "#local %s_Ex = %s_E.x; #local %s_Ey = %s_E.y; #local %s_Ez = %s_E.z;\n",
	        P, P, P, P, P, P, P);
	zprintf(f, "// F, and the shells: none where F > " NUM ", near or in the surface\n", clip);
	zprintf(f, "#declare %s_Field = function(x, y, z) {\n  0", P);
	for (i = 0; i < m->n; i++) {
		fputs("\n  + ", f);
		write_prim_expr(f, &m->prim[i], 0);
	}
	fputs("\n}\n", f);
	zprintf(f, "#declare %s_Clip = blob { threshold " NUM " %s_Components() inverse }\n", P, clip, P);
	zprintf(f, "// each shell, and a crossing's share: 1 seen from inside\n");
	for (i = 0; i < m->n; i++)
		if (m->prim[i].strength > 0) {
			zprintf(f, "#declare %s_Reach_%d = ", P, i);
			write_shell(f, &m->prim[i], 0);
			zprintf(f, "\n#local %s_Share_%d = (inside(%s_Reach_%d, %s_E) ? 1 : 1 / 2);\n", P, i, P, i, P);
		}
	/* the largest v and its primitive, of the ray o, d */
	zprintf(f, "#declare %s_Ray_K = function(ox, oy, oz, a, b, c) {\n  max(-1e300", P);
	for (i = 0; i < m->n; i++)
		if (m->prim[i].strength > 0) {
			fputs(",\n    Zap_Key(", f);
			write_prim_expr(f, &m->prim[i], 1);
			zprintf(f, ", %d)", i);
		}
	fputs(")\n}\n", f);
	/* at the surface, at t tP, what winner I's shell crossings left */
	zprintf(f, "#declare %s_Left = function(ox, oy, oz, a, b, c, tP, t0, h, Share) {\n"
	           "  1 - Share * (Zap_Crossed(t0 - h, tP, %s_Field(ox + (t0 - h) * a, oy + (t0 - h) * b, oz + (t0 - h) * c), " NUM ")\n"
	           "             + Zap_Crossed(t0 + h, tP, %s_Field(ox + (t0 + h) * a, oy + (t0 + h) * b, oz + (t0 + h) * c), " NUM ")) }\n",
	        P, P, clip, P, clip);
	zprintf(f, "#declare %s_Ray_S = function(ox, oy, oz, a, b, c, tP, I) {\n  ", P);
	for (i = 0; i < m->n; i++)
		if (m->prim[i].strength > 0) {
			zprintf(f, "%sselect(abs(I - %d) - 0.5, %s_Left(ox, oy, oz, a, b, c, tP, ", first ? "" : "\n  + ", i, P);
			write_shell(f, &m->prim[i], 1);
			zprintf(f, ", %s_Share_%d), 0)", P, i);
			first = 0;
		}
	fputs("\n}\n", f);
	zprintf(f, "#declare %s_Surf_K = function(ox, oy, oz, a, b, c, tP, K) {\n"
	           "  min(0.999999, min(Zap_Key_V(K), %s_Threshold) / %s_Threshold\n"
	           "    * %s_Ray_S(ox, oy, oz, a, b, c, tP, Zap_Key_I(K))) }\n",
	        P, P, P, P);
	for (j = 0; j < 2; j++) {
		fputs(j ? "#else\n" : "#ifndef (Zap_Glow_Direction)\n", f);
		if (j)
			zprintf(f, "  #local %s_D = vnormalize(Zap_Glow_Direction + <0, 0, 0>);\n"
			           "  #local %s_Dx = %s_D.x; #local %s_Dy = %s_D.y; #local %s_Dz = %s_D.z;\n",
			        P, P, P, P, P, P, P);
		zprintf(f, "  // %s, L its t at the point\n  #declare %s_Key = function(x, y, z, L) { %s_Ray_K(", proj[j][0],
		        P, P);
		zprintf(f, proj[j][2], P, P, P, P, P, P);
		zprintf(f, ") }\n  #declare %s_Key_At = function(x, y, z) { %s_Key(x, y, z, ", P, P);
		zprintf(f, proj[j][1], P, P, P, P, P, P);
		zprintf(f, ") }\n  #declare %s_Surf_L = function(x, y, z, L) { %s_Surf_K(", P, P);
		zprintf(f, proj[j][2], P, P, P, P, P, P);
		zprintf(f, ", L, %s_Key(x, y, z, L)) }\n  #declare %s_Surface_Value = function(x, y, z) { %s_Surf_L(x, y, z, ",
		        P, P, P);
		zprintf(f, proj[j][1], P, P, P, P, P, P);
		fputs(") }\n", f);
	}
	fputs("#end\n", f);
	zprintf(f, "#declare %s_Surface_Glow = Zap_Camera_Glow_Texture(%s_Surface_Value, %s_Glow_M * %s_Intensity * %s_Threshold)\n",
	        P, P, P, P, P);
	for (i = 0; i < m->n; i++)
		if (m->prim[i].strength > 0)
			zprintf(f, "#declare %s_Shell_%d = function(x, y, z) { Zap_Key_Shell(%s_Key_At(x, y, z), %d, %s_Share_%d, %s_Threshold) }\n",
			        P, i, P, i, P, i, P);
	zprintf(f, "#declare %s_Glow = %s {\n", P, positive(m) > 1 ? "union" : "object");
	for (i = 0; i < m->n; i++)
		if (m->prim[i].strength > 0)
			zprintf(f, "  object { %s_Reach_%d clipped_by { object { %s_Clip } } hollow no_shadow\n"
			           "    Zap_Camera_Glow_Texture(%s_Shell_%d, %s_Glow_M * %s_Intensity * %s_Threshold) }\n",
			        P, i, P, P, i, P, P, P);
	fputs("}\n", f);
}
