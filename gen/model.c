/* Implicit models: the .soft parser, the fields and the include; see
 * model.h and the README's "Glowing objects". */
#include <math.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>

#include "exit.h"
#include "fmt.h"
#include "glow.h"
#include "lex.h"
#include "model.h"
#include "msg.h"
#include "pov.h"

#define NUM "%g"  /* zprintf's: as printf's %.10g */
#define MAX_MODEL_BYTES (16 << 20)

#define MF(name, type, member, lo, hi, open, what) \
	{name, type, offsetof(Model, member), lo, hi, open, what, NULL}
#define PF(name, type, member, lo, hi, open, what) \
	{name, type, offsetof(Prim, member), lo, hi, open, what, NULL}

static const Field model_fields[] = {
	MF("threshold", T_REAL, threshold, 0, 1, LO_OPEN | HI_OPEN, "k: the surface is F = k"),
	MF("glow_colour", T_COLOUR, glow, 0, INF, 0, "m per r, g, b (eq. 5)"),
	MF("match_bolt", T_INT, match_bolt, 0, 1, 0, "1: m is the bolt's glow colour g"),
	/* at 32 shells POV-Ray 3.7 lost part of Figure 7's glow where its
	 * spheres blend; 24 rendered whole */
	MF("shells", T_INT, shells, 2, 24, 0, "glow shells POV-Ray renders"),
};
#define NMODEL (int)(sizeof model_fields / sizeof model_fields[0])

enum { P_CENTRE, P_RADII, P_ROTATE, P_START, P_END, P_RADIUS, P_STRENGTH, NPRIMF };
static const Field prim_fields[NPRIMF] = {
	PF("centre", T_POINT, centre, -INF, INF, 0, ""),
	PF("radii", T_VECTOR, radii, 0, INF, LO_OPEN, ""),
	PF("rotate", T_VECTOR, rotate, -INF, INF, 0, ""),
	PF("start", T_POINT, start, -INF, INF, 0, ""),
	PF("end", T_POINT, end, -INF, INF, 0, ""),
	PF("radius", T_REAL, radius, 0, INF, LO_OPEN, ""),
	PF("strength", T_REAL, strength, -INF, INF, 0, ""),
};

/* Per kind: its name, the fields it takes and the ones it needs. */
static const struct {
	const char *name;
	unsigned takes, needs;
} kinds[] = {
	[PRIM_SPHERE] = {"SPHERE", 1u << P_CENTRE | 1u << P_RADIUS | 1u << P_STRENGTH,
	                 1u << P_CENTRE | 1u << P_RADIUS},
	[PRIM_ELLIPSOID] = {"ELLIPSOID", 1u << P_CENTRE | 1u << P_RADII | 1u << P_ROTATE | 1u << P_STRENGTH,
	                    1u << P_CENTRE | 1u << P_RADII},
	[PRIM_CYLINDER] = {"CYLINDER", 1u << P_START | 1u << P_END | 1u << P_RADIUS | 1u << P_STRENGTH,
	                   1u << P_START | 1u << P_END | 1u << P_RADIUS},
};

static int
kind_of(const Token *t)
{
	int k;

	for (k = 0; k < 3; k++)
		if (lex_is_word(t, kinds[k].name))
			return k;
	return -1;
}

/* p = q S R + centre: S the radii, R the rotations about x, y, z in turn
 * (POV-Ray's rotate, for row vectors), so that POV-Ray's matrix is m. */
static void
ellipsoid_matrix(Prim *p)
{
	double a[3] = {p->rotate.x * PI / 180, p->rotate.y * PI / 180, p->rotate.z * PI / 180};
	double r[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, s[3] = {p->radii.x, p->radii.y, p->radii.z};
	int axis, i, j, k;

	for (axis = 0; axis < 3; axis++) {
		double c = cos(a[axis]), sn = sin(a[axis]), q[3][3] = {{0}}, t[3][3];
		int u = (axis + 1) % 3, v = (axis + 2) % 3;
		/* x: (y, z) -> (y c - z s, y s + z c); y: (z, x) likewise; z: (x, y) */
		q[axis][axis] = 1;
		q[u][u] = c, q[u][v] = sn, q[v][u] = -sn, q[v][v] = c;
		for (i = 0; i < 3; i++)
			for (j = 0; j < 3; j++)
				for (t[i][j] = 0, k = 0; k < 3; k++)
					t[i][j] += r[i][k] * q[k][j];
		memcpy(r, t, sizeof r);
	}
	for (i = 0; i < 3; i++)
		for (j = 0; j < 3; j++)
			p->m[i][j] = s[i] * r[i][j];
	p->m[3][0] = p->centre.x, p->m[3][1] = p->centre.y, p->m[3][2] = p->centre.z;
}

/* q = (p - centre) (S R)^-1 = (p - centre) R^T S^-1: R is orthonormal. */
static Vec
ellipsoid_local(const Prim *p, Vec at)
{
	Vec d = vec_sub(at, p->centre);
	double q[3];
	int i;

	for (i = 0; i < 3; i++) {
		double len2 = p->m[i][0] * p->m[i][0] + p->m[i][1] * p->m[i][1] + p->m[i][2] * p->m[i][2];
		/* row i of S R is s_i r_i; d . r_i / s_i = d . row_i / s_i^2 */
		q[i] = (d.x * p->m[i][0] + d.y * p->m[i][1] + d.z * p->m[i][2]) / len2;
	}
	return vec(q[0], q[1], q[2]);
}

static Vec
ellipsoid_dir(const Prim *p, Vec d)
{
	Prim q = *p;

	q.centre = vec(0, 0, 0);
	return ellipsoid_local(&q, d);
}

static double
falloff(double r2, double s)
{
	return r2 < 1 ? s * (1 - r2) * (1 - r2) : 0;
}

double
prim_field(const Prim *p, Vec at)
{
	switch (p->kind) {
	case PRIM_SPHERE: {
		Vec d = vec_sub(at, p->centre);
		return falloff(vec_dot(d, d) / (p->radius * p->radius), p->strength);
	}
	case PRIM_ELLIPSOID: {
		Vec q = ellipsoid_local(p, at);
		return falloff(vec_dot(q, q), p->strength);
	}
	default:
		return falloff(vec_seg_dist2(at, p->start, p->end) / (p->radius * p->radius), p->strength);
	}
}

/* The point of the ray o + t d, t >= 0, closest to the primitive (in the
 * ellipsoid's own space, where its field is round), and c_i F_i there. */
double
prim_ray_max(const Prim *p, Vec o, Vec d)
{
	double t;

	switch (p->kind) {
	case PRIM_SPHERE:
		t = fmax(0, vec_dot(vec_sub(p->centre, o), d));
		return prim_field(p, vec_add(o, vec_scale(d, t)));
	case PRIM_ELLIPSOID: {
		Vec lo = ellipsoid_local(p, o), ld = ellipsoid_dir(p, d);
		t = fmax(0, -vec_dot(lo, ld) / vec_dot(ld, ld));
		lo = vec_add(lo, vec_scale(ld, t));
		return falloff(vec_dot(lo, lo), p->strength);
	}
	default: {
		/* closest points of the ray and the segment a + u e */
		Vec e = vec_sub(p->end, p->start), r = vec_sub(o, p->start);
		double B = vec_dot(d, e), C = vec_dot(d, r), E = vec_dot(e, e), F = vec_dot(e, r);
		double den = E - B * B, u;
		t = den > 1e-12 * E ? (B * F - C * E) / den : 0;
		t = fmax(0, t);
		u = (B * t + F) / E;
		if (u < 0)
			u = 0, t = fmax(0, -C);
		else if (u > 1)
			u = 1, t = fmax(0, B - C);
		return falloff(vec_seg_dist2(vec_add(o, vec_scale(d, t)), p->start, p->end) / (p->radius * p->radius),
		               p->strength);
	}
	}
}

static int
is_named(const Lexer *lx)
{
	Lexer ahead = *lx;

	if (lx->tok.kind != TK_IDENT)
		return 0;
	lex_next(&ahead);
	return lex_is_punct(&ahead.tok, '=');
}

/* KIND '(' [name '=' value (',' name '=' value)* [',']] ')' */
static int
parse_prim(Lexer *lx, Model *m, int kind)
{
	Prim *p;
	unsigned seen = 0;
	Value v;
	int i;

	if (m->n >= MODEL_MAX_PRIMS) {
		lex_error(lx, lx->tok.line, lx->tok.col,
		          "expected at most %d primitives, found more: split the model into several files",
		          MODEL_MAX_PRIMS);
		return -1;
	}
	p = &m->prim[m->n];
	memset(p, 0, sizeof *p);
	p->kind = kind;
	p->strength = 1;
	lex_next(lx);
	if (lex_expect_punct(lx, '(', "'('") < 0)
		return -1;
	while (!lex_is_punct(&lx->tok, ')')) {
		Token at = lx->tok;
		for (i = 0; i < NPRIMF && !lex_is_word(&at, prim_fields[i].name); i++)
			;
		if (!is_named(lx) || i == NPRIMF || !(kinds[kind].takes & 1u << i)) {
			lex_error(lx, at.line, at.col, "expected a field of %s (%s), found %s", kinds[kind].name,
			          kind == PRIM_SPHERE ? "centre, radius, strength"
			          : kind == PRIM_ELLIPSOID ? "centre, radii, rotate, strength"
			          : "start, end, radius, strength", lex_found(&at));
			return -1;
		}
		if (seen & 1u << i) {
			lex_error(lx, at.line, at.col, "expected each field once, found %s again", prim_fields[i].name);
			return -1;
		}
		seen |= 1u << i;
		lex_next(lx);
		lex_next(lx);
		if (lex_value(lx, &prim_fields[i], &v) < 0 || lex_store(lx, &prim_fields[i], &v, p) < 0)
			return -1;
		if (i == P_STRENGTH && p->strength == 0) {
			lex_error(lx, v.num[0].line, v.num[0].col, "expected strength other than 0, found %.*s",
			          v.num[0].len, v.num[0].p);
			return -1;
		}
		if (lex_item_end(lx) < 0)
			return -1;
	}
	for (i = 0; i < NPRIMF; i++)
		if ((kinds[kind].needs & 1u << i) && !(seen & 1u << i)) {
			lex_error(lx, lx->tok.line, lx->tok.col, "expected %s in %s(...), found ')'", prim_fields[i].name,
			          kinds[kind].name);
			return -1;
		}
	if (kind == PRIM_CYLINDER && vec_len(vec_sub(p->end, p->start)) == 0) {
		lex_error(lx, lx->tok.line, lx->tok.col, "expected a CYLINDER's end apart from its start, found ')'");
		return -1;
	}
	if (kind == PRIM_ELLIPSOID)
		ellipsoid_matrix(p);
	lex_next(lx);
	m->n++;
	return 0;
}

/* model := 'MODEL' '(' [item (',' item)* [',']] ')' EOF
 * item := NAME '=' value | KIND '(' ... ')' */
int
model_parse(Model *m, const char *file, const char *text)
{
	Lexer lx = {file, text, 1, 1, {0}};
	int seen[NMODEL] = {0}, i, cap = 0;
	Value v;

	memset(m, 0, sizeof *m);
	m->threshold = 0.5;
	m->glow = vec(0.1, 0.05, 0.07);
	m->shells = 24;
	m->file = file;
	lex_next(&lx);
	if (!lex_is_word(&lx.tok, "MODEL")) {
		lex_error(&lx, lx.tok.line, lx.tok.col, "expected MODEL(, found %s", lex_found(&lx.tok));
		return ZAP_EINPUT;
	}
	lex_next(&lx);
	if (lex_expect_punct(&lx, '(', "'(' after MODEL") < 0)
		return ZAP_EINPUT;
	while (!lex_is_punct(&lx.tok, ')')) {
		Token at = lx.tok;
		int kind = kind_of(&at);

		if (kind >= 0) {
			if (m->n == cap && m->n < MODEL_MAX_PRIMS) {
				Prim *grown = realloc(m->prim, (size_t)(cap = cap ? 2 * cap : 8) * sizeof *m->prim);
				if (!grown) {
					warnf("out of memory reading %s", file);
					model_free(m);
					return ZAP_EIO;
				}
				m->prim = grown;
			}
			if (parse_prim(&lx, m, kind) < 0)
				goto bad;
		} else {
			for (i = 0; i < NMODEL && !lex_is_word(&at, model_fields[i].name); i++)
				;
			if (i == NMODEL || !is_named(&lx)) {
				lex_error(&lx, at.line, at.col, "expected SPHERE(, ELLIPSOID(, CYLINDER( or a field "
				          "(threshold, glow_colour, match_bolt, shells), found %s", lex_found(&at));
				goto bad;
			}
			if (seen[i]) {
				lex_error(&lx, at.line, at.col, "expected each field once, found %s again",
				          model_fields[i].name);
				goto bad;
			}
			seen[i] = 1;
			lex_next(&lx);
			lex_next(&lx);
			if (lex_value(&lx, &model_fields[i], &v) < 0 || lex_store(&lx, &model_fields[i], &v, m) < 0)
				goto bad;
		}
		if (lex_item_end(&lx) < 0)
			goto bad;
	}
	if (m->n == 0) {
		lex_error(&lx, lx.tok.line, lx.tok.col, "expected at least one SPHERE, ELLIPSOID or CYLINDER, found ')'");
		goto bad;
	}
	if (lex_close(&lx) < 0)
		goto bad;
	return ZAP_OK;
bad:
	model_free(m);
	return ZAP_EINPUT;
}

int
model_load(Model *m, const char *path)
{
	char *text;
	int rc;

	memset(m, 0, sizeof *m);
	if ((rc = read_text(path, MAX_MODEL_BYTES, &text)) != ZAP_OK)
		return rc;
	rc = model_parse(m, path, text);
	free(text);
	return rc;
}

void
model_free(Model *m)
{
	free(m->prim);
	m->prim = NULL;
	m->n = 0;
}

int
model_write(FILE *f, const Model *m, const char *P, const char *B)
{
	int i;

	fputs("// File: generated by zap from ", f);
	pov_write_text(f, m->file, 0);
	fputc('\n', f);
	zprintf(f, "// Description: an implicit model of %d primitives and its glow (eq. (5)-(6));\n"
	           "// every name below starts with %s_ (see the zap README, \"Glowing objects\").\n"
	           "// It needs zap.inc: POV-Ray's +L with the folder zap --library prints.\n",
	        m->n, P);
	zprintf(f, "#ifndef (%s_Model_Inc_Temp)\n#declare %s_Model_Inc_Temp = version;\n#version 3.7;\n", P, P);
	zprintf(f, "#include \"zap.inc\"\n\n");
	zprintf(f, "#declare %s_Threshold = " NUM ";\n", P, m->threshold);
	zprintf(f, "#declare %s_Shells = %d;\n", P, (int)m->shells);
	/* each crossing a trace level: the shells, or the camera's shells */
	zprintf(f, "#declare %s_Trace_Level = %d;\n", P, 2 * (int)m->shells + 10);
	zprintf(f, "#ifdef (Zap_Glow_Camera) #declare %s_Trace_Level = %d; #end\n", P, glow_trace_level(m));
	if (m->match_bolt) {
		zprintf(f, "#ifndef (%s_Glow_M)\n  #ifndef (%s_G) #error \"", P, B);
		pov_write_text(f, m->file, 1);
		zprintf(f, ": match_bolt needs the bolt's include (%s_G) first\" #end\n"
		           "  #declare %s_Glow_M = %s_G;\n#end\n", B, P, B);
	} else
		zprintf(f, "#ifndef (%s_Glow_M) #declare %s_Glow_M = rgb <" NUM "," NUM "," NUM ">; #end\n", P, P,
		        m->glow.x, m->glow.y, m->glow.z);
	/* dark until the leader reaches ground zero, then the main channel's */
	zprintf(f, "#ifndef (%s_Intensity)\n  #ifdef (%s_Main_Intensity)\n"
	           "    #declare %s_Intensity = (%s_Bolt_Frame > 0 & %s_Bolt_Frame < %s_Contact_Frame ? 0 : %s_Main_Intensity);\n"
	           "  #else\n    #declare %s_Intensity = 1;\n  #end\n#end\n",
	        P, B, P, B, B, B, B, P);
	zprintf(f, "#macro %s_Components()\n", P);
	for (i = 0; i < m->n; i++) {
		const Prim *p = &m->prim[i];
		if (p->kind == PRIM_SPHERE)
			zprintf(f, "sphere{<" NUM "," NUM "," NUM ">," NUM "," NUM "}\n", p->centre.x, p->centre.y,
			        p->centre.z, p->radius, p->strength);
		else if (p->kind == PRIM_CYLINDER)
			zprintf(f, "cylinder{<" NUM "," NUM "," NUM ">,<" NUM "," NUM "," NUM ">," NUM "," NUM "}\n",
			        p->start.x, p->start.y, p->start.z, p->end.x, p->end.y, p->end.z, p->radius, p->strength);
		else
			zprintf(f, "sphere{<0,0,0>,1," NUM " matrix<" NUM "," NUM "," NUM "," NUM "," NUM "," NUM ","
			           NUM "," NUM "," NUM "," NUM "," NUM "," NUM ">}\n", p->strength,
			        p->m[0][0], p->m[0][1], p->m[0][2], p->m[1][0], p->m[1][1], p->m[1][2],
			        p->m[2][0], p->m[2][1], p->m[2][2], p->m[3][0], p->m[3][1], p->m[3][2]);
	}
	zprintf(f, "#end\n");
	zprintf(f, "#declare %s_Surface = blob { threshold %s_Threshold %s_Components() }\n", P, P, P);
	zprintf(f, "#ifdef (Zap_Glow_Camera)\n");
	glow_write_camera(f, m, P);
	zprintf(f, "#else\n");
	zprintf(f, "// shell I at F = k (I - 1/2) / shells adds m k / (2 shells) per crossing\n");
	zprintf(f, "#declare %s_Glow = union {\n  #local %s_I = 1;\n  #while (%s_I <= %s_Shells)\n"
	           "    blob { threshold %s_Threshold * (%s_I - 0.5) / %s_Shells %s_Components()\n"
	           "      Zap_Shell(%s_Glow_M * %s_Intensity * %s_Threshold / (2 * %s_Shells)) }\n"
	           "    #local %s_I = %s_I + 1;\n  #end\n}\n",
	        P, P, P, P, P, P, P, P, P, P, P, P, P, P);
	zprintf(f, "// a ray that hits the surface crosses each shell once: the surface adds the rest\n");
	zprintf(f, "#declare %s_Surface_Glow = Zap_Shell_Texture(%s_Glow_M * %s_Intensity * %s_Threshold / 2)\n",
	        P, P, P, P);
	zprintf(f, "#end\n");
	zprintf(f, "#macro %s_Struck(Zap_Texture)\n  #if (%s_Intensity > 0)\n"
	           "    union { object { %s_Surface texture { Zap_Texture } texture { %s_Surface_Glow } } object { %s_Glow } }\n"
	           "  #else\n    object { %s_Surface texture { Zap_Texture } }\n  #end\n#end\n",
	        P, P, P, P, P, P);
	zprintf(f, "\n#version %s_Model_Inc_Temp;\n#end\n", P);
	return 0;
}
