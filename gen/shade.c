/* Emissive-media shading; see shade.h and the README's "Shading".
 *
 * POV-Ray adds up emission x the integral of density along a ray, and
 * overlapping media add, so densities whose line integrals are eq. (1)
 * and eq. (3) give the paper's sum over segments. How they are written:
 * - The channel: around segment i, rho(r / w_i) / w_i, rho the inverse
 *   Abel transform of exp(-x^n) (profile.c), as a density map of the
 *   distance to the segment (a capsule), entries where the profile
 *   bends. Colour channels with the same w and n share a group.
 * - The glow: one segment's is a Gaussian capsule; a run of segments
 *   shorter than W/2 is one capsule along it plus a ball for each
 *   step's joints (their sum, exactly, on a straight run), the pieces
 *   meeting at mitred planes; a run of segments under W/12 is balls
 *   alone, each with its step's share of the capsule's mass and second
 *   moments. glow_sum = channel is balls only.
 * - Terms are placed copies of template densities (no per-segment
 *   function: POV-Ray's one pool of function constants is searched
 *   linearly and fills at 2^20). A channel term's half length falls into
 *   a class, the powers of SHADE_CLASS, and its frame stretches the
 *   class's capsule to its own length.
 * - A container's density is a density_map over SHADE_SLABS slabs of its
 *   longest axis, each entry the average of the terms reaching into it
 *   (cut into cells past SHADE_CELL terms), so a sample costs the terms
 *   near it; entries k/128 are exact, so POV-Ray evaluates one entry.
 * - POV-Ray crashed past about 150 containers on a ray and takes 256
 *   media intervals: the main channel is cut into SHADE_SECTIONS
 *   sections, each a merge of capsules per channel group, and the glow a
 *   container per run of sections; merges past SHADE_BOUND capsules are
 *   bounded groups.
 * - method 2, jitter 0 samples evenly and exactly. Where media overlap,
 *   POV-Ray samples with the settings of the one with the most
 *   intervals, so the channel's are 2 x 10 (more for n above 10 or
 *   below 2: channel_samples) and the glow's 1 x 6.
 * - Coincident sphere surfaces drop media behind them: radii are kept
 *   apart (below). */
#define _POSIX_C_SOURCE 200809L  /* sysconf */
#include <limits.h>
#include <math.h>
#include <pthread.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "fmt.h"
#include "msg.h"
#include "pixel.h"
#include "shade.h"

#define NUM "%g"  /* zprintf's: as printf's %.10g */
/* Containers that meet at a joint (a section's channel groups, and
 * neighbouring sections) have spheres there with one centre; POV-Ray
 * skips a surface it meets within 1e-4 units of the last one
 * (MIN_ISECT_DEPTH), and with it the media behind, so those radii must
 * differ. A capsule's radius is rounded up to the grid of its container's
 * turn t = 0 .. 7, the powers of 1.01^8 times 1.01^t: radii of different
 * turns differ by 1% at least. The densities are zero past the old
 * radius, so nothing inside changes. Sections alternate, sections two
 * apart differ by 2% (where two alike spheres were, a ray midway between
 * them crossed both at one point and lost a segment), and a section's
 * groups take turns 3 apart. A fixed 1% more a section left neighbours
 * as close as the capsules' own radii fell: 0.006% in make verify's
 * case 9301, which lost 2% of its light. */
#define TURN(sec, g) (((sec) + 3 * (g)) % 8)
#define TURN_STEP 1.01
/* A glow run whose segments are all at most W/12 long (Figure 4's are
 * W/15 at most) carries its own capsule in its joints' balls: that
 * capsule is under 4.5% of its glow, so the balls' softer ends err by
 * under 2.5% there. Its own pieces are
 * function patterns, which POV-Ray evaluates in its VM at several times a
 * ball's cost. */
#define SHADE_FOLD (1.0 / 12)

int
shade_groups(const Spec *s, int group[3])
{
	int c, d, n = 0;

	for (c = 0; c < 3; c++) {
		group[c] = -1;
		for (d = 0; d < c; d++)
			if (vec_comp(s->w, c) == vec_comp(s->w, d) && vec_comp(s->n, c) == vec_comp(s->n, d)) {
				group[c] = group[d];
				break;
			}
		if (group[c] < 0)
			group[c] = n++;
	}
	return n;
}

int
shade_sections(const Bolt *b, double min_len, int *section, double *seclen)
{
	const Channel *m = &b->chan[0];
	double total = 0, arc = 0, len;
	int *root, i, k, n, nsec, used[SHADE_SECTIONS];

	for (i = m->first; i < m->first + m->count; i++)
		total += vec_len(vec_sub(b->seg[i].b, b->seg[i].a));
	nsec = m->count < SHADE_SECTIONS ? m->count : SHADE_SECTIONS;
	if (min_len > 0 && total / nsec < min_len)
		nsec = total < min_len ? 1 : (int)(total / min_len);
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

/* The entries of a density map of a profile, its last at the clamp,
 * 0.99999, where POV-Ray finds it without a search. ball not NULL: t on
 * [0, 0.5) and ball times scale on [0.5, 1), a capsule's cylinder and
 * its half balls (class_templates). */
static void
table(FILE *f, const ProfileTable *t, const ProfileTable *ball, double scale)
{
	int h, k, halves = ball ? 2 : 1;

	for (h = 0; h < halves; h++) {
		const ProfileTable *p = h ? ball : t;
		for (k = 0; k < p->n; k++)
			zprintf(f, "[" NUM " rgb " NUM "]%s", (h + (k < p->n - 1 ? p->u[k] : 0.99999)) / halves,
			        p->v[k] * (h ? scale : 1), k % 4 == 3 ? "\n" : "");
	}
	zprintf(f, "}\n");
}

/* The integral of u^m t(u) over [0, 1], t linear between its entries
 * (Simpson's rule, exact for m up to 2). */
static double
table_moment(const ProfileTable *t, int m)
{
	double sum = 0;
	int k;

	for (k = 0; k + 1 < t->n; k++) {
		double a = t->u[k], b = t->u[k + 1], c = (a + b) / 2, vc = (t->v[k] + t->v[k + 1]) / 2;
		sum += (b - a) / 6 * (pow(a, m) * t->v[k] + 4 * pow(c, m) * vc + pow(b, m) * t->v[k + 1]);
	}
	return sum;
}

/* A point of a container: v, which is segment k's start where ref is
 * 2k, its end where ref is 2k + 1, and neither where ref is -1. */
typedef struct {
	Vec v;
	int ref;
} Joint;

/* j as POV-Ray reads it: P_Start[k] or P_End[k], which POV-Ray parses
 * faster than the literal vector, or the literal. */
static void
joint_text(char *buf, const char *P, Joint j)
{
	if (j.ref < 0)
		fmt_vec(buf, j.v);
	else
		*fmt_elem(buf, P, j.ref % 2 ? "End" : "Start", j.ref / 2) = 0;
}

/* A capsule: the points within r of segment a-b (a ball where a is b:
 * where they print alike, as POV-Ray reads them), with its start and
 * end spheres where start and end say (balls_apart). */
static void
capsule(FILE *f, const char *P, Joint a, Joint b, double r, int start, int end)
{
	char ta[96], tb[96];

	joint_text(ta, P, a);
	joint_text(tb, P, b);
	if (!vec_prints_alike(a.v, b.v)) {
		zprintf(f, "cylinder{%s,%s," NUM "}", ta, tb, r);
		if (start)
			zprintf(f, "sphere{%s," NUM "}", ta, r);
	}
	if (end)
		zprintf(f, "sphere{%s," NUM "}", tb, r);
	zprintf(f, "\n");
}

/* One term of a density: the #local P_E_k, its weight and its box. */
typedef struct {
	Vec lo, hi;
	double w;
	double r;            /* its container capsule's radius */
} Entry;

/* r rounded up to turn t's grid, TURN_STEP^(8 m + t). */
static double
on_turn(double r, int t)
{
	double m = ceil((log(r) / log(TURN_STEP) - t) / 8 - 1e-9);

	return pow(TURN_STEP, 8 * m + t);
}

/* A container: capsules around links pt[2k]-pt[2k+1] of radius e[k].r,
 * start[k] whether link k needs its start sphere. A link that continues
 * the one before (no start sphere, its start that one's end) joins its
 * capsule while the joints stay within SHADE_STRAY of the capsule's
 * radius from its axis, the radius growing by their distance: POV-Ray
 * tests a ray against every piece of a merge and every hit against every
 * other piece, so fewer pieces cost far less. A capsule cut at SHADE_CHAIN
 * links ends inside the next, which starts one link back: two end discs
 * in one plane would be coincident surfaces. The capsule from link i
 * ends at link *j; its radius before the turn's rounding is *r; returns
 * the next capsule's first link. */
static int
next_capsule(const Joint *pt, const Entry *e, const int *start, int n, int i, int *j, double *r)
{
	double R = e[i].r, stray = 0, m;
	int k, cut;

	for (*j = i, cut = 0; *j + 1 < n && !start[*j + 1] && vec_eq(pt[2 * *j + 2].v, pt[2 * *j + 1].v); ++*j) {
		if (*j + 1 - i >= SHADE_CHAIN) {
			cut = 1;
			break;
		}
		for (k = i, m = 0; k <= *j; k++)
			m = fmax(m, sqrt(vec_seg_dist2(pt[2 * k + 1].v, pt[2 * i].v, pt[2 * *j + 3].v)));
		if (m > SHADE_STRAY * fmax(R, e[*j + 1].r))
			break;
		R = fmax(R, e[*j + 1].r);
		stray = m;
	}
	*r = R + stray;
	return cut ? *j : *j + 1;
}

/* A container capsule: links i to j, radius r on its turn; s and e
 * whether it writes its start and end spheres. */
typedef struct {
	int i, j;
	double r;
	int s, e;
} Capsule;

/* A sphere of a container: capsule k's start (end 0) or end sphere,
 * its centre as POV-Ray reads it. */
typedef struct {
	char at[64];
	double r;
	int k, end;
} Ball;

static int
ball_cmp(const void *pa, const void *pb)
{
	const Ball *a = pa, *b = pb;
	int d = strcmp(a->at, b->at);

	if (d)
		return d;
	if (a->r != b->r)
		return a->r > b->r ? -1 : 1;
	if (a->k != b->k)
		return a->k < b->k ? -1 : 1;
	return a->end - b->end;
}

/* Of capsules c[0..n-1]'s spheres at one centre, only the widest (the
 * first of equals) is written: two coincident sphere surfaces in one
 * merge drop the media along rays through them (make verify's case
 * 12016: a branch's start sphere on its parent run's end sphere, and one
 * glow container dark on most rays). Returns -1 out of memory. */
static int
balls_apart(const Joint *pt, Capsule *c, int n)
{
	Ball *b = malloc((size_t)(2 * n + 1) * sizeof *b);
	int k, m = 0;

	if (!b)
		return -1;
	for (k = 0; k < n; k++) {
		if (c[k].s) {
			fmt_vec(b[m].at, pt[2 * c[k].i].v);
			b[m].r = c[k].r, b[m].k = k, b[m++].end = 0;
		}
		fmt_vec(b[m].at, pt[2 * c[k].j + 1].v);
		b[m].r = c[k].r, b[m].k = k, b[m++].end = 1;
	}
	qsort(b, (size_t)m, sizeof *b, ball_cmp);
	for (k = 1; k < m; k++)
		if (strcmp(b[k].at, b[k - 1].at) == 0) {
			if (b[k].end)
				c[b[k].k].e = 0;
			else
				c[b[k].k].s = 0;
		}
	free(b);
	return 0;
}

/* Capsules c[0..n-1]; more than SHADE_BOUND in at most SHADE_BOUND
 * groups of ceil(n / groups) (the last the rest), each the intersection
 * of its box and the merge of its own, bounded by the box. A merge tests
 * a ray against every piece and each hit against every other piece: a
 * group costs its pieces only where the ray meets its box, and a point
 * outside the box the box alone. The box is 0.1% of r, and at least
 * 2e-9 of its farthest coordinate, wider than the capsules, so that no
 * rounding of the printed corners and points (10 digits) cuts into them. */
static void
write_group(FILE *f, const char *P, const Joint *pt, const Capsule *c, int n)
{
	int g, k, m, per;

	if (n <= SHADE_BOUND) {
		for (k = 0; k < n; k++)
			capsule(f, P, pt[2 * c[k].i], pt[2 * c[k].j + 1], c[k].r, c[k].s, c[k].e);
		return;
	}
	m = (n + SHADE_BOUND - 1) / SHADE_BOUND;
	m = m < SHADE_BOUND ? m : SHADE_BOUND;
	per = (n + m - 1) / m;
	for (g = 0; g < n; g += per) {
		Vec lo = vec(HUGE_VAL, HUGE_VAL, HUGE_VAL), hi = vec(-HUGE_VAL, -HUGE_VAL, -HUGE_VAL);
		char a[64], b[64];
		int end = g + per < n ? g + per : n;
		for (k = g; k < end; k++) {
			Vec a0 = pt[2 * c[k].i].v, a1 = pt[2 * c[k].j + 1].v;
			double far = fmax(fmax(fmax(fabs(a0.x), fabs(a0.y)), fmax(fabs(a0.z), fabs(a1.x))),
			                  fmax(fabs(a1.y), fabs(a1.z)));
			double r = fmax(c[k].r * 1.001, c[k].r + 2e-9 * far);
			lo = vec_min(lo, vec_sub(vec_min(a0, a1), vec(r, r, r)));
			hi = vec_max(hi, vec_add(vec_max(a0, a1), vec(r, r, r)));
		}
		fmt_vec(a, lo);
		fmt_vec(b, hi);
		zprintf(f, "intersection{box{%s,%s}merge{\n", a, b);
		write_group(f, P, pt, c + g, end - g);
		zprintf(f, "}bounded_by{box{%s,%s}}}\n", a, b);
	}
}

/* The container's capsules (next_capsule), grouped (write_group).
 * Returns -1 out of memory. */
static int
write_capsules(FILE *f, const char *P, const Joint *pt, const Entry *e, const int *start, int n, int turn)
{
	Capsule *c = malloc((size_t)(n > 0 ? n : 1) * sizeof *c);
	int i, m = 0;

	if (!c) {
		warnf("out of memory writing the shading");
		return -1;
	}
	for (i = 0; i < n; m++) {
		c[m].i = i;
		i = next_capsule(pt, e, start, n, i, &c[m].j, &c[m].r);
		c[m].r = on_turn(c[m].r, turn);
		c[m].s = start[c[m].i] && !vec_prints_alike(pt[2 * c[m].i].v, pt[2 * c[m].j + 1].v);
		c[m].e = 1;
	}
	if (balls_apart(pt, c, m) < 0) {
		free(c);
		warnf("out of memory writing the shading");
		return -1;
	}
	write_group(f, P, pt, c, m);
	free(c);
	return 0;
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

/* A literal matrix placing a template density: its x, y and z axes go to
 * ex, ey and ez, its origin to o. */
static void
matrix(FILE *f, Vec ex, Vec ey, Vec ez, Vec o)
{
	zprintf(f, "matrix<" NUM "," NUM "," NUM "," NUM "," NUM "," NUM "," NUM "," NUM "," NUM "," NUM "," NUM "," NUM ">",
	        ex.x, ex.y, ex.z, ey.x, ey.y, ey.z, ez.x, ez.y, ez.z, o.x, o.y, o.z);
}

/* Two unit vectors that make u (a unit vector) a right-handed frame. */
static void
frame(Vec u, Vec *e1, Vec *e2)
{
	Vec h = fabs(u.x) < 0.6 ? vec(1, 0, 0) : fabs(u.y) < 0.6 ? vec(0, 1, 0) : vec(0, 0, 1);

	*e1 = vec_unit(vec_cross(h, u));
	*e2 = vec_cross(u, *e1);
}

/* Term or frame k's name (what "E" or "T"): P_E_k, or with arr the
 * element P_E[k]. POV-Ray keeps a scope's names in 257 hash chains, so
 * thousands of names in one section lengthen the search for every name
 * it reads; below that, an element's index costs more than it saves. */
static char *
term_name(char *p, const char *P, const char *what, int k, int arr)
{
	size_t np = strlen(P);

	if (arr)
		return fmt_elem(p, P, what, k);
	memcpy(p, P, np);
	p += np;
	*p++ = '_';
	*p++ = *what;
	*p++ = '_';
	return fmt_d(p, k);
}

/* Segment a-b's frame as #local P_T_k (term_name): a transform taking
 * the unit of its templates, R, to the world, with y along the segment
 * and stretched along it by st, its origin at the segment's middle, or
 * at its start where that is array element P_Start[start] (start >= 0:
 * POV-Ray parses the element in half the time of the literal point).
 * Returns the segment's half length in that unit. The templates it
 * places are round about y, so the frame need not say where x goes:
 * rotating x by ax (about x), then z by az (about z), takes y to
 * (-cos ax sin az, cos ax cos az, sin ax), and 9 numbers, most of them 1
 * or 0, parse faster than a 12-number matrix. */
static double
seg_frame(FILE *f, const char *P, int k, Vec a, Vec b, double R, double st, int start, int arr)
{
	Vec d = vec_sub(b, a), u, m = vec_scale(vec_add(a, b), 0.5);
	double len = vec_len(d), ax, az;
	char t[64];

	u = len > 0 ? vec_scale(d, 1 / len) : vec(0, 1, 0);
	ax = atan2(u.z, hypot(u.x, u.y)) * 180 / PI;
	az = atan2(-u.x, u.y) * 180 / PI;
	*term_name(t, P, "T", k, arr) = 0;
	zprintf(f, "#local %s = transform{scale<" NUM "," NUM "," NUM "> rotate<" NUM ",0," NUM "> translate", t, R,
	        R * st, R, ax, az);
	if (start >= 0) {
		*fmt_elem(t, P, "Start", start) = 0;
		zprintf(f, " %s}\n", t);
	} else
		zprintf(f, "<" NUM "," NUM "," NUM ">}\n", m.x, m.y, m.z);
	return len / (2 * R);
}

/* The segment of frame P_T_k and half length h as #local P_E_k, the
 * average of its copies of the templates P_Body<t>, P_Cap<t> and
 * P_Cap0<t> (see templates()): the cylinder between its ends and the half
 * balls beyond them, which together are f(d), d the distance to the
 * segment and f the templates' profile (the glow's long segments; a
 * channel term is one capsule, write_channel). The frame transforms the
 * average, and with it its entries: one transform to parse, not one per
 * copy. A segment of no length is its two half balls. Sets e's box
 * from the segment a-b and the templates' reach r; returns the number of
 * copies, by which e's weight is to be multiplied so that the average
 * sums. */
static int
seg_copies(FILE *f, const char *P, const char *t, int k, double h, Vec a, Vec b, double r, Entry *e)
{
	char hs[32];

	*fmt_g(hs, h) = 0;
	zprintf(f, "#local %s_E_%d = density{average density_map{", P, k);
	if (h > 0)
		zprintf(f, "[1 %s_Body%s scale<1,%s,1>]", P, t, hs);
	zprintf(f, "[1 %s_Cap%s translate %s*y][1 %s_Cap0%s translate -%s*y]} transform %s_T_%d}\n", P, t, hs, P, t,
	        hs, P, k);
	e->lo = vec_sub(vec_min(a, b), vec(r, r, r));
	e->hi = vec_add(vec_max(a, b), vec(r, r, r));
	return h > 0 ? 3 : 2;
}

/* A term's entry in an average, "[w P_E_k]", made once for the five or
 * so slabs that list it; its length is in its last byte. */
typedef char Term[64];

static void
term_text(Term t, const char *P, int k, double w, int arr)
{
	char *p = t;

	*p++ = '[';
	p = fmt_g(p, w);
	*p++ = ' ';
	p = term_name(p, P, "E", k, arr);
	*p++ = ']';
	t[63] = (char)(p - t);
}

/* The entries of an average of P_E_in[0..m-1], each weighing its w (its
 * text txt[in[i]]): at most SHADE_PER_MAP of them, as a map holds at most
 * 256 entries, so past that averages of averages, each weighing its
 * total. Returns the total. */
static double
write_average(FILE *f, const int *in, int m, const Entry *e, Term *txt)
{
	double sum = 0, t;
	int i, j, per, end;

	if (m <= SHADE_PER_MAP) {
		char line[4096];
		size_t n = 0;
		for (i = 0; i < m; i++) {
			memcpy(line + n, txt[in[i]], (size_t)txt[in[i]][63]);
			n += (size_t)txt[in[i]][63];
			if (i % 8 == 7)
				line[n++] = '\n';
			if (n > sizeof line - sizeof *txt - 1)
				fwrite(line, 1, n, f), n = 0;
			sum += e[in[i]].w;
		}
		fwrite(line, 1, n, f);
		return sum;
	}
	per = (m + SHADE_PER_MAP - 1) / SHADE_PER_MAP;
	for (j = 0; j < m; j += per) {
		end = j + per < m ? j + per : m;
		for (t = 0, i = j; i < end; i++)
			t += e[in[i]].w;
		zprintf(f, "[" NUM " average density_map{\n", t);
		write_average(f, in + j, end - j, e, txt);
		zprintf(f, "}]\n");
		sum += t;
	}
	return sum;
}

/* How a density finds its terms: slab k of n along axis, from lo over
 * span, is the average #local P_Slab_k; total is the terms' weight. */
typedef struct {
	int axis, n;
	double lo, span, total;
} Slabs;

/* Slab k's ends along the axis, s0 = slab_edge(k) and s1 = slab_edge(k + 1). */
static double
slab_edge(const Slabs *sl, int k)
{
	return sl->lo + sl->span * k / sl->n;
}

/* The first slab with lo <= s1, the last with s0 <= hi (from the
 * quotient, then checked against the edges themselves, which grow with
 * k); an empty range where none is. */
static int
slab_first(const Slabs *sl, double lo)
{
	int k = (int)fmax(fmin(floor((lo - sl->lo) / sl->span * sl->n), sl->n), 0);

	while (k > 0 && lo <= slab_edge(sl, k))
		k--;
	while (k < sl->n && lo > slab_edge(sl, k + 1))
		k++;
	return k;
}

static int
slab_last(const Slabs *sl, double hi)
{
	int k = (int)fmax(fmin(floor((hi - sl->lo) / sl->span * sl->n), sl->n - 1), -1);

	while (k < sl->n - 1 && hi >= slab_edge(sl, k + 1))
		k++;
	while (k >= 0 && hi < slab_edge(sl, k))
		k--;
	return k;
}

/* The density that picks the slabs (#local P_<name>_k): the slab's own
 * density throughout it. Slab k's entry stands at k / SHADE_SLABS, a
 * binary fraction that POV-Ray stores exactly, and the function's value
 * is exactly that: POV-Ray then evaluates that entry alone, where between
 * two entries it would evaluate both and blend them. */
static void
write_pick(FILE *f, const char *P, const char *name, const Slabs *sl)
{
	int k;

	zprintf(f, "density{function{floor(min(max((%c-" NUM ")/" NUM ",0),0.99999)*%d)/%d}density_map{\n",
	        "xyz"[sl->axis], sl->lo, sl->span, sl->n, SHADE_SLABS);
	for (k = 0; k < sl->n; k++)
		zprintf(f, "[" NUM " %s_%s_%d]%s", (double)k / SHADE_SLABS, P, name, k, k % 8 == 7 ? "\n" : "");
	zprintf(f, "}}");
}

/* The #local P_<name>_k: the average of terms in[0..c-1], padded with
 * zero density to the total. */
static void
write_cell(FILE *f, const char *P, const char *name, int k, const int *in, int c, const Entry *e, Term *txt,
           double total)
{
	double t;

	zprintf(f, "#local %s_%s_%d = density{average density_map{\n", P, name, k);
	t = write_average(f, in, c, e, txt);
	zprintf(f, "[" NUM " rgb 0]}}\n", fmax(total - t, 0));
}

/* Slab k of sl, its terms in[0..c-1], as #local P_Slab_k: their average,
 * or where more than SHADE_CELL are, a pick of cells across the longer
 * of the other two axes of their boxes, SHADE_CELL_WIDE times the
 * slabs' width, each the average of the terms that reach into it. A
 * sample evaluates every term of its slab's average, and a slab across a
 * fan of branches holds every branch at its height. */
static int
write_slab(FILE *f, const char *P, int k, const int *in, int c, const Entry *e, Term *txt, double width,
           const Slabs *sl)
{
	Slabs cl = {0};
	Vec lo, hi;
	int i, j, m, most, *cf, *ct, *sub;

	if (c <= SHADE_CELL) {
		write_cell(f, P, "Slab", k, in, c, e, txt, sl->total);
		return 0;
	}
	lo = e[in[0]].lo, hi = e[in[0]].hi;
	for (i = 1; i < c; i++)
		lo = vec_min(lo, e[in[i]].lo), hi = vec_max(hi, e[in[i]].hi);
	cl.axis = (sl->axis + 1) % 3;
	j = (sl->axis + 2) % 3;
	if (vec_comp(hi, j) - vec_comp(lo, j) > vec_comp(hi, cl.axis) - vec_comp(lo, cl.axis))
		cl.axis = j;
	cl.lo = vec_comp(lo, cl.axis);
	cl.span = fmax(vec_comp(hi, cl.axis) - cl.lo, 1e-9);
	cl.n = (int)fmin(fmin(ceil(cl.span / fmax(SHADE_CELL_WIDE * width, 1e-9)), c), SHADE_SLABS);
	if (cl.n <= 1) {
		write_cell(f, P, "Slab", k, in, c, e, txt, sl->total);
		return 0;
	}
	cf = malloc((size_t)c * sizeof *cf);
	ct = malloc((size_t)c * sizeof *ct);
	sub = malloc((size_t)c * sizeof *sub);
	if (!cf || !ct || !sub) {
		free(cf), free(ct), free(sub);
		return -1;
	}
	for (i = 0; i < c; i++) {
		cf[i] = slab_first(&cl, vec_comp(e[in[i]].lo, cl.axis));
		ct[i] = slab_last(&cl, vec_comp(e[in[i]].hi, cl.axis));
	}
	/* cells only where none holds more than half the slab's terms: a
	 * channel along the slab's axis is in every cell whole, and the
	 * cells' text only slowed the parse */
	for (j = 0, most = 0; j < cl.n; j++) {
		for (i = 0, m = 0; i < c; i++)
			m += cf[i] <= j && j <= ct[i];
		most = m > most ? m : most;
	}
	if (2 * most > c) {
		write_cell(f, P, "Slab", k, in, c, e, txt, sl->total);
		free(cf), free(ct), free(sub);
		return 0;
	}
	for (j = 0; j < cl.n; j++) {
		for (i = 0, m = 0; i < c; i++)
			if (cf[i] <= j && j <= ct[i])
				sub[m++] = in[i];
		write_cell(f, P, "Cell", j, sub, m, e, txt, sl->total);
	}
	zprintf(f, "#local %s_Slab_%d = ", P, k);
	write_pick(f, P, "Cell", &cl);
	zprintf(f, "\n");
	free(cf), free(ct), free(sub);
	return 0;
}

/* The sum of entries e[0..n-1], sum_k w_k E_k, as POV-Ray can parse it in
 * time linear in n and sample it at the cost of the terms near a point.
 * A POV-Ray function would hold a dozen constants per term, and 3.7
 * searches its pool of constants linearly, so the terms are placed copies
 * of template densities (seg_copies), and the density picks by the slab
 * of the longest axis that a point is in the average of the terms whose
 * boxes reach into that slab. Every slab's average is padded with zero
 * density to the same total, the sum of all weights, which the emission
 * carries back. Slabs are about width wide (when width is 0, a quarter
 * of the terms' mean extent). */
static int
write_slabs(FILE *f, const char *P, const Entry *e, int n, double width, int arr, Slabs *sl)
{
	Vec lo = e[0].lo, hi = e[0].hi;
	int i, k, *first = NULL, *last = NULL, *at = NULL, *ref = NULL;
	size_t nref = 0;
	Term *txt = NULL;

	sl->total = 0;
	for (i = 0; i < n; i++) {
		lo = vec_min(lo, e[i].lo);
		hi = vec_max(hi, e[i].hi);
		sl->total += e[i].w;
	}
	sl->axis = hi.x - lo.x >= fmax(hi.y - lo.y, hi.z - lo.z) ? 0 : hi.y - lo.y >= hi.z - lo.z ? 1 : 2;
	sl->lo = vec_comp(lo, sl->axis);
	sl->span = fmax(vec_comp(hi, sl->axis) - sl->lo, 1e-9);
	if (width <= 0) {
		/* a quarter of the terms' mean reach: each term is in about
		 * five slabs, and a slab holds at most 5/4 of the terms that
		 * overlap at a point */
		for (i = 0, width = 0; i < n; i++)
			width += vec_comp(e[i].hi, sl->axis) - vec_comp(e[i].lo, sl->axis);
		width /= 4 * n;
	}
	sl->n = (int)fmin(ceil(sl->span / fmax(width, 1e-9)), n);
	sl->n = sl->n < 1 ? 1 : sl->n > SHADE_SLABS ? SHADE_SLABS : sl->n;
	/* term i is in slabs first[i] to last[i]: those it reaches into,
	 * s0 <= hi and lo <= s1; each slab lists its terms in order */
	first = malloc((size_t)n * sizeof *first);
	last = malloc((size_t)n * sizeof *last);
	at = calloc((size_t)sl->n + 1, sizeof *at);
	txt = malloc((size_t)n * sizeof *txt);
	if (!first || !last || !at || !txt)
		goto fail;
	for (i = 0; i < n; i++) {
		double a = vec_comp(e[i].lo, sl->axis), z = vec_comp(e[i].hi, sl->axis);
		first[i] = slab_first(sl, a);
		last[i] = slab_last(sl, z);
		for (k = first[i]; k <= last[i]; k++)
			at[k + 1]++;
	}
	for (k = 0; k < sl->n; k++)
		at[k + 1] += at[k];
	nref = (size_t)at[sl->n];
	ref = malloc((nref ? nref : 1) * sizeof *ref);
	if (!ref)
		goto fail;
	for (i = 0; i < n; i++)
		for (k = first[i]; k <= last[i]; k++)
			ref[at[k]++] = i;
	for (k = sl->n; k > 0; k--)
		at[k] = at[k - 1];
	at[0] = 0;
	for (i = 0; i < n; i++)
		term_text(txt[i], P, i, e[i].w, arr);
	for (k = 0; k < sl->n; k++)
		if (write_slab(f, P, k, ref + at[k], at[k + 1] - at[k], e, txt, width, sl) < 0)
			goto fail;
	free(first), free(last), free(at), free(ref), free(txt);
	return 0;
fail:
	warnf("out of memory writing the shading");
	free(first), free(last), free(at), free(ref), free(txt);
	return -1;
}

/* Capsule classes. A channel term is one copy of a template whose value
 * is the distance to a segment, as one function: three copies (the
 * cylinder and the half balls) cost POV-Ray 2.3 times the work per
 * sample. A function's constant, the segment's half length h, cannot be
 * per segment (3.7's pool of constants is searched linearly), so the
 * half lengths fall into classes, powers of SHADE_CLASS, and a segment
 * stretches its class's capsule along its axis to its own length: the
 * cylinder exactly, the half balls by at most sqrt(SHADE_CLASS). */
static long
class_key(double h)
{
	return h > 0 ? lround(log(h) / log(SHADE_CLASS)) : LONG_MIN;
}

static double
class_half(long key)
{
	return key == LONG_MIN ? 0 : pow(SHADE_CLASS, (double)key);
}

static double
width_scale(const Segment *g, const Spec *s)
{
	return g->w.x / s->w.x;
}

/* Every segment's half length in its frame's unit, as seg_frame has it,
 * into h[], and their classes, sorted into key[] (*nkey of them); cls[i]
 * is segment i's. Returns -1 out of memory. The keys lie within 730,000
 * of each other (the doubles' range over log 1.002), a few thousand in a
 * bolt, so a table over their range sorts them in one pass, cheaper than
 * a qsort and a bsearch per segment. */
static int
classes(const Bolt *b, const Spec *s, double *h, long *key, int *nkey, int *cls)
{
	long lo = LONG_MAX, hi = LONG_MIN;
	int i, j, m = 0, zero = 0, n = b->nseg, *rank;

	for (i = 0; i < n; i++) {
		h[i] = vec_len(vec_sub(b->seg[i].b, b->seg[i].a)) / (2 * width_scale(&b->seg[i], s));
		key[i] = class_key(h[i]);
		if (key[i] == LONG_MIN)
			zero = 1;
		else
			lo = key[i] < lo ? key[i] : lo, hi = key[i] > hi ? key[i] : hi;
	}
	rank = calloc(lo <= hi ? (size_t)(hi - lo) + 1 : 1, sizeof *rank);
	if (!rank)
		return -1;
	/* cls[i]: the key's place in the table until the ranks are known */
	for (i = 0; i < n; i++) {
		cls[i] = key[i] == LONG_MIN ? -1 : (int)(key[i] - lo);
		if (cls[i] >= 0)
			rank[cls[i]] = 1;
	}
	if (zero)
		key[m++] = LONG_MIN;
	for (j = 0; lo <= hi && j <= (int)(hi - lo); j++)
		if (rank[j])
			rank[j] = m, key[m++] = lo + j;
	for (i = 0; i < n; i++)
		cls[i] = cls[i] < 0 ? 0 : rank[cls[i]];
	*nkey = m;
	free(rank);
	return 0;
}

/* A channel group's templates: P_Prof<t>, the profile's density map over
 * the distance in units of the reach a, and per class j P_C<t>_j, the
 * distance to the class's segment (y from 0 to 2h, h its half length in
 * units of a segment's frame, so that a frame places it from the
 * segment's start) as that map's function, 1 beyond the reach. A copy
 * with a new pattern keeps the map; the template's transform and the
 * frame's compose into one, so the shift costs the trace nothing. Only
 * the classes used[] marks (NULL: all). ball not NULL: the half balls'
 * own profile, times scale, on the map's second half. */
static void
class_templates(FILE *f, const char *P, const char *t, const ProfileTable *tab, double a, const long *key, int nkey,
                const char *used, const ProfileTable *ball, double scale)
{
	const char *half = ball ? "*0.5" : "";
	int j;

	zprintf(f, "#declare %s_Prof%s = density{function{0}density_map{\n", P, t);
	table(f, tab, ball, scale);
	zprintf(f, "}\n");
	for (j = 0; j < nkey; j++) {
		double h = class_half(key[j]) / a;
		if (used && !used[j])
			continue;
		if (h > 0 && ball)
			zprintf(f, "#declare %s_C%s_%d = density{%s_Prof%s function{min(sqrt(x*x+z*z+pow(max(abs(y)-" NUM
			           ",0),2)),0.99999)*0.5+(abs(y)>" NUM ")*0.5}translate<0," NUM ",0>scale " NUM "}\n",
			        P, t, j, P, t, h, h, h, a);
		else if (h > 0)
			zprintf(f, "#declare %s_C%s_%d = density{%s_Prof%s function{min(sqrt(x*x+z*z+pow(max(abs(y)-" NUM
			           ",0),2)),0.99999)}translate<0," NUM ",0>scale " NUM "}\n", P, t, j, P, t, h, h, a);
		else
			zprintf(f, "#declare %s_C%s_%d = density{%s_Prof%s function{min(sqrt(x*x+y*y+z*z),0.99999)%s%s}scale " NUM
			           "}\n", P, t, j, P, t, half, ball ? "+0.5" : "", a);
	}
}

static double
seglen(const Bolt *b, int i)
{
	return vec_len(vec_sub(b->seg[i].b, b->seg[i].a));
}

/* The prefilter's footprints (pixel.h): bk[3 i + g] segment i's bucket
 * in group g (-1: none), and per group and bucket the table's peak. */
typedef struct {
	short *bk;
	double peak[3][PIXEL_BUCKETS];
} Footprints;

/* How far segment i's footprint in group g reaches, in half-widths: 0
 * where it has none. */
static double
reach_of(const Footprints *tn, int i, int g)
{
	int k = tn ? tn->bk[3 * i + g] : -1;

	return k < 0 ? 0 : pixel_reach(k);
}

/* The widest channel container's radius, and the half-width w of its
 * segment: what zap.inc's fog gain takes for the channel. */
static void
channel_radius(const Bolt *b, const Spec *s, const int group[3], const Footprints *tn, double *r, double *w)
{
	int i, c;

	*r = *w = 0;
	for (i = 0; i < b->nseg; i++)
		for (c = 0; c < 3; c++) {
			double wi = width_scale(&b->seg[i], s) * vec_comp(s->w, c);
			double ri = wi * (profile_extent(vec_comp(s->n, c)) + reach_of(tn, i, group[c]));
			if (ri > *r)
				*r = ri, *w = wi;
		}
}

/* Eq. (1) for one section and one channel group g: the density is
 * sum_i (b_i/s_i) rho_g(d_i / (s_i w_g)), b_i the segment's brightness,
 * s_i its width scale, d_i the distance to it, each term a copy of its
 * class's capsule P_C_g_j (class cls[]) placed by its frame P_T_i (unit
 * s_i, stretched to the segment's half length; written by write_frames).
 * The container is the merge of the segments' capsules, just wide enough
 * for group g's profile: POV-Ray samples each interval between container
 * walls evenly, and a profile that fills its interval is sampled finely
 * enough. A segment prefiltered (tn) takes its bucket's templates, their
 * light the same as the unconvolved (class_templates' ball). */
static int
write_channel(FILE *f, const Bolt *b, const Spec *s, const char *P, const int *idx, int n, const int *cls, int g,
              const int group[3], double extent, double peak, const Footprints *tn, int turn, Entry *e, int *in,
              Joint *pt)
{
	double wc = 0;
	int c, i;
	Slabs sl;

	for (c = 0; c < 3; c++)
		if (group[c] == g)
			wc = vec_comp(s->w, c);
	for (i = 0; i < n; i++) {
		const Segment *sg = &b->seg[idx[i]];
		int k = tn ? tn->bk[3 * idx[i] + g] : -1;
		double sc = width_scale(sg, s), r = sc * wc * (extent + reach_of(tn, idx[i], g));
		char te[64], tt[64];
		*term_name(te, P, "E", i, n > SHADE_ARRAY) = 0;
		*term_name(tt, P, "T", i, n > SHADE_ARRAY) = 0;
		e[i].w = sg->bright * bolt_gain(sg, s) / sc;
		if (k < 0)
			zprintf(f, "#local %s = density{%s_C_%d_%d transform %s}\n", te, P, g, cls[idx[i]], tt);
		else {
			zprintf(f, "#local %s = density{%s_C_%db%d_%d transform %s}\n", te, P, g, k, cls[idx[i]], tt);
			e[i].w *= tn->peak[g][k] / peak;
		}
		e[i].lo = vec_sub(vec_min(sg->a, sg->b), vec(r, r, r));
		e[i].hi = vec_add(vec_max(sg->a, sg->b), vec(r, r, r));
	}
	if (write_slabs(f, P, e, n, 0, n > SHADE_ARRAY, &sl) < 0)
		return -1;
	if (sl.total <= 0)
		return 0;
	for (i = 0; i < n; i++) {
		const Segment *sg = &b->seg[idx[i]];
		pt[2 * i].v = sg->a;
		pt[2 * i].ref = 2 * idx[i];
		pt[2 * i + 1].v = sg->b;
		pt[2 * i + 1].ref = 2 * idx[i] + 1;
		e[i].r = width_scale(sg, s) * wc * (extent + reach_of(tn, idx[i], g));
		in[i] = needs_start(b, idx, i);
	}
	zprintf(f, "merge{\n");
	if (write_capsules(f, P, pt, e, in, n, turn) < 0)
		return -1;
	zprintf(f, "interior{media{%s_Channel_Sampling emission %s_Channel_Emission*<", P, P);
	for (c = 0; c < 3; c++)
		zprintf(f, "%s" NUM, c ? "," : "", group[c] == g ? peak / wc * sl.total : 0.0);
	zprintf(f, ">\n");
	write_pick(f, P, "Slab", &sl);
	zprintf(f, "}}}\n");
	return 0;
}

/* The unit vector from a to b, or y where they meet. */
static Vec
chord(Vec a, Vec b)
{
	return vec_len(vec_sub(b, a)) > 0 ? vec_unit(vec_sub(b, a)) : vec(0, 1, 0);
}

/* The weight of the joint at the end of idx[c]: it is nearest for
 * idx[c] on one side and for idx[c + 1] on the other. */
static double
joint_weight(const Bolt *b, const int *idx, int c)
{
	return (b->seg[idx[c]].life * b->seg[idx[c]].bright + b->seg[idx[c + 1]].life * b->seg[idx[c + 1]].bright) / 2;
}

/* A mass of a glow run's step: weight w at a point, or spread uniformly
 * along the vector spread about it, whose own second moment along the
 * unit vector along is less, by less W^2, than the W^2 / 2 of a whole
 * ball about its centre. A cap is half a ball, its mass at its centre
 * W / sqrt(pi) beyond the run's end: about that point its second moment
 * along the run is W^2 / 2 - W^2 / pi (counted whole, it spread a short
 * run's glow too wide: case 12028's side view had 0.9854 of its light).
 * The run's capsule between its ends is uniform along its axis: none of
 * the W^2 / 2 there. */
typedef struct {
	double w;
	Vec at;
	Vec spread;
	Vec along;
	double less;
} Mass;

/* The masses that segment idx[c] of the run idx[i..j] gives its step's
 * ball, in joints (a joint's ball weighs its life): the joint at its end
 * unless that is the run's, and, where the run is folded, the run's own
 * capsule: l / (W sqrt(pi)) a unit of length along it, and half a ball
 * beyond each of the run's ends, at that half's centre, W / sqrt(pi) out
 * (without them a branch of 10 to 20 segments lost a joint in 10 to 20
 * of its glow). u is the step's chord. */
static void
run_masses(const Bolt *b, const int *idx, int i, int j, int c, Vec u, int fold, double W, Mass ms[4])
{
	const Segment *g = &b->seg[idx[c]];
	double l = g->life * g->bright;
	Vec none = vec(0, 0, 0);

	ms[0] = (Mass){c < j ? joint_weight(b, idx, c) : 0, g->b, none, none, 0};
	ms[1] = (Mass){fold ? l * seglen(b, idx[c]) / (W * sqrt(PI)) : 0, vec_scale(vec_add(g->a, g->b), 0.5),
	               vec_sub(g->b, g->a), chord(g->a, g->b), 0.5};
	ms[2] = (Mass){fold && c == i ? l / 2 : 0, vec_sub(g->a, vec_scale(u, W / sqrt(PI))), none, u, 1 / PI};
	ms[3] = (Mass){fold && c == j ? l / 2 : 0, vec_add(g->b, vec_scale(u, W / sqrt(PI))), none, u, 1 / PI};
}

/* A glow step's ball: the Gaussian whose second moments are its masses'
 * sum's, W^2 / 2 A with A = I + 2 C / W^2, C the masses' covariance (a
 * folded step's spread across its chord too, not only along it), drawn
 * as P_Glow_Point through M, M M^T = A: the Cholesky factor, its columns
 * col. det is |M|, half[] the ball's half extent along x, y and z over
 * ext, and reach its longest radius over ext, sqrt of A's largest
 * eigenvalue (the closed form for a symmetric 3 x 3). */
typedef struct {
	Vec col[3];
	double det, half[3], reach;
} Lobe;

static Lobe
lobe_shape(double a[3][3])
{
	Lobe bl;
	double l00 = sqrt(a[0][0]), l10 = a[1][0] / l00, l20 = a[2][0] / l00;
	double l11 = sqrt(fmax(a[1][1] - l10 * l10, 1e-12)), l21 = (a[2][1] - l20 * l10) / l11;
	double l22 = sqrt(fmax(a[2][2] - l20 * l20 - l21 * l21, 1e-12));
	double off = a[0][1] * a[0][1] + a[0][2] * a[0][2] + a[1][2] * a[1][2], q, p, r, top;
	int i;

	bl.col[0] = vec(l00, l10, l20);
	bl.col[1] = vec(0, l11, l21);
	bl.col[2] = vec(0, 0, l22);
	bl.det = l00 * l11 * l22;
	for (i = 0; i < 3; i++)
		bl.half[i] = sqrt(a[i][i]);
	top = fmax(a[0][0], fmax(a[1][1], a[2][2]));
	if (off > 0) {
		q = (a[0][0] + a[1][1] + a[2][2]) / 3;
		p = sqrt(((a[0][0] - q) * (a[0][0] - q) + (a[1][1] - q) * (a[1][1] - q) + (a[2][2] - q) * (a[2][2] - q) +
		          2 * off) / 6);
		r = ((a[0][0] - q) * ((a[1][1] - q) * (a[2][2] - q) - a[1][2] * a[1][2]) -
		     a[0][1] * (a[0][1] * (a[2][2] - q) - a[1][2] * a[0][2]) +
		     a[0][2] * (a[0][1] * a[1][2] - (a[1][1] - q) * a[0][2])) / (2 * p * p * p);
		top = fmax(top, q + 2 * p * cos(acos(fmin(1, fmax(-1, r))) / 3));
	}
	bl.reach = sqrt(top);
	return bl;
}

/* a += s v v^T */
static void
add_outer(double a[3][3], Vec v, double s)
{
	double x[3] = {v.x, v.y, v.z};
	int i, j;

	for (i = 0; i < 3; i++)
		for (j = 0; j < 3; j++)
			a[i][j] += s * x[i] * x[j];
}

/* The last segment of the glow run step that starts at idx[k]: whole
 * segments, at most W of arc, ending by idx[j]. */
static int
step_end(const Bolt *b, const int *idx, int k, int j, double W)
{
	double arc = seglen(b, idx[k]);
	int m;

	for (m = k; m < j && arc + seglen(b, idx[m + 1]) <= W; m++)
		arc += seglen(b, idx[m + 1]);
	return m;
}

/* The normal of the plane where chord u meets chord v (zero: none), or
 * u's own where there is none or the two fold back. */
static Vec
mitre(Vec u, Vec v)
{
	Vec s = vec_add(u, v);

	return vec_len(v) > 0 && vec_len(s) > 1e-6 ? vec_unit(s) : u;
}

/* A glow run's step p0-p1 as #local P_E_k: its piece of the run's
 * capsule, the Gaussian of the distance to its chord between two planes.
 * Where a step meets its neighbour (chord prev before it, next after it;
 * zero at the run's ends) the plane is their mitre, so that the pieces
 * of a bent run neither overlap nor leave a wedge between them (cut
 * square, both did: rows along a bend's plane were 7% off); at the run's
 * ends it is square and the half ball beyond it is a copy of P_Cap_Glow
 * or P_Cap0_Glow. R is the profile's reach. Sets e's box; returns the
 * number of copies, as seg_copies does. */
static int
run_piece(FILE *f, const char *P, int k, Vec p0, Vec p1, Vec prev, Vec next, double R, Entry *e)
{
	Vec u = chord(p0, p1), e1, e2, m = vec_scale(vec_add(p0, p1), 0.5), ey, ns, ne;
	double h = vec_len(vec_sub(p1, p0)) / 2;
	int n = 1;

	frame(u, &e1, &e2);
	e1 = vec_scale(e1, R), e2 = vec_scale(e2, R);
	ey = vec_scale(u, fmax(h, 1e-9));
	/* the planes' normals, forward; a point is inside where
	 * (p - p1).ne <= 0 and (p - p0).ns >= 0 */
	ne = mitre(u, next);
	ns = mitre(u, prev);
	zprintf(f, "#local %s_E_%d = density{average density_map{[1 %s_Prof_Glow function{min(max(select(max(", P, k, P);
	zprintf(f, NUM "*x+" NUM "*y+" NUM "*z+" NUM ",", vec_dot(e1, ne), vec_dot(ey, ne), vec_dot(e2, ne),
	        vec_dot(vec_sub(m, p1), ne));
	zprintf(f, NUM "*x+" NUM "*y+" NUM "*z+" NUM "),sqrt(x*x+z*z),1),0),0.99999)}", -vec_dot(e1, ns), -vec_dot(ey, ns),
	        -vec_dot(e2, ns), -vec_dot(vec_sub(m, p0), ns));
	matrix(f, e1, ey, e2, m);
	zprintf(f, "]");
	if (vec_len(prev) <= 0) {
		zprintf(f, "[1 %s_Cap0_Glow ", P);
		matrix(f, e1, vec_scale(u, R), e2, p0);
		zprintf(f, "]");
		n++;
	}
	if (vec_len(next) <= 0) {
		zprintf(f, "[1 %s_Cap_Glow ", P);
		matrix(f, e1, vec_scale(u, R), e2, p1);
		zprintf(f, "]");
		n++;
	}
	zprintf(f, "}}\n");
	e->lo = vec_sub(vec_min(p0, p1), vec(R, R, R));
	e->hi = vec_add(vec_max(p0, p1), vec(R, R, R));
	return n;
}

/* glow_sum = channel, a run idx[i..j] of one channel's segments: its
 * share of the channel's balls (bolt_glow_balls), each a copy of
 * P_Glow_Point, mass exp(-(r/W)^2) / (pi W^2): along a straight channel
 * they sum to the tube exp(-(d/W)^2) / (W sqrt(pi)), a ripple of 2
 * exp(-pi^2) = 1e-4 at one ball every W. A sum of round, smooth terms
 * is smooth everywhere, as POV-Ray's even samples need: a tube of mitred
 * pieces had edges where the planes of a bend's two ends met within the
 * glow (make verify's case 9304, its glow alone: 91.9% of pixels). The
 * container links the balls' centres, each ball's sphere inside it.
 * Returns the next entry. */
static int
ball_run(FILE *f, const Bolt *b, const char *P, const int *idx, int i, int j, const GlowBalls *gb, double ext,
         double norm, Entry *e, int *in, Joint *pt, int ne)
{
	int c = b->seg[idx[i]].channel, k, k0, k1, chain = 0;

	bolt_balls_in(gb, c, gb->arc0[idx[i]], gb->arc0[idx[j]] + seglen(b, idx[j]), &k0, &k1);
	for (k = k0; k < k1; k++) {
		Vec q = gb->at[k];
		if (gb->mass[k] <= 0) {   /* a dark ball leaves a gap */
			chain = 0;
			continue;
		}
		zprintf(f, "#local %s_E_%d = density{%s_Glow_Point scale " NUM " translate<" NUM "," NUM "," NUM ">}\n", P,
		        ne, P, ext, q.x, q.y, q.z);
		e[ne].lo = vec_sub(q, vec(ext, ext, ext));
		e[ne].hi = vec_add(q, vec(ext, ext, ext));
		e[ne].w = gb->mass[k] * norm * norm;
		e[ne].r = ext * 1.001;
		pt[2 * ne + 1].v = q;
		pt[2 * ne + 1].ref = -1;
		pt[2 * ne] = chain ? pt[2 * ne - 1] : pt[2 * ne + 1];
		in[ne] = !chain;
		chain = 1;
		ne++;
	}
	return ne;
}

/* Eq. (3) for one glow section: sum_i g l_i exp(-(d_i/W)^2). Copies of
 * P_Glow_Body and P_Glow_Cap, whose Gaussian density exp(-(r/W)^2) /
 * (W sqrt(pi)) has exactly those line integrals, stand for a segment
 * longer than W/2 or alone, at any bend. For a straight run of shorter
 * segments (two or more to a step, so that the steps bend little) in one
 * channel, the sum of their densities is, exactly and at every point,
 * that of one capsule along the whole run (each point's own segment)
 * plus a Gaussian ball exp(-(|p - J|/W)^2) / (W sqrt(pi)) at each joint
 * J inside the run (every other segment is nearest at an end, and each
 * inner joint is that end for exactly one of them). The run is cut into
 * steps of whole segments, at most W of arc: each step is one piece of
 * the capsule (run_piece: mitred where steps meet, the half balls only at
 * the run's two ends) and one ball (P_Glow_Point) for its joints, at their
 * centre of weight, with their own second moments (lobe_shape): W wide
 * across a straight step and wider along it by their spread. Along a run the balls sum to a tube whose ripple is below
 * 2 exp(-pi^2) = 1e-4 of it. The container is the merge of capsules
 * around the steps and the long segments, each of radius the reach of
 * what it holds. */
static int
write_glow(FILE *f, const Bolt *b, const Spec *s, const char *P, const int *idx, int n, int sec,
           Entry *e, int *in, Joint *pt, int *ends, const GlowBalls *gs)
{
	double W = s->glow_width, ext = sqrt(log(1 / PROFILE_EPS)) * W, norm = 1 / (W * sqrt(PI));
	int i = 0, j, k, m, mn, x, ne = 0, fold, restart, once = s->glow_sum == GLOW_CHANNEL;
	Mass ms[4];
	Vec prev, prev_u;
	Slabs sl;

	while (i < n) {
		const Segment *g = &b->seg[idx[i]];
		double len = seglen(b, idx[i]), arc;

		/* glow_sum = channel: every run of a channel is one, of any
		 * length, even of one segment: its share of the channel's
		 * balls (ball_run) */
		for (j = i; j + 1 < n && (once || (len <= W / 2 && seglen(b, idx[j + 1]) <= W / 2)) &&
		            b->seg[idx[j + 1]].parent == idx[j] && b->seg[idx[j + 1]].channel == g->channel;
		     j++)
			;
		if (j == i && !once) {
			if (g->life * g->bright > 0) {
				double hl = seg_frame(f, P, ne, g->a, g->b, ext, 1, -1, 0);
				e[ne].w = g->life * g->bright * norm * seg_copies(f, P, "_Glow", ne, hl, g->a, g->b, ext, &e[ne]);
				/* the start sphere unless it is the parent's end
				 * sphere in this container */
				pt[2 * ne].v = g->a;
				pt[2 * ne].ref = 2 * idx[i];
				pt[2 * ne + 1].v = g->b;
				pt[2 * ne + 1].ref = 2 * idx[i] + 1;
				e[ne].r = ext;
				in[ne++] = g->parent < 0 || ends[g->parent] != sec;
				ends[idx[i]] = sec;
			}
			i++;
			continue;
		}
		/* the run idx[i..j], a step idx[k..m] at a time; prev and next
		 * the neighbouring steps' chords (zero at the run's ends) */
		if (once) {
			ne = ball_run(f, b, P, idx, i, j, gs, ext, norm, e, in, pt, ne);
			i = j + 1;
			continue;
		}
		for (k = i, fold = 1; k <= j; k++)
			fold &= seglen(b, idx[k]) <= W * SHADE_FOLD;
		prev = vec(0, 0, 0);
		restart = 0;
		for (k = i, m = step_end(b, idx, i, j, W); k <= j; k = m + 1, m = mn) {
			Vec p0 = b->seg[idx[k]].a, p1 = b->seg[idx[m]].b, u, q = vec(0, 0, 0), next = vec(0, 0, 0);
			double life = 0, mass = 0, a[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, r;
			int c;
			Lobe bl;
			mn = m < j ? step_end(b, idx, m + 1, j, W) : j;
			if (m < j)
				next = chord(b->seg[idx[m + 1]].a, b->seg[idx[mn]].b);
			u = chord(p0, p1);
			arc = 0;
			for (c = k; c <= m; c++)
				arc += seglen(b, idx[c]);
			for (c = k; c <= m; c++)
				life += b->seg[idx[c]].life * b->seg[idx[c]].bright * seglen(b, idx[c]) / fmax(arc, 1e-300);
			/* the ball's masses (run_masses), their centre and spread */
			for (c = k; c <= m; c++) {
				run_masses(b, idx, i, j, c, u, fold, W, ms);
				for (x = 0; x < 4; x++)
					q = vec_add(q, vec_scale(ms[x].at, ms[x].w)), mass += ms[x].w;
			}
			if (mass > 0)
				q = vec_scale(q, 1 / mass);
			for (c = k; c <= m && mass > 0; c++) {
				run_masses(b, idx, i, j, c, u, fold, W, ms);
				for (x = 0; x < 4; x++) {
					double g = 2 * ms[x].w / (mass * W * W);
					add_outer(a, vec_sub(ms[x].at, q), g);
					add_outer(a, ms[x].spread, g / 12);
					add_outer(a, ms[x].along, -g * ms[x].less * W * W);
				}
			}
			bl = lobe_shape(a);
			/* the step's link of the container, 0.1% wider at least than
			 * a lone segment's, so that no branch's start sphere can
			 * coincide with its end: along the step's chord, or folded
			 * from the last ball's centre to this one's, which wander
			 * less, so that more links join into one capsule, which
			 * POV-Ray samples faster than the links apart */
			r = ext * fmax(bl.reach, 1.001);
			if (fold) {
				pt[2 * ne + 1].v = q;
				pt[2 * ne + 1].ref = -1;
				in[ne] = k == i || restart;
				pt[2 * ne] = in[ne] ? pt[2 * ne + 1] : pt[2 * ne - 1];
			} else {
				pt[2 * ne].v = p0;
				pt[2 * ne].ref = 2 * idx[k];
				pt[2 * ne + 1].v = p1;
				pt[2 * ne + 1].ref = 2 * idx[m] + 1;
				in[ne] = k > i ? 0 : b->seg[idx[i]].parent < 0 || ends[b->seg[idx[i]].parent] != sec;
			}
			restart = 0;
			prev_u = prev;
			prev = u;
			if (!fold) {
				e[ne].w = life * norm * run_piece(f, P, ne, p0, p1, prev_u, next, ext, &e[ne]);
				e[ne].r = r;
				ne++;
				/* the ball's link: of no length at the step's end */
				pt[2 * ne] = pt[2 * ne + 1] = pt[2 * ne - 1];
				in[ne] = 0;
			}
			if (mass <= 0) {
				/* a dark folded step leaves a gap in the container */
				restart = fold;
				continue;
			}
			zprintf(f, "#local %s_E_%d = density{%s_Glow_Point ", P, ne, P);
			matrix(f, vec_scale(bl.col[0], ext), vec_scale(bl.col[1], ext), vec_scale(bl.col[2], ext), q);
			zprintf(f, "}\n");
			e[ne].lo = vec_sub(q, vec_scale(vec(bl.half[0], bl.half[1], bl.half[2]), ext));
			e[ne].hi = vec_add(q, vec_scale(vec(bl.half[0], bl.half[1], bl.half[2]), ext));
			e[ne].w = mass * norm / bl.det;
			e[ne].r = r;
			ne++;
		}
		i = j + 1;
	}
	if (ne == 0)
		return 0;
	zprintf(f, "#local %s_Glow_Container = merge{\n", P);
	if (write_capsules(f, P, pt, e, in, ne, TURN(sec, 0)) < 0)
		return -1;
	zprintf(f, "}\n");
	if (write_slabs(f, P, e, ne, ext / 2, 0, &sl) < 0)
		return -1;
	zprintf(f, "object{%s_Glow_Container\ninterior{media{%s_Glow_Sampling emission %s_Glow_Emission*" NUM "\n", P, P, P,
	           sl.total);
	write_pick(f, P, "Slab", &sl);
	zprintf(f, "}}}\n");
	return 0;
}

/* The Gaussian exp(-(u reach)^2), reach = *arg. */
static double
gauss_at(double u, const void *reach)
{
	double x = *(const double *)reach * u;

	return exp(-x * x);  /* not pow(x, 2): gcc folds that to x * x at -O2 only */
}

/* The templates of the glow's long segments (seg_copies), in units of a
 * segment's frame, a the profile's reach in that unit: P_Body<t>'s value
 * is the distance from its axis where it lies between the ends (y from
 * -1 to 1, scaled to the segment's half length) and 1 elsewhere; P_Cap<t>
 * and P_Cap0<t>'s the distance from their centre on the side beyond the
 * end (y > 0 and y < 0). tab maps the value to the density; its last
 * entry stands at the clamp, where POV-Ray finds it without a search.
 * The three share P_Prof<t>'s map, which a copy with a new pattern keeps:
 * one map to parse, not three. */
static void
templates(FILE *f, const char *P, const char *t, const ProfileTable *tab, double a)
{
	zprintf(f, "#declare %s_Prof%s = density{function{0}density_map{\n", P, t);
	table(f, tab, NULL, 1);
	zprintf(f, "}\n");
	zprintf(f, "#declare %s_Body%s = density{%s_Prof%s function{min(max(select(abs(y)-1,sqrt(x*x+z*z),1),0),0.99999)}"
	           "scale<" NUM ",1," NUM ">}\n", P, t, P, t, a, a);
	zprintf(f, "#declare %s_Cap%s = density{%s_Prof%s function{min(max(select(y,1,sqrt(x*x+y*y+z*z)),0),0.99999)}"
	           "scale " NUM "}\n", P, t, P, t, a);
	zprintf(f, "#declare %s_Cap0%s = density{%s_Prof%s function{min(max(select(-y,1,sqrt(x*x+y*y+z*z)),0),0.99999)}"
	           "scale " NUM "}\n", P, t, P, t, a);
}

/* The frames of a section's segments, P_T_0 to P_T_n-1 in units of their
 * width scale, shared by the channel groups: every group's class of a
 * segment has the same half length hk and starts at the origin
 * (class_templates), so the frame stands at the segment's start and
 * stretches it to the segment's own half length h. */
static void
write_frames(FILE *f, const Bolt *b, const Spec *s, const char *P, const int *idx, int n, const double *h,
             const long *key, const int *cls)
{
	int i;

	for (i = 0; i < n; i++) {
		const Segment *g = &b->seg[idx[i]];
		double hk = class_half(key[cls[idx[i]]]);
		seg_frame(f, P, i, g->a, g->b, width_scale(g, s), hk > 0 ? h[idx[i]] / hk : 1, idx[i], n > SHADE_ARRAY);
	}
}

/* The segments by section / per, each section's in order: idx[at[k]] to
 * idx[at[k + 1] - 1] (a counting sort). */
static void
by_section(const int *section, int n, int per, int *idx, int at[SHADE_SECTIONS + 1])
{
	int i, k;

	memset(at, 0, (SHADE_SECTIONS + 1) * sizeof *at);
	for (i = 0; i < n; i++)
		at[section[i] / per + 1]++;
	for (k = 0; k < SHADE_SECTIONS; k++)
		at[k + 1] += at[k];
	for (i = 0; i < n; i++)
		idx[at[section[i] / per]++] = i;
	for (k = SHADE_SECTIONS; k > 0; k--)
		at[k] = at[k - 1];
	at[0] = 0;
}

/* The farthest any colour's channel reaches from its axis. */
static double
channel_reach(const Spec *s)
{
	double r = 0;
	int c;

	for (c = 0; c < 3; c++)
		r = fmax(r, profile_extent(vec_comp(s->n, c)) * vec_comp(s->w, c));
	return r;
}

/* A channel group's prefiltered tables, one per bucket in use, the
 * inverse Abel transform of each footprint's convolved cross-section,
 * and of its half balls' (pixel_ball), those scaled (ball_scale) to the
 * unconvolved ball's light over the cylinder's, cap0: nearly all of zap
 * bolt's time with a camera, so they are worked out on every core, each
 * whole on one, and come out the same whatever the cores. */
typedef struct {
	double n, xn, cap0;
	const ProfileTable *rho0;   /* the unconvolved density over u = x / xn */
	const int *k;
	int nk, next, fail;
	ProfileTable *tab, *ball;
	double *peak, *ball_scale;
	pthread_mutex_t mu;
} Tables;

/* t's value at u = x / xn, for pixel_ball */
static double
rho0_at(double x, const void *arg)
{
	const Tables *t = arg;
	const ProfileTable *r = t->rho0;
	double u = x / t->xn;
	int lo = 0, hi = r->n - 1;

	if (u >= r->u[hi])
		return r->v[hi];
	while (hi - lo > 1) {
		int m = (lo + hi) / 2;
		*(r->u[m] <= u ? &lo : &hi) = m;
	}
	return r->v[lo] + (r->v[hi] - r->v[lo]) * (u - r->u[lo]) / (r->u[hi] - r->u[lo]);
}

static void *
tables_work(void *arg)
{
	Tables *t = arg;
	PixelProfile pp;

	for (;;) {
		int i, bad;
		pthread_mutex_lock(&t->mu);
		i = t->next++;
		pthread_mutex_unlock(&t->mu);
		if (i >= t->nk)
			return NULL;
		bad = pixel_profile(&pp, t->n, t->k[i], t->xn) < 0;
		if (!bad && pixel_ball(&pp, rho0_at, t) < 0)
			bad = 1, pixel_profile_free(&pp);
		if (bad) {
			pthread_mutex_lock(&t->mu);
			t->fail = 1;
			pthread_mutex_unlock(&t->mu);
			continue;
		}
		/* half the entries each: one map holds both (class_templates).
		 * The ball's light over the cylinder's per unit length in
		 * half-widths, r = u x: 2 x int u^2 ball / int u cylinder. */
		t->peak[i] = profile_table(pixel_density, &pp, &t->tab[i], PROFILE_TABLE / 2);
		profile_table(pixel_ball_density, &pp, &t->ball[i], PROFILE_TABLE / 2);
		t->ball_scale[i] = t->cap0 * table_moment(&t->tab[i], 1) /
		                   (2 * (t->xn + pixel_reach(t->k[i])) * table_moment(&t->ball[i], 2));
		pixel_profile_free(&pp);
	}
}

/* 0, or -1 out of memory */
static int
pixel_tables(Tables *t)
{
	pthread_t th[16];
	long cores = sysconf(_SC_NPROCESSORS_ONLN);
	int n = (int)fmin(fmin(cores > 0 ? cores : 1, 16), t->nk), i, made = 0;

	t->next = t->fail = 0;
	pthread_mutex_init(&t->mu, NULL);
	for (i = 1; i < n; i++)
		made += pthread_create(&th[made], NULL, tables_work, t) == 0;
	tables_work(t);
	for (i = 0; i < made; i++)
		pthread_join(th[i], NULL);
	pthread_mutex_destroy(&t->mu);
	return t->fail ? -1 : 0;
}

/* Each channel group's profile and class templates (class_templates):
 * its own for the segments not prefiltered, and with px, each bucket's
 * that segments are in, its footprint convolved in (pixel.h), with only
 * the classes of its segments; tn gets the buckets, peaks and caps.
 * Returns -1 out of memory. */
static int
channel_templates(FILE *f, const Bolt *b, const Spec *s, const char *P, const int group[3], int ngroups,
                  const long *key, int nkey, const int *cls, double extent[3], double peak[3], const Pixel *px,
                  Footprints *tn)
{
	ProfileTable tab;
	PixelProfile pp;
	char name[32], in_use[PIXEL_BUCKETS], *used = calloc((size_t)nkey + 1, 1);
	int c, g, i, j, k, own, ks[PIXEL_BUCKETS];
	double peaks[PIXEL_BUCKETS], scales[PIXEL_BUCKETS];
	Tables tb = {0};

	tb.k = ks, tb.peak = peaks, tb.ball_scale = scales;
	tb.tab = px->on ? malloc(2 * PIXEL_BUCKETS * sizeof *tb.tab) : NULL;   /* 2 MB */
	tb.ball = tb.tab + PIXEL_BUCKETS;
	if (!used || (px->on && !tb.tab)) {
		free(used), free(tb.tab);
		return -1;
	}
	for (g = 0; g < ngroups; g++) {
		double n, w;
		for (c = 0; group[c] != g; c++)
			;
		n = vec_comp(s->n, c), w = vec_comp(s->w, c);
		profile_abel_table(n, &tab, &extent[g], &peak[g]);
		for (i = 0, own = !tn; i < b->nseg; i++) {
			int bk = tn ? pixel_bucket(px, b->seg[i].a, b->seg[i].b, width_scale(&b->seg[i], s) * w) : -1;
			if (tn)
				tn->bk[3 * i + g] = (short)bk;
			if (bk < 0)
				used[cls[i]] = 1, own = 1;
		}
		if (own) {
			zprintf(f, "// inverse Abel transform of exp(-x^" NUM "), x from 0 to " NUM "\n", n, extent[g]);
			snprintf(name, sizeof name, "_%d", g);
			class_templates(f, P, name, &tab, w * extent[g], key, nkey, tn ? used : NULL, NULL, 1);
		}
		if (!tn)
			continue;
		if (pixel_profile(&pp, n, -1, extent[g]) < 0)
			break;
		tb.cap0 = pp.cap;
		pixel_profile_free(&pp);
		/* the buckets in use, so that only those scan the segments */
		memset(in_use, 0, sizeof in_use);
		for (i = 0; i < b->nseg; i++)
			if (tn->bk[3 * i + g] >= 0)
				in_use[tn->bk[3 * i + g]] = 1;
		tb.n = n, tb.xn = extent[g], tb.rho0 = &tab, tb.nk = 0;
		for (k = 0; k < PIXEL_BUCKETS; k++)
			if (in_use[k])
				ks[tb.nk++] = k;
		if (pixel_tables(&tb) < 0)
			break;
		for (j = 0; j < tb.nk; j++) {
			double a, wb;
			k = ks[j];
			memset(used, 0, (size_t)nkey + 1);
			for (i = 0; i < b->nseg; i++)
				if (tn->bk[3 * i + g] == k)
					used[cls[i]] = 1;
			tn->peak[g][k] = tb.peak[j];
			pixel_footprint(k, &a, &wb);
			zprintf(f, "// the same convolved with boxes " NUM " and " NUM " wide, x from 0 to " NUM
			           ", on the map's first half; its half balls' on the second\n", a, wb, extent[g] + pixel_reach(k));
			snprintf(name, sizeof name, "_%db%d", g, k);
			class_templates(f, P, name, &tb.tab[j], w * (extent[g] + pixel_reach(k)), key, nkey, used,
			                &tb.ball[j], tb.ball_scale[j]);
		}
		memset(used, 0, (size_t)nkey + 1);
	}
	free(used);
	free(tb.tab);
	return g < ngroups ? -1 : 0;
}

/* Samples per interval across a channel container: 10 up to n = 10, 1.5 n
 * beyond, at most 60 (n = 40 is all but a step already). Seen up the
 * channel, rays graze the sharp rim of the densities for long stretches,
 * and 10 samples drew rings there for n from 10.7 (make verify;
 * tests/verify/regressions). Below n = 2 the profile has a cusp on the
 * axis (its slope goes as r^(n-2)), which rays up the channel run near:
 * 20 samples at least (10 lost 1.2% of case 12012's pixels up the
 * channel, 15 none). */
static int
channel_samples(Vec n)
{
	double hi = fmax(n.x, fmax(n.y, n.z)), lo = fmin(n.x, fmin(n.y, n.z));
	int k = hi <= 10 ? 10 : hi >= 40 ? 60 : (int)ceil(1.5 * hi);

	return lo < 2 && k < 20 ? 20 : k;
}

int
shade_write(FILE *f, const Bolt *b, const Spec *s, const char *P, const Pixel *px)
{
	Footprints tents, *tn = px->on ? &tents : NULL;
	ProfileTable tab;
	double extent[3], peak[3];
	int group[3], ngroups = shade_groups(s, group), g, k, sec;
	int *section = malloc((size_t)b->nseg * sizeof *section);
	int *idx = malloc((size_t)b->nseg * sizeof *idx);
	GlowBalls gballs = {0}, *gs = s->glow_sum == GLOW_CHANNEL ? &gballs : NULL;
	int *in, *ends, nsec, nglow, per;
	double *hg = malloc((size_t)b->nseg * sizeof *hg);
	long *key = malloc((size_t)b->nseg * sizeof *key);
	int *cls = malloc((size_t)b->nseg * sizeof *cls);
	int nkey = 0, rc = 0, at[SHADE_SECTIONS + 1];
	size_t nent = 0;
	Entry *e;
	Joint *pt;
	double seclen, reach, rw, ww;
	char buf[96];

	/* entries: the glow has at most one ball per segment and one per W
	 * of arc */
	for (k = 0; k < b->nseg; k++)
		nent += 2 + (size_t)(vec_len(vec_sub(b->seg[k].b, b->seg[k].a)) / s->glow_width);
	in = malloc(nent * sizeof *in);
	ends = malloc((size_t)b->nseg * sizeof *ends);
	e = malloc(nent * sizeof *e);
	pt = malloc(2 * nent * sizeof *pt);
	tents.bk = tn ? malloc((3 * (size_t)b->nseg + 1) * sizeof *tents.bk) : NULL;
	/* sections at least twice the channel's reach: the 24 sections of a
	 * short bolt all overlapped, and rays near the channel crossing
	 * their many close sphere surfaces lost light (make verify) */
	if (!section || !idx || (gs && bolt_glow_balls(b, s->glow_width, gs) < 0) || !hg || !key || !cls || !in || !ends ||
	    !e || !pt || (tn && !tents.bk) || (nsec = shade_sections(b, 2 * channel_reach(s), section, &seclen)) < 0 ||
	    classes(b, s, hg, key, &nkey, cls) < 0) {
		warnf("out of memory writing the shading");
		if (gs)
			bolt_glow_balls_free(gs);
		free(section), free(idx), free(hg), free(key), free(cls), free(in), free(ends), free(e), free(pt);
		free(tn ? tents.bk : NULL);
		return -1;
	}
	for (k = 0; k < b->nseg; k++)
		ends[k] = -1;
	fmt_vec(buf, s->m);
	zprintf(f, "#ifndef (%s_Channel_Color) #declare %s_Channel_Color = rgb %s; #end\n", P, P, buf);
	fmt_vec(buf, s->glow_colour);
	zprintf(f, "#ifndef (%s_Glow_Color) #declare %s_Glow_Color = rgb %s; #end\n", P, P, buf);
	if (channel_templates(f, b, s, P, group, ngroups, key, nkey, cls, extent, peak, px, tn) < 0) {
		warnf("out of memory writing the shading");
		rc = -1;
	}
	/* a path through a placed container is P_Place_Scale times as long;
	 * in fog, zap.inc's gains make up what the stretches lose (after the
	 * templates: they choose the prefiltered segments' footprints) */
	reach = sqrt(log(1 / PROFILE_EPS));
	rw = ww = 0;
	if (rc == 0)
		channel_radius(b, s, group, tn, &rw, &ww);
	zprintf(f, "#declare %s_Fog_Pad = %s_Glow_Width * %s_Place_Scale * " NUM ";\n"
	           "#declare %s_Channel_Emission = %s_Channel_Color / %s_Place_Scale\n"
	           "  * Zap_Fog_Gain(%s_Min, %s_Max, %s_Fog_Pad, " NUM " * %s_Place_Scale, " NUM " * %s_Place_Scale);\n"
	           "#declare %s_Glow_Emission = %s_Glow_Color / %s_Place_Scale\n"
	           "  * Zap_Fog_Gain(%s_Min, %s_Max, %s_Fog_Pad, %s_Glow_Width * %s_Place_Scale, %s_Fog_Pad);\n",
	        P, P, P, reach, P, P, P, P, P, P, ww, P, rw, P, P, P, P, P, P, P, P, P, P);
	zprintf(f, "// the glow's Gaussian exp(-(r/W)^2), r from 0 to " NUM "\n", reach);
	profile_table(gauss_at, &reach, &tab, PROFILE_TABLE);
	templates(f, P, "_Glow", &tab, 1);
	/* the ball's spherical pattern is 1 - r, 0 beyond r = 1 */
	zprintf(f, "#declare %s_Glow_Point = density{spherical density_map{\n", P);
	for (k = tab.n - 1; k >= 0; k--)
		zprintf(f, "[" NUM " rgb " NUM "]%s", 1 - tab.u[k], tab.v[k], k % 4 == 0 ? "\n" : "");
	zprintf(f, "}}\n");
	/* zap.inc's macros are called once each, not once per container:
	 * POV-Ray reopens a macro's file at every call, which for a call per
	 * container would cost a small include much of its parse. The container's settings go on the
	 * unions, whose pieces take them (hollow, no_shadow, the texture). */
	zprintf(f, "#declare %s_Channel_Samples_Needed = %d;\n", P, channel_samples(s->n));
	zprintf(f, "#local %s_Channel_Sampling = media{Zap_Channel_Media(%s_Channel_Samples_Needed)}\n", P, P);
	zprintf(f, "#local %s_Glow_Sampling = media{Zap_Glow_Media()}\n", P);
	zprintf(f, "#declare %s_Channel = %s{\n", P, nsec * ngroups > 1 ? "union" : "object");
	by_section(section, b->nseg, 1, idx, at);
	for (sec = 0; sec < nsec && rc == 0; sec++) {
		int n = at[sec + 1] - at[sec];
		if (n > SHADE_ARRAY)
			zprintf(f, "#local %s_T = array[%d]\n#local %s_E = array[%d]\n", P, n, P, n);
		write_frames(f, b, s, P, idx + at[sec], n, hg, key, cls);
		for (g = 0; g < ngroups && rc == 0; g++)
			rc = write_channel(f, b, s, P, idx + at[sec], n, cls, g, group, extent[g], peak[g], tn,
			                   TURN(sec, g), e, in, pt);
	}
	/* glow sections span several channel sections: the glow is wide and
	 * smooth, and fewer, longer containers cut the rays into fewer
	 * intervals */
	per = (int)ceil(2 * sqrt(log(1 / PROFILE_EPS)) * s->glow_width / seclen);
	per = per < 1 ? 1 : per;
	nglow = (nsec + per - 1) / per;
	zprintf(f, "transform{%s_Place} Zap_Container()\n}\n#declare %s_Glow = %s{\n", P, P, nglow > 1 ? "union" : "object");
	by_section(section, b->nseg, per, idx, at);
	for (sec = 0; sec < nglow && rc == 0; sec++)
		rc = write_glow(f, b, s, P, idx + at[sec], at[sec + 1] - at[sec], sec, e, in, pt, ends, gs);
	zprintf(f, "transform{%s_Place} Zap_Container()\n}\n#ifdef (Zap_Fog_Distance)\n"
	           "#declare %s_Fog_Cuts = Zap_Fog_Shells(%s_Min, %s_Max, %s_Fog_Pad);\n"
	           "#declare %s_Bolt = union{object{%s_Channel} object{%s_Glow} object{%s_Fog_Cuts}}\n#else\n"
	           "#declare %s_Bolt = union{object{%s_Channel} object{%s_Glow}}\n#end\n",
	        P, P, P, P, P, P, P, P, P, P, P, P);
	free(section);
	free(idx);
	if (gs)
		bolt_glow_balls_free(gs);
	free(hg);
	free(key);
	free(cls);
	free(in);
	free(ends);
	free(e);
	free(pt);
	free(tn ? tents.bk : NULL);
	return rc;
}
