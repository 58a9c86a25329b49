/* POV-Ray include writer; see pov.h. */
#include <stdint.h>
#include <string.h>

#include "anim.h"
#include "fmt.h"
#include "light.h"
#include "pov.h"
#include "ref.h"
#include "shade.h"

/* 10 significant digits: 1e-7 of a 1000-unit scene, and stable text. */
#define NUM "%g"  /* zprintf's: as printf's %.10g */

/* A capitalised identifier, short enough that PREFIX_Bolt_Inc_Temp stays
 * within POV-Ray's 40 characters. */
int
pov_prefix_ok(const char *p)
{
	size_t i, n = strlen(p);

	if (n < 1 || n > 24 || p[0] < 'A' || p[0] > 'Z')
		return 0;
	for (i = 1; i < n; i++)
		if (!((p[i] >= 'a' && p[i] <= 'z') || (p[i] >= 'A' && p[i] <= 'Z') ||
		      (p[i] >= '0' && p[i] <= '9') || p[i] == '_'))
			return 0;
	return 1;
}

/* The characters byte c takes in pov_write_text's output. */
static size_t
shown_width(unsigned char c, int in_string)
{
	if (c == '\\')
		return in_string ? 4 : 2;
	if (c == '"' && in_string)
		return 2;
	if (c >= 0x20 && c < 0x7f)
		return 1;
	return in_string ? 5 : 4;
}

void
pov_write_text(FILE *f, const char *text, int in_string)
{
	const unsigned char *s = (const unsigned char *)text;
	const char *bs = in_string ? "\\\\" : "\\";  /* a backslash shown */
	size_t i, n = strlen(text), from = 0, width = 0;

	/* POV-Ray refuses string literals of 256 characters or more: a
	 * string shows the name's last 100 characters at most */
	if (in_string) {
		for (from = n; from > 0 && width + shown_width(s[from - 1], 1) <= 100; from--)
			width += shown_width(s[from - 1], 1);
		if (from > 0)
			fputs("...", f);
	}
	for (i = from; i < n; i++) {
		if (s[i] == '\\')
			fputs(bs, f), fputs(bs, f);
		else if (s[i] == '"' && in_string)
			fputs("\\\"", f);
		else if (s[i] >= 0x20 && s[i] < 0x7f)
			fputc(s[i], f);
		else
			fputs(bs, f), fprintf(f, "x%02x", s[i]);
	}
}

/* FNV-1a over a double's bits, a byte at a time from the low one, so the
 * same on every machine. */
static void
mix(uint64_t *h, double v)
{
	uint64_t u;
	int i;

	memcpy(&u, &v, sizeof u);
	for (i = 0; i < 8; i++, u >>= 8)
		*h = (*h ^ (u & 0xff)) * 1099511628211u;
}

/* The include's identity: what it draws, so that a second bolt under one
 * prefix is told from the same include read twice. */
static uint64_t
bolt_id(const Bolt *b, const Spec *s, int frame, const Pixel *px)
{
	uint64_t h = 14695981039346656037u;
	const Vec *v[3] = {&s->m, &s->n, &s->glow_colour};
	int i;

	for (i = 0; i < b->nseg; i++) {
		const Segment *g = &b->seg[i];
		const Vec *u[3] = {&g->a, &g->b, &g->w};
		int k;
		for (k = 0; k < 3; k++)
			mix(&h, u[k]->x), mix(&h, u[k]->y), mix(&h, u[k]->z);
		mix(&h, g->life);
		mix(&h, g->bright);
	}
	for (i = 0; i < 3; i++)
		mix(&h, v[i]->x), mix(&h, v[i]->y), mix(&h, v[i]->z);
	mix(&h, s->glow_width);
	/* the extensions only where on, so that the paper's ids stay */
	if (s->branch_fade > 0 || s->glow_sum != GLOW_SEGMENTS)
		mix(&h, s->branch_fade), mix(&h, s->glow_sum);
	mix(&h, frame);
	mix(&h, px->on ? px->cam.width * 65536.0 + px->cam.height : 0);
	return h;
}

enum { A_START, A_END, A_W, A_LIFE, A_LEVEL, A_POS, A_PARENT, A_AGE };

/* Array P_name. POV-Ray parses a reference to an identifier or an array
 * element faster than a literal vector, and the value is the same double: a segment's start is its parent's end
 * (P_End comes first), and the main channel's w the spec's (P_Seed_W). */
static void
write_array(FILE *f, const Bolt *b, const Spec *sp, const char *P, const char *name, int what)
{
	char out[8192], *p = out, w[64];
	size_t np = strlen(P), nw = 0;
	Vec last = vec(0, 0, 0);
	int i;

	zprintf(f, "#declare %s_%s = array[%d] {\n", P, name, b->nseg);
	/* a line at a time into out, which every 8 KiB goes out in one
	 * fwrite: a zprintf per line costs more than the line */
	for (i = 0; i < b->nseg; i++) {
		const Segment *s = &b->seg[i];
		switch (what) {
		case A_START:
			if (s->parent >= 0 && vec_eq(s->a, b->seg[s->parent].b))
				p = fmt_elem(p, P, "End", s->parent);
			else
				p = fmt_vec(p, s->a);
			break;
		case A_END: p = fmt_vec(p, s->b); break;
		case A_W:
			/* a branch's w changes along it (w > 0: no -0 to
			 * print apart from 0) */
			if (vec_eq(s->w, sp->w)) {
				memcpy(p, P, np);
				memcpy(p + np, "_Seed_W", 7);
				p += np + 7;
			} else {
				if (nw == 0 || !vec_eq(s->w, last))
					nw = (size_t)(fmt_vec(w, s->w) - w), last = s->w;
				memcpy(p, w, nw);
				p += nw;
			}
			break;
		case A_LIFE: p = fmt_g(p, s->life); break;
		case A_LEVEL: p = fmt_d(p, s->level); break;
		case A_POS: p = fmt_d(p, s->pos); break;
		case A_PARENT: p = fmt_d(p, s->parent); break;
		case A_AGE: p = fmt_d(p, s->age); break;
		}
		if (i + 1 < b->nseg)
			*p++ = ',';
		*p++ = '\n';
		if (p - out > (int)sizeof out - 128)
			fwrite(out, 1, (size_t)(p - out), f), p = out;
	}
	fwrite(out, 1, (size_t)(p - out), f);
	zprintf(f, "}\n");
}

/* The skeleton from the arrays, as the macro P_Skeleton(): built only
 * where a scene asks for it, as building it is a large part of the
 * include's parse, which a scene of the bolt alone need not pay.
 * Zap_Skeleton_Range in zap.inc loops over a run of segments, which
 * POV-Ray parses as fast as literal cylinders and which keeps 200 bytes a
 * segment out of the include. A segment clipped to nothing at the ground
 * would be a degenerate cylinder, which POV-Ray rejects, so the runs skip
 * those; its ends print alike exactly when the arrays' ends do. */
static void
write_skeleton(FILE *f, const Bolt *b, const char *P)
{
	int i, from = 0;

	zprintf(f, "#macro %s_Skeleton() %s {\n", P, b->nseg > 1 ? "union" : "object");
	for (i = 0; i <= b->nseg; i++) {
		if (i < b->nseg && !vec_prints_alike(b->seg[i].a, b->seg[i].b))
			continue;
		if (i > from)
			zprintf(f, "Zap_Skeleton_Range(%s_Start, %s_End, %s_W, %d, %d)\n", P, P, P, from, i);
		from = i + 1;
	}
	zprintf(f, "texture{Zap_Skeleton_Texture} no_shadow transform{%s_Place}\n} #end\n", P);
}

int
pov_write_bolt(FILE *f, const Bolt *b, const Spec *s, const char *P, int frame, const Pixel *px)
{
	char buf[128];
	unsigned long long id = bolt_id(b, s, frame, px);

	fputs("// File: generated by zap " ZAP_VERSION " from ", f);
	pov_write_text(f, s->file, 0);
	fprintf(f, ", seed %.0f\n", s->seed);
	zprintf(f, "// Description: a lightning bolt of %d segments in %d channels; every\n"
	           "// name below starts with %s_ (see the zap README, \"The include\").\n"
	           "// It needs zap.inc: POV-Ray's +L with the folder zap --library prints.\n",
	        b->nseg, b->nchan, P);
	/* read twice, the same include is skipped; another under the same
	 * prefix would be skipped silently, so it stops the parse */
	fprintf(f, "#ifdef (%s_Bolt_Inc_Temp)\n#if (strcmp(%s_Bolt_Id, \"%016llx\") != 0)\n"
	           "#error \"zap: a second bolt under the prefix %s: give each bolt its own, zap bolt --prefix NAME\"\n"
	           "#end\n#else\n", P, P, id, P);
	zprintf(f, "#declare %s_Bolt_Inc_Temp = version;\n#version 3.7;\n", P);
	fprintf(f, "#declare %s_Bolt_Id = \"%016llx\";\n", P, id);
	zprintf(f, "#include \"zap.inc\"\n\n");
	/* placed by the scene's P_Place, if it declares one (zap.inc) */
	zprintf(f, "#declare %s_Placed = (defined(%s_Place) ? true : false);\n"
	           "#ifndef (%s_Place) #declare %s_Place = transform { } #end\n"
	           "#declare %s_Place_F = function { transform { %s_Place } }\n"
	           "#declare %s_Place_Scale = Zap_Scale_Of(%s_Place_F);\n", P, P, P, P, P, P, P, P);
	zprintf(f, "#declare %s_Count = %d;\n", P, b->nseg);
	fprintf(f, "#declare %s_Seed = %.0f;\n", P, s->seed);
	fmt_vec(buf, b->lo);
	zprintf(f, "#declare %s_Min = %s;\n", P, buf);
	fmt_vec(buf, b->hi);
	zprintf(f, "#declare %s_Max = %s;\n", P, buf);
	fmt_vec(buf, s->seed_point);
	zprintf(f, "#declare %s_Seed_Point = %s;\n", P, buf);
	fmt_vec(buf, s->target);
	zprintf(f, "#declare %s_Target = %s;\n", P, buf);
	/* where the main channel ends, on conductor P_Struck or the ground (-1) */
	fmt_vec(buf, b->strike);
	zprintf(f, "#declare %s_Strike_Point = %s;\n#declare %s_Struck = %d;\n", P, buf, P, b->struck);
	zprintf(f, "#declare %s_Ground = " NUM ";\n", P, s->ground);
	fmt_vec(buf, s->up);
	zprintf(f, "#declare %s_Up = %s;\n", P, buf);
	/* a placed bolt's points in the scene; its box is its placed corners' */
	zprintf(f, "#if (%s_Placed)\n", P);
	zprintf(f, "  #local Zap_L = Zap_Place_Corner(%s_Min, %s_Max, %s_Place_F, 0);\n", P, P, P);
	zprintf(f, "  #declare %s_Max = Zap_Place_Corner(%s_Min, %s_Max, %s_Place_F, 1);\n", P, P, P, P);
	zprintf(f, "  #declare %s_Min = Zap_L;\n", P);
	zprintf(f, "  #declare %s_Seed_Point = %s_Place_F(%s_Seed_Point.x, %s_Seed_Point.y, %s_Seed_Point.z);\n", P, P, P, P, P);
	zprintf(f, "  #declare %s_Target = %s_Place_F(%s_Target.x, %s_Target.y, %s_Target.z);\n", P, P, P, P, P);
	zprintf(f, "  #declare %s_Strike_Point = %s_Place_F(%s_Strike_Point.x, %s_Strike_Point.y, %s_Strike_Point.z);\n", P,
	        P, P, P, P);
	zprintf(f, "  #local Zap_L = %s_Up * %s_Ground;\n", P, P);
	zprintf(f, "  #local Zap_L = %s_Place_F(Zap_L.x, Zap_L.y, Zap_L.z);\n", P);
	zprintf(f, "  #declare %s_Up = vnormalize(%s_Place_F(%s_Up.x, %s_Up.y, %s_Up.z) - %s_Place_F(0, 0, 0));\n", P, P, P,
	        P, P, P);
	zprintf(f, "  #declare %s_Ground = vdot(%s_Up, Zap_L);\n#end\n", P, P);
	fmt_vec(buf, s->m);
	zprintf(f, "#declare %s_M = %s;\n", P, buf);
	fmt_vec(buf, s->n);
	zprintf(f, "#declare %s_N = %s;\n", P, buf);
	fmt_vec(buf, s->glow_colour);
	zprintf(f, "#declare %s_G = rgb %s;\n", P, buf);
	zprintf(f, "#declare %s_Glow_Width = " NUM ";\n", P, s->glow_width);
	fprintf(f, "#declare %s_Frames = %.0f;\n", P, s->frames);
	zprintf(f, "#declare %s_Fps = " NUM ";\n", P, s->fps);
	zprintf(f, "#declare %s_Bolt_Frame = %d;\n", P, frame);
	fprintf(f, "#declare %s_Contact_Frame = %.0f;\n", P, s->leader_frames);
	zprintf(f, "#declare %s_Main_Intensity = " NUM ";\n", P, frame ? anim_main(s, frame) : 1.0);
	zprintf(f, "#declare %s_Branch_Intensity = " NUM ";\n", P, frame ? anim_branch(s, frame) : 1.0);
	fmt_vec(buf, s->w);
	zprintf(f, "#declare %s_Seed_W = %s;\n", P, buf);
	/* drawn for any view (render it with anti-aliasing), or prefiltered
	 * for one camera's pixels (render that camera without) */
	zprintf(f, "#declare %s_Prefiltered = %s;\n", P, px->on ? "true" : "false");
	if (px->on) {
		zprintf(f, "#declare %s_Prefilter_Width = %d;\n#declare %s_Prefilter_Height = %d;\n#declare %s_Camera =\n", P,
		        px->cam.width, P, px->cam.height, P);
		ref_write_pov_camera(f, &px->cam);
		zprintf(f, "#if (image_width != %d | image_height != %d)\n#warning \"zap: this bolt is prefiltered for "
		           "%dx%d pixels: render it at that size, or with anti-aliasing\"\n#end\n",
		        px->cam.width, px->cam.height, px->cam.width, px->cam.height);
		zprintf(f, "#if (%s_Placed)\n#warning \"zap: this bolt is prefiltered for a camera where zap grew it, and "
		           "placed elsewhere: give zap bolt that camera taken back through the placement\"\n#end\n", P);
	}
	fputc('\n', f);
	write_array(f, b, s, P, "End", A_END);
	write_array(f, b, s, P, "Start", A_START);
	write_array(f, b, s, P, "W", A_W);
	write_array(f, b, s, P, "Life", A_LIFE);
	write_array(f, b, s, P, "Level", A_LEVEL);
	write_array(f, b, s, P, "Position", A_POS);
	write_array(f, b, s, P, "Parent", A_PARENT);
	write_array(f, b, s, P, "Age", A_AGE);
	fputc('\n', f);
	write_skeleton(f, b, P);
	fputc('\n', f);
	if (shade_write(f, b, s, P, px) < 0)
		return -1;
	fputc('\n', f);
	if (light_write(f, b, s, P) < 0)
		return -1;
	zprintf(f, "\n#version %s_Bolt_Inc_Temp;\n#end\n", P);
	return 0;
}
