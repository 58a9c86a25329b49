/* Emissive-media shading; see shade.h and the README's "Shading". */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "shade.h"
#include "util.h"

#define PI 3.14159265358979323846
#define NUM "%.10g"
/* Neighbouring sections' containers meet at a shared joint; were their
 * spheres there the same, POV-Ray would see one surface and drop the
 * second container's media, and at 0.1% apart it still did. Every other
 * section is made 1% wider, which changes nothing inside: the densities
 * are zero at the old edge. */
#define ALTERNATE(k) ((k) % 2 ? 1.01 : 1.0)

/* rho(r) = -(1/pi) int_r^inf f'(d) / sqrt(d^2 - r^2) dd for f = exp(-d^n);
 * with d = sqrt(r^2 + s^2) this is (n/pi) int_0^inf q^(n-2) exp(-q^n) ds,
 * q = sqrt(r^2 + s^2), an integrand without the singularity. Simpson's
 * rule out to q^n = 60. */
static double
abel_inverse(double n, double r)
{
	double qmax = pow(60.0, 1.0 / n), smax, h, sum = 0;
	int k, m = 4096;

	if (r >= qmax)
		return 0;
	smax = sqrt(qmax * qmax - r * r);
	h = smax / m;
	for (k = 0; k <= m; k++) {
		double s = k * h, q = sqrt(r * r + s * s);
		double v = pow(q, n - 2) * exp(-pow(q, n));
		sum += v * (k == 0 || k == m ? 1 : k % 2 ? 4 : 2);
	}
	return n / PI * sum * h / 3;
}

void
shade_abel_table(double n, double *tab, double *extent, double *peak)
{
	double x = pow(log(1 / SHADE_EPS), 1 / n), step = x / (SHADE_TABLE - 1), top = 0;
	int k;

	for (k = 0; k < SHADE_TABLE; k++) {
		/* n < 2 is singular on the axis: take the first entry a
		 * quarter step out */
		double r = k == 0 && n < 2 ? step / 4 : k * step;
		tab[k] = abel_inverse(n, r);
		top = fmax(top, tab[k]);
	}
	for (k = 0; k < SHADE_TABLE; k++)
		tab[k] /= top;
	/* beyond the extent the density is zero: the lookup clamps there */
	tab[SHADE_TABLE - 1] = 0;
	*extent = x;
	*peak = top;
}

static double
comp(Vec v, int c)
{
	return c == 0 ? v.x : c == 1 ? v.y : v.z;
}

int
shade_groups(const Spec *s, int group[3])
{
	int c, d, n = 0;

	for (c = 0; c < 3; c++) {
		group[c] = -1;
		for (d = 0; d < c; d++)
			if (comp(s->w, c) == comp(s->w, d) && comp(s->n, c) == comp(s->n, d)) {
				group[c] = group[d];
				break;
			}
		if (group[c] < 0)
			group[c] = n++;
	}
	return n;
}

int
shade_sections(const Bolt *b, int *section, double *seclen)
{
	const Channel *m = &b->chan[0];
	double total = 0, arc = 0, len;
	int *root, i, k, n, nsec, used[SHADE_SECTIONS];

	for (i = m->first; i < m->first + m->count; i++)
		total += vec_len(vec_sub(b->seg[i].b, b->seg[i].a));
	nsec = m->count < SHADE_SECTIONS ? m->count : SHADE_SECTIONS;
	len = total / nsec;
	*seclen = len;
	root = malloc((size_t)b->nseg * sizeof *root);
	if (!root)
		return -1;
	for (i = 0; i < b->nseg; i++) {
		const Segment *g = &b->seg[i];
		if (g->level == 0) {
			double l = vec_len(vec_sub(g->b, g->a)), mid = arc + l / 2;
			int sec = len > 0 ? (int)(mid / len) : 0;
			section[i] = sec < nsec ? sec : nsec - 1;
			arc += l;
			root[i] = i;
		} else {
			root[i] = b->seg[g->parent].level == 0 ? g->parent : root[g->parent];
			section[i] = section[root[i]];
		}
	}
	free(root);
	/* a segment longer than a section can leave one empty: number the
	 * sections that hold segments consecutively */
	for (k = 0; k < nsec; k++)
		used[k] = -1;
	for (i = 0; i < b->nseg; i++)
		used[section[i]] = 0;
	for (k = 0, n = 0; k < nsec; k++)
		if (used[k] == 0)
			used[k] = n++;
	for (i = 0; i < b->nseg; i++)
		section[i] = used[section[i]];
	return n;
}

static void
vtext(char *buf, size_t n, Vec v)
{
	snprintf(buf, n, "<" NUM "," NUM "," NUM ">", v.x, v.y, v.z);
}

/* A capsule: the points within r of segment a-b. The start sphere is left
 * out where the previous capsule's end sphere covers it: coincident
 * surfaces in a merge lose the ray's entry, and with it the media. */
static void
capsule(FILE *f, Vec a, Vec b, double r, int start)
{
	char ta[96], tb[96];

	vtext(ta, sizeof ta, a);
	vtext(tb, sizeof tb, b);
	if (strcmp(ta, tb))
		fprintf(f, "cylinder{%s,%s," NUM "}", ta, tb, r);
	if (start)
		fprintf(f, "sphere{%s," NUM "}", ta, r);
	fprintf(f, "sphere{%s," NUM "}\n", tb, r);
}

/* Whether segment idx[i] needs its own start sphere: not when it follows
 * its parent in the list with a radius at most the parent's. */
static int
needs_start(const Bolt *b, const int *idx, int i)
{
	const Segment *g = &b->seg[idx[i]];

	return i == 0 || g->parent != idx[i - 1] || g->level != b->seg[g->parent].level ||
	       g->w.x > b->seg[g->parent].w.x;
}

/* The arguments T and D2 of the templates' segment functions for segment
 * a-b, in units of 1/k: k (p - m) . u as a linear form in x, y, z (m the
 * middle, u the unit direction) and k^2 |p - m|^2; returns the half
 * length H in the same units. */
static double
seg_args(FILE *f, Vec a, Vec b, double k)
{
	Vec d = vec_sub(b, a), m = vec_scale(vec_add(a, b), 0.5);
	double len = vec_len(d);
	Vec u = len > 0 ? vec_scale(d, k / len) : vec(0, k, 0);

	fprintf(f, NUM "*x+" NUM "*y+" NUM "*z-" NUM ",(", u.x, u.y, u.z, vec_dot(u, m));
	fprintf(f, "(x-" NUM ")*(x-" NUM ")+(y-" NUM ")*(y-" NUM ")+(z-" NUM ")*(z-" NUM "))*" NUM ",",
	        m.x, m.x, m.y, m.y, m.z, m.z, k * k);
	return len * k / 2;
}

/* A density's terms, each the part of one segment or chord a-b that is
 * zero beyond r of it. */
typedef struct {
	Vec a, b;
	double r;
} Span;

typedef void TermFn(FILE *f, int k, const void *ctx);

/* Write terms 0..n-1 in clusters of about sqrt(n) consecutive terms, each
 * behind a test of its bounding sphere: select() skips the clusters a
 * sample point is out of reach of, so a sample costs about the terms near
 * it instead of all of them. */
static void
write_clusters(FILE *f, const Span *sp, int n, TermFn *term, const void *ctx)
{
	int size = (int)ceil(sqrt((double)n)), i, k;

	for (i = 0; i < n; i += size) {
		int end = i + size < n ? i + size : n;
		Vec lo = sp[i].a, hi = sp[i].a, c;
		double R = 0;

		for (k = i; k < end; k++) {
			lo = vec_min(lo, vec_min(sp[k].a, sp[k].b));
			hi = vec_max(hi, vec_max(sp[k].a, sp[k].b));
		}
		c = vec_scale(vec_add(lo, hi), 0.5);
		for (k = i; k < end; k++)
			R = fmax(R, fmax(vec_len(vec_sub(sp[k].a, c)), vec_len(vec_sub(sp[k].b, c))) + sp[k].r);
		R *= 1.0001;
		fprintf(f, "+select((x-" NUM ")*(x-" NUM ")+(y-" NUM ")*(y-" NUM ")+(z-" NUM ")*(z-" NUM ")-" NUM ",0\n",
		        c.x, c.x, c.y, c.y, c.z, c.z, R * R);
		for (k = i; k < end; k++)
			term(f, k, ctx);
		fprintf(f, ",0)\n");
	}
}

static double
width_scale(const Segment *g, const Spec *s)
{
	return g->w.x / s->w.x;
}

typedef struct {
	const Bolt *b;
	const Spec *s;
	const char *P;
	const int *idx;
	int g;
	double D, wc, extent;
} ChannelTerms;

static void
channel_term(FILE *f, int k, const void *ctx)
{
	const ChannelTerms *t = ctx;
	const Segment *sg = &t->b->seg[t->idx[k]];
	double sc = width_scale(sg, t->s);

	/* distances in units of the segment's profile extent */
	fprintf(f, "+" NUM "*%s_Term_%d(", sg->bright / sc / t->D, t->P, t->g);
	fprintf(f, NUM ")\n", seg_args(f, sg->a, sg->b, 1 / (sc * t->wc * t->extent)));
}

/* Eq. (1) for one section and one channel group c: the density is
 * sum_i (1/s_i) rho_c(d_i / (s_i w_c)), s_i the segment's width scale,
 * divided by its bound D so that POV-Ray's function stays in [0, 1]; the
 * emission carries D back. The container is the merge of the segments'
 * capsules, just wide enough for group c's profile: POV-Ray samples each
 * interval between container walls evenly, and a profile that fills its
 * interval is sampled finely enough. */
static void
write_channel(FILE *f, const Bolt *b, const Spec *s, const char *P, const int *idx, int n,
              int g, const int group[3], double extent, double peak, double grow, Span *sp)
{
	double D = 0, wc = 0;
	int c, i;
	ChannelTerms t;

	for (c = 0; c < 3; c++)
		if (group[c] == g)
			wc = comp(s->w, c);
	for (i = 0; i < n; i++)
		D += b->seg[idx[i]].bright / width_scale(&b->seg[idx[i]], s);
	if (D <= 0)
		return;
	fprintf(f, "merge{\n");
	for (i = 0; i < n; i++) {
		const Segment *sg = &b->seg[idx[i]];
		capsule(f, sg->a, sg->b, width_scale(sg, s) * wc * extent * grow, needs_start(b, idx, i));
	}
	fprintf(f, "Zap_Container()\ninterior{media{emission %s_Channel_Color*<", P);
	for (c = 0; c < 3; c++)
		fprintf(f, "%s" NUM, c ? "," : "", group[c] == g ? peak / wc * D : 0.0);
	fprintf(f, "> Zap_Channel_Media()\ndensity{function{0\n");
	for (i = 0; i < n; i++) {
		const Segment *sg = &b->seg[idx[i]];
		sp[i].a = sg->a;
		sp[i].b = sg->b;
		sp[i].r = width_scale(sg, s) * wc * extent;
	}
	t.b = b, t.s = s, t.P = P, t.idx = idx, t.g = g, t.D = D, t.wc = wc, t.extent = extent;
	write_clusters(f, sp, n, channel_term, &t);
	fprintf(f, "}}}}}\n");
}

typedef struct {
	int first, last;     /* segment indices, consecutive in one channel */
	Vec a, b;            /* chord */
	double weight;       /* the weight at the chord's middle */
	double slope;        /* B: the weight's relative change per glow width */
	double peak;         /* the largest value of the piece's density */
} Piece;

/* Cut a section's segments into glow pieces: runs of one channel until the
 * chord reaches W/2 (at W the chords strayed from the segments enough to
 * shift the glow by 3% at W from the channel). A run of n short segments
 * sums to the line integral of their Gaussians plus one segment's Gaussian
 * more (each segment's distance is flat along it), so its weight per unit
 * length is l (n / C + 1 / (W sqrt(pi))), with l taken linear from the
 * first segment's life at its middle to the last's. */
static int
glow_pieces(const Bolt *b, const int *idx, int n, double W, Piece *pc)
{
	int i = 0, np = 0;

	while (i < n) {
		Piece *p = &pc[np++];
		int j = i, cnt;
		double C, h, lf, ll, lm;

		while (j + 1 < n && b->seg[idx[j + 1]].parent == idx[j] &&
		       b->seg[idx[j + 1]].channel == b->seg[idx[j]].channel &&
		       vec_len(vec_sub(b->seg[idx[j]].b, b->seg[idx[i]].a)) < W / 2)
			j++;
		p->first = i;
		p->last = j;
		p->a = b->seg[idx[i]].a;
		p->b = b->seg[idx[j]].b;
		lf = b->seg[idx[i]].life * b->seg[idx[i]].bright;
		ll = b->seg[idx[j]].life * b->seg[idx[j]].bright;
		cnt = j - i + 1;
		i = j + 1;
		if (cnt == 1) {
			p->weight = lf / (W * sqrt(PI));
			p->slope = 0;
			p->peak = 1;
			continue;
		}
		C = fmax(vec_len(vec_sub(p->b, p->a)), 1e-12);
		h = C / (2 * cnt);                        /* half a segment */
		lm = (lf + ll) / 2;
		p->weight = lm * (cnt / C + 1 / (W * sqrt(PI)));
		/* life per glow width, from the first segment's middle to the last's */
		p->slope = lm > 0 ? (ll - lf) / (C - 2 * h) * W / lm : 0;
		p->peak = 1 + fabs(p->slope) * C / (2 * W);
	}
	return np;
}

typedef struct {
	const Piece *pc;
	double total, W, reach;
} GlowTerms;

static void
glow_term(FILE *f, int k, const void *ctx)
{
	const GlowTerms *t = ctx;
	const Piece *p = &t->pc[k];

	if (p->first == p->last) {
		fprintf(f, "+" NUM "*Zap_Glow_Segment(", p->weight / t->total);
		fprintf(f, NUM "," NUM ")\n", seg_args(f, p->a, p->b, 1 / t->W), t->reach);
	} else {
		fprintf(f, "+" NUM "*Zap_Glow_Piece(", p->weight / t->total);
		fprintf(f, NUM "," NUM "," NUM ")\n", seg_args(f, p->a, p->b, 1 / t->W), p->slope, t->reach);
	}
}

/* Eq. (3) for one section. A piece of one segment is its own capsule with
 * the Gaussian density exp(-(r/W)^2) / (W sqrt(pi)), whose line integrals
 * are exactly eq. (3). A piece of several short segments is the paper's sum
 * as a line integral: the segments' Gaussians convolved along the chord
 * with their life (Zap_Glow_Piece in templates/zap.inc). */
static void
write_glow(FILE *f, const Bolt *b, const Spec *s, const char *P, const int *idx, int n, Piece *pc,
           int *owner, double grow, Span *sp)
{
	GlowTerms t;
	double W = s->glow_width, reach = sqrt(log(1 / SHADE_EPS)), ext = reach * W, total = 0;
	int np = glow_pieces(b, idx, n, W, pc), k, i;

	for (k = 0; k < np; k++)
		total += pc[k].weight * pc[k].peak;
	if (total <= 0)
		return;
	/* the density depends on the chord alone, so capsules of radius ext
	 * around the chords hold it; a piece that continues the piece
	 * ending at its start shares that piece's end sphere */
	for (k = 0; k < np; k++)
		for (i = pc[k].first; i <= pc[k].last; i++)
			owner[idx[i]] = k;
	fprintf(f, "merge{\n");
	for (k = 0; k < np; k++) {
		int par = b->seg[idx[pc[k].first]].parent;
		int shared = par >= 0 && owner[par] >= 0 && idx[pc[owner[par]].last] == par;
		capsule(f, pc[k].a, pc[k].b, ext * grow, !shared);
	}
	for (i = 0; i < n; i++)
		owner[idx[i]] = -1;
	fprintf(f, "Zap_Container()\ninterior{media{emission %s_Glow_Color*" NUM " Zap_Glow_Media()\n"
	           "density{function{max(0,0\n", P, total);
	for (k = 0; k < np; k++) {
		sp[k].a = pc[k].a;
		sp[k].b = pc[k].b;
		sp[k].r = ext;
	}
	t.pc = pc, t.total = total, t.W = W, t.reach = reach;
	write_clusters(f, sp, np, glow_term, &t);
	fprintf(f, ")}}}}}\n");
}

int
shade_write(FILE *f, const Bolt *b, const Spec *s, const char *P)
{
	double tab[SHADE_TABLE], extent[3], peak[3];
	int group[3], ngroups = shade_groups(s, group), c, g, k, sec;
	int *section = malloc((size_t)b->nseg * sizeof *section);
	int *idx = malloc((size_t)b->nseg * sizeof *idx);
	Piece *pc = malloc((size_t)b->nseg * sizeof *pc);
	int *owner = malloc((size_t)b->nseg * sizeof *owner);
	Span *sp = malloc((size_t)b->nseg * sizeof *sp);
	int nsec, nglow, per;
	double seclen;
	char buf[96];

	if (!section || !idx || !pc || !owner || !sp || (nsec = shade_sections(b, section, &seclen)) < 0) {
		warnf("out of memory writing the shading");
		free(section), free(idx), free(pc), free(owner), free(sp);
		return -1;
	}
	for (k = 0; k < b->nseg; k++)
		owner[k] = -1;
	vtext(buf, sizeof buf, s->m);
	fprintf(f, "#ifndef (%s_Channel_Color) #declare %s_Channel_Color = rgb %s; #end\n", P, P, buf);
	vtext(buf, sizeof buf, s->glow_colour);
	fprintf(f, "#ifndef (%s_Glow_Color) #declare %s_Glow_Color = rgb %s; #end\n", P, P, buf);
	for (g = 0; g < ngroups; g++) {
		for (c = 0; group[c] != g; c++)
			;
		shade_abel_table(comp(s->n, c), tab, &extent[g], &peak[g]);
		fprintf(f, "// inverse Abel transform of exp(-x^" NUM "), x from 0 to " NUM "\n",
		        comp(s->n, c), extent[g]);
		fprintf(f, "#declare %s_Rho_%d = function{pigment{function{min(max(x,0),0.99999)}color_map{\n", P, g);
		for (k = 0; k < SHADE_TABLE; k++)
			fprintf(f, "[" NUM " rgb " NUM "]%s", (double)k / (SHADE_TABLE - 1), tab[k],
			        k % 4 == 3 ? "\n" : "");
		fprintf(f, "}}}\n");
		/* one segment's term, zero without a lookup beyond the extent */
		fprintf(f, "#declare %s_Term_%d = function(T,D2,H){select(D2-(H+1)*(H+1),"
		           "%s_Rho_%d(Zap_Seg_Dist(T,D2,H),0,0).red,0)}\n", P, g, P, g);
	}
	fprintf(f, "#declare %s_Channel = %s{\n", P, nsec * ngroups > 1 ? "union" : "object");
	for (sec = 0; sec < nsec; sec++) {
		int n = 0, i;
		for (i = 0; i < b->nseg; i++)
			if (section[i] == sec)
				idx[n++] = i;
		for (g = 0; g < ngroups; g++)
			write_channel(f, b, s, P, idx, n, g, group, extent[g], peak[g], ALTERNATE(sec), sp);
	}
	/* glow sections span several channel sections: the glow is wide and
	 * smooth, and fewer, longer containers cut the rays into fewer
	 * intervals */
	per = (int)ceil(2 * sqrt(log(1 / SHADE_EPS)) * s->glow_width / seclen);
	per = per < 1 ? 1 : per;
	nglow = (nsec + per - 1) / per;
	fprintf(f, "}\n#declare %s_Glow = %s{\n", P, nglow > 1 ? "union" : "object");
	for (sec = 0; sec < nglow; sec++) {
		int n = 0, i;
		for (i = 0; i < b->nseg; i++)
			if (section[i] / per == sec)
				idx[n++] = i;
		write_glow(f, b, s, P, idx, n, pc, owner, ALTERNATE(sec), sp);
	}
	fprintf(f, "}\n#declare %s_Bolt = union{object{%s_Channel} object{%s_Glow}}\n", P, P, P);
	free(section);
	free(idx);
	free(pc);
	free(owner);
	free(sp);
	return 0;
}
