/*
** Known answers for the generator (the distributions of section 3, the width
** and life rules of section 4, the branching modes) and for the shading
** (the density tables reproduce eq. (1), zap render computes eq. (1)-(3)). Prints "ok - name"
** or "not ok - name: why" per check; tests/run.sh counts them.
*/
#include <limits.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../gen/anim.h"
#include "../gen/bolt.h"
#include "../gen/fmt.h"
#include "../gen/light.h"
#include "../gen/media.h"
#include "../gen/model.h"
#include "../gen/pixel.h"
#include "../gen/pov.h"
#include "../gen/ref.h"
#include "../gen/rng.h"
#include "../gen/shade.h"
#include "../gen/solid.h"
#include "../gen/spec.h"
#include "../gen/stats.h"
#include "../gen/storm.h"
#include "../gen/thunder.h"
#include "../gen/up.h"

#define PI_2 1.57079632679489661923

#define DEG (180 / 3.14159265358979323846)

static int failures;
static const Pixel no_pixel;  /* no prefilter */

static void
check(int ok, const char *name, const char *fmt, ...)
{
	va_list ap;

	if (ok) {
		printf("ok - %s\n", name);
		return;
	}
	failures++;
	printf("not ok - %s: ", name);
	va_start(ap, fmt);
	vprintf(fmt, ap);
	va_end(ap);
	putchar('\n');
}

/* These tests hold the paper's model: a spec that does not name its
 * style is parsed as style = paper (Figure 4's values for what it leaves
 * out, no extensions). */
static void
must_parse(Spec *s, const char *text)
{
	char buf[1024];
	const char *end = strrchr(text, ')');

	if (!strstr(text, "style") && end && end - text < 900) {
		int n = (int)(end - text), bare = n > 0 && (text[n - 1] == '(' || text[n - 1] == ',');
		snprintf(buf, sizeof buf, "%.*s%sstyle = paper%s", n, text, bare ? "" : ", ", end);
		text = buf;
	}
	if (spec_parse(s, "unit", text) != ZAP_OK) {
		printf("not ok - parse: %s\n", text);
		exit(1);
	}
}

static void
must_grow(Bolt *b, const Spec *s)
{
	if (bolt_grow(b, s) != ZAP_OK) {
		printf("not ok - grow\n");
		exit(1);
	}
}

static void
test_normal(void)
{
	Rng r;
	double sum = 0, sum2 = 0, mean, sd, n = 20000, mu = 0.179, sigma = 0.1;
	int i;

	rng_init(&r, 7, 1);
	for (i = 0; i < n; i++) {
		double x = rng_normal(&r, mu, sigma);
		sum += x;
		sum2 += x * x;
	}
	mean = sum / n;
	sd = sqrt((sum2 - n * mean * mean) / (n - 1));
	check(fabs(mean - mu) < 3 * sigma / sqrt(n), "rng_normal mean within 3 SE",
	      "mean %g, want %g +- %g", mean, mu, 3 * sigma / sqrt(n));
	check(fabs(sd - sigma) < 3 * sigma / sqrt(2 * n), "rng_normal sd within 3 SE",
	      "sd %g, want %g +- %g", sd, sigma, 3 * sigma / sqrt(2 * n));
}

static void
test_int_ends(void)
{
	Rng r;
	int i, lo_seen = 0, hi_seen = 0, outside = 0;

	rng_init(&r, 3, 9);
	for (i = 0; i < 10000; i++) {
		long k = rng_int(&r, 10, 20);
		lo_seen |= k == 10;
		hi_seen |= k == 20;
		outside |= k < 10 || k > 20;
	}
	check(lo_seen && hi_seen && !outside, "DISC_UNIFORM{10,20} covers both ends and nothing else",
	      "lo %d hi %d outside %d", lo_seen, hi_seen, outside);
}

/* The two signed rotation angles that made main-channel segment d from the
 * seed direction D (bolt.c's twist, inverted). */
static void
recover_angles(Vec D, Vec d, double *a1, double *a2)
{
	Vec u, v;

	bolt_frame(D, &u, &v);
	*a2 = asin(vec_dot(d, v));
	*a1 = atan2(vec_dot(d, u), vec_dot(d, D));
}

/* alpha ~ N(mu, sigma) with a random sign: E|x| is the folded normal's
 * mean, E[x^2] = mu^2 + sigma^2. */
static void
test_twist_geometry(void)
{
	Spec s;
	Bolt b;
	double mu = 0.179, sigma = 0.1, n = 0, s1 = 0, s1sq = 0, s2 = 0, s2sq = 0;
	double fold, m1, m2, se1, se2;
	int i;

	must_parse(&s, "LIGHTNING(POINT{0, 1500, 0}, 11, 0, branch_probability = 0)");
	must_grow(&b, &s);
	for (i = 1; i < b.chan[0].count; i++) {
		Vec d = vec_unit(vec_sub(b.seg[i].b, b.seg[i].a));
		double a[2];
		int k;
		recover_angles(b.chan[0].dir, d, &a[0], &a[1]);
		for (k = 0; k < 2; k++) {
			s1 += fabs(a[k]);
			s1sq += a[k] * a[k];
			s2 += a[k] * a[k];
			s2sq += a[k] * a[k] * a[k] * a[k];
			n++;
		}
	}
	m1 = s1 / n;
	m2 = s2 / n;
	se1 = sqrt((s1sq / n - m1 * m1) / n);
	se2 = sqrt((s2sq / n - m2 * m2) / n);
	fold = sigma * sqrt(2 / 3.14159265358979323846) * exp(-mu * mu / (2 * sigma * sigma)) +
	       mu * erf(mu / (sigma * sqrt(2)));
	check(n >= 10000, "at least 10000 alpha draws in the bolt", "%g", n);
	check(fabs(m1 - fold) < 3 * se1, "segment |alpha| mean within 3 SE of the folded normal",
	      "mean %g, want %g +- %g", m1, fold, 3 * se1);
	check(fabs(m2 - (mu * mu + sigma * sigma)) < 3 * se2,
	      "segment alpha^2 mean within 3 SE of mu^2 + sd^2", "%g, want %g +- %g", m2,
	      mu * mu + sigma * sigma, 3 * se2);
	bolt_free(&b);
}

static void
test_lengths_and_ground(void)
{
	Spec s;
	Bolt b;
	int i, bad_len = 0, last, bad_join = 0, bad_age = 0, below = 0;

	must_parse(&s, "LIGHTNING(segment_length = UNIFORM{0.3, 0.7})");
	must_grow(&b, &s);
	last = b.chan[0].count - 1;
	for (i = 0; i < b.nseg; i++) {
		double len = vec_len(vec_sub(b.seg[i].b, b.seg[i].a));
		int clipped = b.seg[i].b.y == (b.seg[i].level ? s.ground : s.target.y);
		if (len > 0.7 + 1e-12 || (!clipped && len < 0.3 - 1e-12))
			bad_len++;
		if (b.seg[i].b.y < s.ground)
			below++;
		if (b.seg[i].parent >= 0) {
			const Segment *p = &b.seg[b.seg[i].parent];
			if (!vec_eq(p->b, b.seg[i].a))
				bad_join++;
			if (b.seg[i].age != p->age + 1)
				bad_age++;
		}
	}
	check(!bad_len, "segment lengths inside UNIFORM{0.3, 0.7}", "%d outside", bad_len);
	check(fabs(b.seg[last].b.y - s.ground) <= 1e-9, "main channel ends on the ground to 1e-9",
	      "end y %.17g, ground %.17g", b.seg[last].b.y, s.ground);
	check(b.seg[last - 1].b.y > s.ground, "main channel reaches the ground only at its end", "");
	check(!below, "no segment goes below the ground", "%d below", below);
	check(!bad_join, "every segment starts where its parent ends", "%d gaps", bad_join);
	check(!bad_age, "age is the parent's age + 1", "%d wrong", bad_age);
	bolt_free(&b);
}

/* Section 4: main w fixed, l = 1; later branch segments 0.95; primary seeds
 * w = c w_parent; deeper seeds w = w_parent; every seed l = c^2 l_parent. */
static void
test_width_life(void)
{
	Spec s;
	Bolt b;
	int i, seed, bad_main = 0, bad_next = 0, bad_primary = 0, bad_deep = 0, deep = 0;
	char text[128];

	for (seed = 1; seed <= 20; seed++) {
		snprintf(text, sizeof text, "LIGHTNING(seed_point = POINT{0, 40, 0}, seed = %d, ground = 0, "
		         "branch_probability = 0.08)", seed);
		must_parse(&s, text);
		must_grow(&b, &s);
		for (i = 0; i < b.nseg; i++) {
			const Segment *g = &b.seg[i], *p = g->parent >= 0 ? &b.seg[g->parent] : NULL;
			if (g->level == 0) {
				bad_main += !vec_eq(g->w, s.w) || g->life != 1;
			} else if (g->pos > 0) {
				bad_next += !vec_eq(g->w, vec_scale(p->w, 0.95)) || g->life != p->life * 0.95;
			} else if (g->level == 1) {
				double c = g->w.x / p->w.x;
				bad_primary += c < s.branch_width.lo || c > s.branch_width.hi ||
				               fabs(g->w.y - c * p->w.y) > 1e-12 ||
				               fabs(g->w.z - c * p->w.z) > 1e-12 ||
				               fabs(g->life - c * c * p->life) > 1e-12;
			} else {
				double c = sqrt(g->life / p->life);
				deep++;
				bad_deep += !vec_eq(g->w, p->w) || c < s.branch_width.lo - 1e-12 ||
				            c > s.branch_width.hi + 1e-12;
			}
		}
		bolt_free(&b);
	}
	check(!bad_main, "main channel: w fixed, l = 1", "%d wrong", bad_main);
	check(!bad_next, "branch segments: w and l 0.95 of the predecessor", "%d wrong", bad_next);
	check(!bad_primary, "primary branch seeds: w = c w_parent, l = c^2 l_parent", "%d wrong", bad_primary);
	check(deep > 0 && !bad_deep, "deeper branch seeds: w = w_parent, l = c^2 l_parent",
	      "%d wrong of %d", bad_deep, deep);
}

/* Kinds of discharge (README, "Kinds of discharge"), seeds 1-50 each, in
 * the paper's style and the photographic one: nothing below the ground,
 * the main channel from seed_point to target, no tip on the ground for
 * the kinds that end in the air, nothing of an upward bolt past the cloud
 * (the plane through its target across its way), nothing of an
 * intracloud flash out of its cloud, and section 4's rules for every
 * branch; cloud-to-air's main channel thins and dims, w = l w0. */
static void
test_kinds(void)
{
	static const char *const specs[] = {
		"type = ground_to_cloud, seed_point = POINT{0, 6, 0}, ground = 0, target = POINT{8, 60, 3}",
		"type = cloud_to_cloud, seed_point = POINT{-30, 50, 0}, ground = 0, target = POINT{30, 45, 10}",
		"type = cloud_to_air, seed_point = POINT{0, 50, 0}, ground = 0, target = POINT{15, 20, 0}",
		"type = cloud_to_air, seed_point = POINT{0, 50, 0}, ground = 0, flat = 1",
		"type = intracloud, seed_point = POINT{-30, 50, 0}, ground = 0, target = POINT{30, 54, 10}",
		"type = intracloud, seed_point = POINT{-30, 50, 0}, ground = 0, target = POINT{30, 50, 0}, "
		"cloud_base = 48, cloud_top = 53",
	};
	char text[320], name[320];
	int k, seed, style;

	for (k = 0; k < (int)(sizeof specs / sizeof specs[0]); k++)
		for (style = 0; style < 2; style++) {
			int below = 0, tips = 0, past = 0, ends = 0, bad_main = 0, bad_next = 0, bad_seed = 0, n = 0;
			for (seed = 1; seed <= 50; seed++) {
				Spec s;
				Bolt b;
				Vec way;
				int i, last;
				snprintf(text, sizeof text, "LIGHTNING(%s, seed = %d, style = %s, branch_probability = 0.06)",
				         specs[k], seed, style ? "photo" : "paper");
				must_parse(&s, text);
				must_grow(&b, &s);
				way = vec_unit(vec_sub(s.target, s.seed_point));
				last = b.chan[0].count - 1;
				ends += vec_len(vec_sub(b.seg[0].a, s.seed_point)) > 1e-9 ||
				        vec_len(vec_sub(b.seg[last].b, s.target)) > 1e-9;
				for (i = 0; i < b.nseg; i++) {
					const Segment *g = &b.seg[i], *p = g->parent >= 0 ? &b.seg[g->parent] : NULL;
					below += g->a.y <= s.ground || g->b.y <= s.ground;
					past += s.type == TYPE_GROUND_TO_CLOUD && vec_dot(vec_sub(g->b, s.target), way) > 1e-9;
					past += s.type == TYPE_INTRACLOUD && (fmin(g->a.y, g->b.y) < s.cloud_base ||
					                                      fmax(g->a.y, g->b.y) > s.cloud_top);
					if (g->level == 0 && s.type == TYPE_CLOUD_TO_AIR)
						bad_main += !(g->life >= 0.1 && g->life <= 1 && (!p || g->life <= p->life)) ||
						            !vec_eq(g->w, vec_scale(s.w, g->life));
					else if (g->level == 0)
						bad_main += !vec_eq(g->w, s.w) || g->life != 1;
					else if (g->pos > 0)
						bad_next += !vec_eq(g->w, vec_scale(p->w, 0.95)) || g->life != p->life * 0.95;
					else {
						double c = g->level == 1 ? g->w.x / p->w.x : sqrt(g->life / p->life);
						bad_seed += c < s.branch_width.lo - 1e-12 || c > s.branch_width.hi + 1e-12 ||
						            fabs(g->life - c * c * p->life) > 1e-12 * p->life ||
						            (g->level > 1 && !vec_eq(g->w, p->w));
					}
				}
				for (i = 0; i < b.nchan; i++)
					tips += b.seg[b.chan[i].first + b.chan[i].count - 1].b.y <= s.ground;
				n += b.nchan - 1;
				bolt_free(&b);
			}
			snprintf(name, sizeof name, "%s, %s, seeds 1-50: nothing on or below the ground, "
			         "seed_point to target, nothing past an upward bolt's cloud nor out of an intracloud one's, "
			         "section 4's w and l",
			         specs[k], style ? "photo" : "paper");
			check(!below && !tips && !past && !ends && !bad_main && !bad_next && !bad_seed && n > 50, name,
			      "%d below, %d tips on the ground, %d past or out of the cloud, %d ends off, main %d, branch segments %d, "
			      "branch seeds %d wrong, %d branches", below, tips, past, ends, bad_main, bad_next, bad_seed, n);
		}
}

static int
count_level1(const Bolt *b)
{
	int i, n = 0;

	for (i = 1; i < b->nchan; i++)
		n += b->seg[b->chan[i].parent].level == 0;
	return n;
}

static void
test_branching_modes(void)
{
	Spec s;
	Bolt b;
	int seed, worst = 0;
	double sum = 0, e = 0;
	char text[160];

	for (seed = 1; seed <= 100; seed++) {
		snprintf(text, sizeof text, "LIGHTNING(seed = %d, branching = controlled)", seed);
		must_parse(&s, text);
		must_grow(&b, &s);
		int d = abs(count_level1(&b) - (int)floor(b.expected_branches + 0.5));
		worst = d > worst ? d : worst;
		bolt_free(&b);
	}
	check(worst <= 1, "controlled branching within +-1 of round(E) for seeds 1..100",
	      "worst difference %d", worst);
	for (seed = 1; seed <= 100; seed++) {
		snprintf(text, sizeof text, "LIGHTNING(seed = %d)", seed);
		must_parse(&s, text);
		must_grow(&b, &s);
		sum += count_level1(&b);
		e += b.expected_branches;
		bolt_free(&b);
	}
	/* the coin's count has variance at most E: the mean over 100 seeds
	 * has standard error at most sqrt(E / 100) */
	check(fabs(sum / 100 - e / 100) < 3 * sqrt(e / 100 / 100),
	      "random branching averages E over seeds 1..100", "mean %g, E %g", sum / 100, e / 100);
}

static void
test_streams(void)
{
	Spec s1, s2;
	Bolt b1, b2;
	int same, i;

	must_parse(&s1, "LIGHTNING(seed = 5)");
	must_parse(&s2, "LIGHTNING(seed = 5, branch_probability = 0.2, branch_segments = DISC_UNIFORM{3, 4}, "
	                "branching = controlled)");
	must_grow(&b1, &s1);
	must_grow(&b2, &s2);
	same = b1.chan[0].count == b2.chan[0].count;
	for (i = 0; same && i < b1.chan[0].count; i++)
		same = vec_eq(b1.seg[i].a, b2.seg[i].a) && vec_eq(b1.seg[i].b, b2.seg[i].b);
	check(same, "branch settings leave the main channel unchanged", "");
	check(b2.nchan > b1.nchan, "more branch probability gives more branches", "%d vs %d",
	      b2.nchan, b1.nchan);
	bolt_free(&b1);
	bolt_free(&b2);
}

static void
test_probability_and_depth(void)
{
	Spec s;
	Bolt b;
	int i, deepest = 0;

	must_parse(&s, "LIGHTNING(branch_probability = 0.4, branch_growth = 2)");
	check(bolt_branch_p(&s, s.seed_point.y) == 0.4, "p(t = 0) = p0", "%g", bolt_branch_p(&s, s.seed_point.y));
	check(bolt_branch_p(&s, s.target.y) == 1, "p(t = 1) = p0 (1 + growth), clamped to 1", "%g",
	      bolt_branch_p(&s, s.target.y));
	check(fabs(bolt_branch_p(&s, (s.seed_point.y + s.target.y) / 2) - 0.8) < 1e-12,
	      "p(t = 0.5) = p0 (1 + growth / 2)", "%g", bolt_branch_p(&s, (s.seed_point.y + s.target.y) / 2));
	must_parse(&s, "LIGHTNING(branch_probability = 0.3, max_depth = 2)");
	must_grow(&b, &s);
	for (i = 0; i < b.nseg; i++)
		deepest = b.seg[i].level > deepest ? b.seg[i].level : deepest;
	check(deepest == 2, "max_depth = 2 is the deepest level", "deepest %d", deepest);
	bolt_free(&b);
	must_parse(&s, "LIGHTNING(max_depth = 0)");
	must_grow(&b, &s);
	check(b.nchan == 1, "max_depth = 0 grows only the main channel", "%d channels", b.nchan);
	bolt_free(&b);
}

static void
test_target(void)
{
	Spec s;
	Bolt b;
	Vec end, dir;

	must_parse(&s, "LIGHTNING(POINT{0, 100, 0}, 4, 0, target = POINT{60, 10, 0}, twist = NORMAL{0.05, 0.01})");
	must_grow(&b, &s);
	end = b.seg[b.chan[0].count - 1].b;
	dir = vec_unit(vec_sub(s.target, s.seed_point));
	check(vec_eq(b.chan[0].dir, dir), "the seed segment points at the target", "");
	check(end.y == 10, "the main channel ends on the target's plane", "end y %g", end.y);
	check(fabs(end.x - 60) < 1e-9 && fabs(end.z) < 1e-9, "a given target is hit to 1e-9", "end %g %g",
	      end.x, end.z);
	bolt_free(&b);
	/* a wild channel and its branches: still hit, still joined */
	must_parse(&s, "LIGHTNING(POINT{0, 100, 0}, 4, 0, target = POINT{-20, 30, 7},"
	               " twist = NORMAL{0.6, 0.3}, branch_probability = 0.2)");
	must_grow(&b, &s);
	{
		int i, gaps = 0;
		end = b.seg[b.chan[0].count - 1].b;
		for (i = 0; i < b.nseg; i++)
			gaps += b.seg[i].pos > 0 && !vec_eq(b.seg[i].a, b.seg[b.seg[i].parent].b);
		check(vec_len(vec_sub(end, s.target)) < 1e-9 && !gaps && b.nchan > 1,
		      "a tortuous branching bolt hits its target, joints intact", "miss %g, %d gaps, %d channels",
		      vec_len(vec_sub(end, s.target)), gaps, b.nchan);
	}
	bolt_free(&b);
}

/* --split: the same bolt, n times the segments, joined as before. */
static void
test_split(void)
{
	Spec s;
	Bolt b, c;
	int i, gaps = 0, bad_attr = 0, n = 7;
	double len_b = 0, len_c = 0;

	must_parse(&s, "LIGHTNING()");
	must_grow(&b, &s);
	must_grow(&c, &s);
	if (bolt_split(&c, n) < 0) {
		printf("not ok - split\n");
		exit(1);
	}
	for (i = 0; i < b.nseg; i++)
		len_b += vec_len(vec_sub(b.seg[i].b, b.seg[i].a));
	for (i = 0; i < c.nseg; i++) {
		const Segment *g = &c.seg[i], *o = &b.seg[i / n];
		len_c += vec_len(vec_sub(g->b, g->a));
		gaps += g->parent >= 0 && !vec_eq(g->a, c.seg[g->parent].b);
		bad_attr += !vec_eq(g->w, o->w) || g->life != o->life || g->level != o->level ||
		            g->channel != o->channel;
	}
	check(c.nseg == n * b.nseg && c.chan[0].count == n * b.chan[0].count, "split 7: 7 times the segments",
	      "%d of %d", c.nseg, b.nseg);
	check(!gaps, "split 7: every piece starts where its parent ends", "%d gaps", gaps);
	check(!bad_attr, "split 7: each piece keeps its segment's w, l, level and channel", "%d wrong", bad_attr);
	check(fabs(len_c - len_b) < 1e-9 * len_b && vec_eq(c.seg[c.chan[0].count - 1].b, b.seg[b.chan[0].count - 1].b),
	      "split 7: the same length and the same end", "%.12g vs %.12g", len_c, len_b);
	bolt_free(&b);
	bolt_free(&c);
}

/* Lights: the light constant is the line integral it names; K lights carry
 * all the light in runs of consecutive segments; the default colour is
 * eq. (1)'s integral across the channel. */
static void
test_lights(void)
{
	Spec s;
	Bolt b;
	Light *L;
	double e = 0, total = 0, carried = 0;
	int n, i, k, bad = 0, ks[] = {1, 4, 16, 64};

	/* illuminance at distance D = 1 facing an infinite line: the integral
	 * of 2 / (1 + 1 + t^2) / sqrt(1 + t^2), t = tan(u) */
	for (i = 0; i < 100000; i++) {
		double u = -PI_2 + (i + 0.5) * PI_2 * 2 / 100000, t = tan(u);
		e += 2 / (2 + t * t) / sqrt(1 + t * t) * (1 + t * t) * PI_2 * 2 / 100000;
	}
	check(fabs(e - LIGHT_LINE_GAIN) < 1e-6, "LIGHT_LINE_GAIN is the long line's illuminance", "%.9f", e);
	must_parse(&s, "LIGHTNING()");
	must_grow(&b, &s);
	for (i = 0; i < b.nseg; i++)
		total += b.seg[i].life * vec_len(vec_sub(b.seg[i].b, b.seg[i].a));
	for (k = 0; k < 4; k++) {
		n = light_runs(&b, ks[k], &L);
		carried = 0;
		for (i = 0; i < n; i++) {
			int c = b.seg[L[i].first].channel;
			carried += L[i].power;
			bad += L[i].last < L[i].first || b.seg[L[i].last].channel != c ||
			       (i > 0 && L[i].first <= L[i - 1].last);
		}
		check(n >= 1 && n <= ks[k] && fabs(carried - total) < 1e-9 * total && !bad,
		      "K lights: at most K, all the light, runs within a channel", "K %d: %d lights, %g of %g, %d bad",
		      ks[k], n, carried, total, bad);
		free(L);
	}
	n = light_runs(&b, 0, &L);
	check(n == b.nseg && L[7].first == 7 && L[7].last == 7, "lights = 0: one light per segment", "%d", n);
	free(L);
	check(fabs(s.light_colour.x - 4 * 0.656) < 4e-3 && fabs(s.light_colour.y - 4 * 0.937) < 4e-3 &&
	      s.light_colour.z == 4 && s.fade_distance == 4 * s.glow_width,
	      "default light: the channel's integrated colour at fade_distance 4 W", "%g %g %g, %g",
	      s.light_colour.x, s.light_colour.y, s.light_colour.z, s.fade_distance);
	bolt_free(&b);
}

/* The Abel transform of each tabulated density, integrated along lines at
 * distance d with the table interpolated linearly as POV-Ray's colour map
 * does, is exp(-d^n): the profile eq. (1) asks for. */
static void
test_abel_tables(void)
{
	static const double ns[] = {2, 4, 10};
	ProfileTable t;
	double ext, peak;
	int i;

	for (i = 0; i < 3; i++) {
		double worst = 0, d;
		char name[96];
		profile_abel_table(ns[i], &t, &ext, &peak);
		for (d = 0; d < 1.6; d += 0.05) {
			double sum = 0, h = ext / 4000, s;
			int k = 0;
			/* the map as POV-Ray reads it: linear between entries */
			for (s = h / 2; s <= ext; s += h) {
				double u = sqrt(d * d + s * s) / ext, f;
				if (u >= 1)
					break;
				while (t.u[k + 1] < u)
					k++;
				f = (u - t.u[k]) / (t.u[k + 1] - t.u[k]);
				sum += 2 * (t.v[k] * (1 - f) + t.v[k + 1] * f) * h;
			}
			worst = fmax(worst, fabs(sum * peak - exp(-pow(d, ns[i]))));
		}
		/* the entries thinned, not the tolerance relaxed: 256 evenly
		 * spaced entries were 3.9e-4 off for n = 10 */
		snprintf(name, sizeof name, "the n = %g density's line integrals are exp(-d^n) to 5e-4, in %d <= 160 entries",
		         ns[i], t.n);
		check(worst < 5e-4 && t.n <= 160, name, "worst %g, %d entries", worst, t.n);
	}
}

/* zap render of one straight segment seen side on: every pixel of a row is
 * m exp(-(d/w)^n) + g exp(-(d/W)^2) (eq. (1) + eq. (3), l = 1), and so is
 * zap render --media (the media's line integrals equal the paper's formula
 * side on); seen at 45 degrees, --media is 1/sin 45 times that row. */
static void
test_reference_segment(void)
{
	Spec s;
	Bolt b;
	Camera cam;
	RefOptions o = {1, 1, {0, 0, 0}, 0, 0};
	float *img;
	double worst[2] = {0, 0}, ratio = 0;
	int x, c, media;

	must_parse(&s, "LIGHTNING(POINT{0,1,0},1,0,VECTOR{0.1,0.1,0.1},VECTOR{1,0.8,0.6},"
	               "VECTOR{10,4,2},COLOUR{0.2,0.3,0.4},0.15,NORMAL{0,0},UNIFORM{2,2},"
	               "DISC_UNIFORM{1,1},UNIFORM{0.2,0.3},UNIFORM{0.5,0.5},0,)");
	if (bolt_grow(&b, &s) != ZAP_OK) {
		check(0, "zap render of one segment", "bolt_grow failed");
		return;
	}
	o.glow_colour = s.glow_colour;
	ref_camera_default(&cam, 101, 3);
	cam.orthographic = 1;
	cam.location = vec(0, 0.5, -5);
	cam.look_at = vec(0, 0.5, 0);
	cam.right = vec(1.01, 0, 0);
	cam.up = vec(0, 0.03, 0);
	for (media = 0; media < 2; media++) {
		o.media = media;
		img = ref_render(&b, &s, &cam, &o);
		if (!img) {
			check(0, "zap render of one segment", "out of memory");
			bolt_free(&b);
			return;
		}
		for (x = 0; x < 101; x++) {
			double d = fabs((x + 0.5) / 101 - 0.5) * 1.01;
			for (c = 0; c < 3; c++) {
				double m = c == 0 ? 1 : c == 1 ? 0.8 : 0.6, n = c == 0 ? 10 : c == 1 ? 4 : 2;
				double g = 0.2 + 0.1 * c;
				double want = m * exp(-pow(d / 0.1, n)) + g * exp(-pow(d / 0.15, 2));
				worst[media] = fmax(worst[media], fabs(img[(1 * 101 + x) * 3 + c] - want));
			}
		}
		free(img);
	}
	check(worst[0] < 2e-4, "zap render of one segment is eq. (1) + eq. (3) to 2e-4", "worst %g", worst[0]);
	check(worst[1] < 2e-4, "zap render --media of one segment side on is eq. (1) + eq. (3) to 2e-4", "worst %g",
	      worst[1]);
	/* the middle of the row, at 45 degrees: the ray crosses the segment
	 * at its middle, y = 0.5 */
	cam.location = vec(0, 5.5, -5);
	o.media = 1;
	img = ref_render(&b, &s, &cam, &o);
	if (img) {
		double sum = 0, want = 0;
		for (x = 0; x < 101; x++) {
			double d = fabs((x + 0.5) / 101 - 0.5) * 1.01;
			want += 1 * exp(-pow(d / 0.1, 10)) + 0.2 * exp(-pow(d / 0.15, 2));
			sum += img[(1 * 101 + x) * 3];
		}
		ratio = sum / want;
		free(img);
	}
	check(fabs(ratio - sqrt(2)) < 1e-3, "zap render --media at 45 degrees is 1/sin 45 times the paper's formula",
	      "ratio %g", ratio);
	/* in fog of distance 10, side on from 5 units away: the same rows
	 * times exp(-5 / 10), the media's glow times exp(W^2 / (4 D^2)) for
	 * its depth */
	cam.location = vec(0, 0.5, -5);
	o.fog = 10;
	for (media = 0; media < 2; media++) {
		o.media = media;
		worst[media] = 0;
		img = ref_render(&b, &s, &cam, &o);
		for (x = 0; img && x < 101; x++) {
			double d = fabs((x + 0.5) / 101 - 0.5) * 1.01, spread = media ? exp(0.15 * 0.15 / 400) : 1;
			for (c = 0; c < 3; c++) {
				double m = c == 0 ? 1 : c == 1 ? 0.8 : 0.6, n = c == 0 ? 10 : c == 1 ? 4 : 2;
				double want = exp(-0.5) * (m * exp(-pow(d / 0.1, n)) + (0.2 + 0.1 * c) * exp(-pow(d / 0.15, 2)) * spread);
				worst[media] = fmax(worst[media], fabs(img[(1 * 101 + x) * 3 + c] - want));
			}
		}
		check(img && worst[media] < 2e-4, media ? "zap render --media --fog 10 side on: exp(-t/10) of the rows to 2e-4"
		                                         : "zap render --fog 10 side on: exp(-t/10) of the rows to 2e-4",
		      "worst %g", worst[media]);
		free(img);
	}
	bolt_free(&b);
}

/* A glow ball 5 units down the ray in fog of distance 0.7 (W 1, cut at
 * 3 W): exp(-(s/W)^2) exp(-t/D) integrates to exp(-t0/D + W^2/(4D^2))
 * (erf(3 + W/2D) + erf(3 - W/2D)) / 2, the fog shifting the Gaussian. */
static void
test_fog_ball(void)
{
	double D = 0.7, got = media_ball(vec(0, 0, 5), 1, 3, D, vec(0, 0, 0), vec(0, 0, 1));
	double want = exp(-5 / D + 1 / (4 * D * D)) * (erf(3 + 1 / (2 * D)) + erf(3 - 1 / (2 * D))) / 2;

	check(fabs(got / want - 1) < 1e-5, "a glow ball in fog: its line integral weighted by exp(-t/D) to 1e-5",
	      "%.10g against %.10g", got, want);
}

/* Sections for the media containers: segments up to 200 times longer than
 * others still leave no section empty, and a branch goes with the main
 * segment it leaves from. */
static void
test_sections(void)
{
	Spec s;
	Bolt b;
	int *section, nsec, i, empty = 0, apart = 0, *count;
	double seclen;

	must_parse(&s, "LIGHTNING(POINT{0, 100, 0}, 3, 0, segment_length = UNIFORM{0.1, 20},"
	               " branch_probability = 0.3)");
	if (bolt_grow(&b, &s) != ZAP_OK) {
		check(0, "sections", "bolt_grow failed");
		return;
	}
	section = malloc((size_t)b.nseg * sizeof *section);
	count = calloc(SHADE_SECTIONS, sizeof *count);
	nsec = section && count ? shade_sections(&b, 0, section, &seclen) : -1;
	for (i = 0; i < b.nseg && nsec > 0; i++) {
		count[section[i]]++;
		if (b.seg[i].level == 1 && b.seg[i].pos == 0 && section[i] != section[b.seg[i].parent])
			apart++;
	}
	for (i = 0; i < nsec; i++)
		empty += count[i] == 0;
	check(nsec > 1 && !empty, "uneven segment lengths leave no section empty", "%d sections, %d empty", nsec,
	      empty);
	check(!apart, "a branch shares the section of the main segment it leaves", "%d apart", apart);
	free(section);
	free(count);
	bolt_free(&b);
}

/* Capsule classes: every channel term stretches its class's capsule by at
 * most sqrt(SHADE_CLASS) along its axis, and the classes of a group are at
 * most the powers of SHADE_CLASS between the shortest and longest half
 * lengths, fewer than the segments. */
static void
test_classes(void)
{
	Spec s;
	Bolt b;
	FILE *f = tmpfile();
	char line[4096];
	double worst = 0, lo = HUGE_VAL, hi = 0;
	int i, terms = 0, frames = 0, classes = 0, bound;

	must_parse(&s, "LIGHTNING(POINT{0, 30, 0}, 5, 0, segment_length = UNIFORM{0.05, 2},"
	               " branch_probability = 0.2)");
	must_grow(&b, &s);
	if (!f || shade_write(f, &b, &s, "Zap", &no_pixel) != 0) {
		check(0, "capsule classes", "shade_write failed");
		return;
	}
	for (i = 0; i < b.nseg; i++) {
		double h = vec_len(vec_sub(b.seg[i].b, b.seg[i].a)) / (2 * b.seg[i].w.x / s.w.x);
		lo = fmin(lo, h);
		hi = fmax(hi, h);
	}
	/* a term's stretch is its frame's: the scale along y over the
	 * scale across, the segment's unit */
	rewind(f);
	while (fgets(line, sizeof line, f)) {
		double m[3];
		int g, j, k;
		char c;
		if (strncmp(line, "#declare Zap_C_0_", 17) == 0)
			classes++;
		if (sscanf(line, "#local Zap_T_%d = transform{scale<%lf,%lf,%lf>", &k, &m[0], &m[1], &m[2]) == 4) {
			worst = fmax(worst, fabs(log(m[1] / m[0])));
			frames++;
		}
		if (sscanf(line, "#local Zap_E_%*d = density{Zap_C_%d_%d transform Zap_T_%d%c", &g, &j, &k, &c) == 4 &&
		    c == '}')
			terms++;
	}
	bound = (int)floor(log(hi / lo) / log(SHADE_CLASS)) + 2;
	check(terms == 2 * b.nseg && frames >= b.nseg && worst <= log(SHADE_CLASS) / 2 + 1e-9,
	      "every channel term is its class placed by its frame, which stretches it by at most sqrt(SHADE_CLASS)",
	      "%d terms and %d frames for %d segments in 2 groups, stretch %g", terms, frames, b.nseg, exp(worst));
	check(classes > 1 && classes <= bound && classes < b.nseg, "capsule classes are few and bounded",
	      "%d classes for %d segments, bound %d", classes, b.nseg, bound);
	fclose(f);
	bolt_free(&b);
}

/* A point of a generated capsule at *p: Zap_Start[k], Zap_End[k] or a
 * literal <x,y,z>, as POV-Ray reads it; moves *p past it. */
static int
read_point(const char **p, const Bolt *b, Vec *v)
{
	int k, n = 0;

	if (sscanf(*p, "Zap_Start[%d]%n", &k, &n) == 1 && n > 0 && k >= 0 && k < b->nseg)
		*v = b->seg[k].a;
	else if (sscanf(*p, "Zap_End[%d]%n", &k, &n) == 1 && n > 0 && k >= 0 && k < b->nseg)
		*v = b->seg[k].b;
	else if (sscanf(*p, "<%lf,%lf,%lf>%n", &v->x, &v->y, &v->z, &n) != 3 || n == 0)
		return 0;
	*p += n;
	return 1;
}

/* The channel's containers hold their segments: where the capsules name
 * the arrays' points (Zap_Start[k], Zap_End[k]), every segment's ends and
 * middle lie inside at least two containers, one per channel group. The
 * segments are long beside their width, so a capsule around the wrong
 * segment leaves its own outside. */
static void
test_containers(void)
{
	Spec s;
	Bolt b;
	FILE *f = tmpfile();
	char line[8192];
	int in = 0, ncont = 0, caps = 0, refs = 0, bad = -1, worst = 1 << 30, i, t;
	int *hits;
	char *last;

	must_parse(&s, "LIGHTNING(POINT{0, 40, 0}, 5, 0, segment_length = UNIFORM{2, 4}, branch_probability = 0.3)");
	must_grow(&b, &s);
	hits = calloc((size_t)b.nseg * 3, sizeof *hits);
	last = malloc((size_t)b.nseg * 3);
	if (!f || !hits || !last || pov_write_bolt(f, &b, &s, "Zap", 0, &no_pixel) != 0) {
		check(0, "containers hold their segments", "pov_write_bolt failed");
		return;
	}
	rewind(f);
	while (fgets(line, sizeof line, f)) {
		const char *p = line;
		if (!strncmp(line, "#declare Zap_Channel = ", 23))
			in = 1;
		else if (!strncmp(line, "#declare Zap_Glow = ", 20))
			in = 0;
		if (!in)
			continue;
		if (!strcmp(line, "merge{\n")) {
			ncont++;
			memset(last, 0, (size_t)b.nseg * 3);
		}
		/* cylinder{A,B,r}, sphere{A,r} */
		while (*p == 'c' || *p == 's') {
			Vec a, z;
			double r;
			int cyl = *p == 'c', n = 0;
			p += cyl ? 9 : 7;
			refs += *p == 'Z';
			if (!read_point(&p, &b, &a) || *p++ != ',')
				break;
			z = a;
			if (cyl && (!read_point(&p, &b, &z) || *p++ != ','))
				break;
			if (sscanf(p, "%lf}%n", &r, &n) != 1 || n == 0)
				break;
			p += n;
			caps++;
			for (i = 0; i < b.nseg; i++)
				for (t = 0; t < 3; t++) {
					const Segment *g = &b.seg[i];
					Vec q = vec_add(g->a, vec_scale(vec_sub(g->b, g->a), t / 2.0));
					if (!last[3 * i + t] && vec_seg_dist2(q, a, z) <= r * r) {
						last[3 * i + t] = 1;
						hits[3 * i + t]++;
					}
				}
		}
	}
	for (i = 0; i < 3 * b.nseg; i++)
		if (hits[i] < worst)
			worst = hits[i], bad = i / 3;
	check(caps > 0 && refs > 0 && worst >= 2,
	      "the channel's containers, which name the arrays' points, hold their segments",
	      "%d containers, %d capsules (%d naming the arrays) for %d segments; segment %d is in %d", ncont, caps,
	      refs, b.nseg, bad, worst);
	free(hits);
	free(last);
	fclose(f);
	bolt_free(&b);
}

/* The skeleton loops over runs of segments in zap.inc; a segment clipped
 * to nothing, whose cylinder POV-Ray would reject, splits the run. */
static void
test_skeleton_runs(void)
{
	Spec s;
	Bolt b;
	FILE *f = tmpfile();
	char line[4096], want[3][128];
	int k, got[3] = {0, 0, 0}, i;

	must_parse(&s, "LIGHTNING(POINT{0, 10, 0}, 5, 0, segment_length = UNIFORM{0.5, 1})");
	must_grow(&b, &s);
	k = b.nseg / 2;
	b.seg[k].b = b.seg[k].a;
	if (!f || pov_write_bolt(f, &b, &s, "Zap", 0, &no_pixel) != 0) {
		check(0, "skeleton runs", "pov_write_bolt failed");
		return;
	}
	snprintf(want[0], sizeof want[0], "Zap_Skeleton_Range(Zap_Start, Zap_End, Zap_W, 0, %d)\n", k);
	snprintf(want[1], sizeof want[1], "Zap_Skeleton_Range(Zap_Start, Zap_End, Zap_W, %d, %d)\n", k + 1, b.nseg);
	snprintf(want[2], sizeof want[2], "Zap_Skeleton_Range(");
	rewind(f);
	while (fgets(line, sizeof line, f))
		for (i = 0; i < 3; i++)
			got[i] += i < 2 ? !strcmp(line, want[i]) : !strncmp(line, want[i], strlen(want[i]));
	check(got[0] == 1 && got[1] == 1 && got[2] == 2, "the skeleton's runs skip a segment of no length",
	      "segment %d of %d: runs 0-%d %d, %d-%d %d, %d in all", k, b.nseg, k, got[0], k + 1, b.nseg, got[1],
	      got[2]);
	fclose(f);
	bolt_free(&b);
}

/* Peaks of the main channel's curve from the contact on: frames brighter
 * than both neighbours (the contact counts against the leader before it). */
static int
count_peaks(const Spec *s, double *worst_rise)
{
	int f, n = 0, c = (int)s->leader_frames, last = (int)s->frames;
	double prev_peak = HUGE_VAL;

	*worst_rise = 0;
	for (f = c; f <= last; f++) {
		double v = anim_main(s, f);
		if (v > anim_main(s, f - 1) && (f == last || v > anim_main(s, f + 1))) {
			n++;
			*worst_rise = fmax(*worst_rise, v - prev_peak);
			prev_peak = v;
		}
	}
	return n;
}

static void
test_curves(void)
{
	static const char *const specs[] = {
		"LIGHTNING()",
		"LIGHTNING(return_strokes = strokes)",
		"LIGHTNING(return_strokes = strokes, strokes = 3, later_strokes = 0.8, frames = 60)",
		"LIGHTNING(strokes = 6, stroke_interval = 0.1, frames = 90, leader_frames = 20)",
		"LIGHTNING(strokes = 1, fps = 24, frames = 24)",
	};
	char name[160];
	int i, f;

	for (i = 0; i < (int)(sizeof specs / sizeof specs[0]); i++) {
		Spec s;
		double rise, low = HUGE_VAL, climb = 0;
		int peaks;

		must_parse(&s, specs[i]);
		peaks = count_peaks(&s, &rise);
		for (f = 1; f <= (int)s.frames; f++) {
			low = fmin(low, fmin(anim_main(&s, f), anim_branch(&s, f)));
			if (f > s.leader_frames)
				climb = fmax(climb, anim_branch(&s, f) - anim_branch(&s, f - 1));
		}
		snprintf(name, sizeof name, "%s: never negative, %.0f peaks, each no higher than the last, "
		         "branches only fading after the contact", specs[i], s.strokes);
		check(low > 0 && peaks == (int)s.strokes && rise <= 0 && climb <= 0 &&
		      anim_main(&s, (int)s.leader_frames) == 1, name,
		      "lowest %g, %d peaks, a peak rose by %g, branches rose by %g", low, peaks, rise, climb);
	}
}

/* Kinds with no ground contact: no return stroke, so the leader's light
 * until its way is made, then a continuing current that the branches
 * carry with the main channel: 1 at the contact, never above the peak
 * before it, never below 0. */
static void
test_kind_curves(void)
{
	static const char *const kinds[] = {"ground_to_cloud", "cloud_to_cloud", "cloud_to_air", "intracloud"};
	char text[160], name[200];
	int k, f;

	for (k = 0; k < 4; k++) {
		Spec s;
		int apart = 0, early = 0, rose = 0, low = 0;
		double peak = 1;
		snprintf(text, sizeof text, "LIGHTNING(type = %s, frames = 60, leader_frames = 12)", kinds[k]);
		must_parse(&s, text);
		for (f = 1; f <= (int)s.frames; f++) {
			double m = anim_main(&s, f);
			apart += anim_branch(&s, f) != m;
			early += f < s.leader_frames && m != s.leader_brightness;
			low += !(m > 0);
			if (f >= s.leader_frames && (f - (int)s.leader_frames) % anim_period(&s) == 0) {
				rose += m > peak;   /* each flicker's peak no higher than the last */
				peak = m;
			}
		}
		snprintf(name, sizeof name, "type = %s: the leader's light, then 1 at the contact, fading flicker, "
		         "branches with the main channel", kinds[k]);
		check(!apart && !early && !rose && !low && anim_main(&s, (int)s.leader_frames) == 1, name,
		      "%d frames apart, %d early, %d peaks rose, %d not above 0", apart, early, rose, low);
	}
}

/* Storms (README, "Storms"): over 200 storms (seeds 1-200, 0.8 flashes a
 * second for 10 s), the count per storm is Poisson(8) by a chi-squared
 * test of 9 bins (1% level: 20.09 for 8 degrees of freedom), and their
 * times uniform over the 10 s by a Kolmogorov-Smirnov test (1% level:
 * D sqrt(n) < 1.63); over 5 storms of 1000 s, where the window's end
 * biases no gap, the gaps exponential at the rate by the same test; the
 * kinds come in the mix's proportions (within 4 sd); listed flashes start
 * at their frames; a seed gives the same flashes. */

/* D sqrt(n) of n sorted values against the distribution F */
static double
ks(const double *x, int n, double (*F)(double))
{
	double d = 0;
	int i;

	for (i = 0; i < n; i++)
		d = fmax(d, fmax(F(x[i]) - (double)i / n, (double)(i + 1) / n - F(x[i])));
	return d * sqrt(n);
}

static double
uniform10(double t)
{
	return t / 10;
}

static double
exp08(double t)
{
	return 1 - exp(-0.8 * t);
}
static int
gap_cmp(const void *a, const void *b)
{
	double x = *(const double *)a, y = *(const double *)b;

	return x < y ? -1 : x > y;
}

static void
test_storm(void)
{
	static double times[200 * 40], gaps[STORM_MAX_FLASHES * 5];
	double obs[9] = {0}, chi = 0, p = exp(-8.0), cum = 0, kind[NTYPES] = {0}, n = 0, w[NTYPES] = {1, 0.5, 0.5, 1.5, 0.5};
	int seed, nt = 0, ng = 0, k, i, same = 1;
	char text[256];
	Storm st, again;

	for (seed = 1; seed <= 200; seed++) {
		snprintf(text, sizeof text, "STORM(seed = %d, duration = 10, rate = 0.8, cloud_to_ground = 1, "
		         "ground_to_cloud = 0.5, cloud_to_cloud = 0.5, cloud_to_air = 1.5, intracloud = 0.5)", seed);
		if (storm_parse(&st, "unit", text) != ZAP_OK) {
			printf("not ok - storm parse: %s\n", text);
			exit(1);
		}
		obs[st.nflash <= 4 ? 0 : st.nflash >= 12 ? 8 : st.nflash - 4]++;
		for (k = 0; k < st.nflash; k++) {
			times[nt++] = st.flash[k].t;
			kind[st.flash[k].type]++;
			n++;
		}
		if (seed == 7) {
			storm_parse(&again, "unit", text);
			same = again.nflash == st.nflash;
			for (k = 0; same && k < st.nflash; k++)
				same = again.flash[k].t == st.flash[k].t && again.flash[k].seed == st.flash[k].seed &&
				       vec_eq(again.flash[k].target, st.flash[k].target);
			storm_free(&again);
		}
		storm_free(&st);
	}
	/* Poisson(8): bins <= 4, 5, ..., 11, >= 12 */
	for (i = 0; i <= 11; i++) {
		double e;
		cum += p;
		if (i >= 4) {
			e = 200 * (i == 4 ? cum : p);
			chi += (obs[i - 4] - e) * (obs[i - 4] - e) / e;
		}
		p *= 8.0 / (i + 1);
	}
	chi += (obs[8] - 200 * (1 - cum)) * (obs[8] - 200 * (1 - cum)) / (200 * (1 - cum));
	for (seed = 1; seed <= 5; seed++) {
		snprintf(text, sizeof text, "STORM(seed = %d, duration = 1000, rate = 0.8, fps = 1)", seed);
		if (storm_parse(&st, "unit", text) != ZAP_OK) {
			printf("not ok - storm parse: %s\n", text);
			exit(1);
		}
		for (k = 1; k < st.nflash; k++)
			gaps[ng++] = st.flash[k].t - st.flash[k - 1].t;
		storm_free(&st);
	}
	qsort(times, (size_t)nt, sizeof *times, gap_cmp);
	qsort(gaps, (size_t)ng, sizeof *gaps, gap_cmp);
	check(chi < 20.09, "200 storms: flashes per storm Poisson(8), chi-squared at 1%", "chi-squared %.2f", chi);
	check(ks(times, nt, uniform10) < 1.63, "200 storms: flash times uniform over the storm, Kolmogorov-Smirnov at 1%",
	      "D sqrt(n) %.3f over %d flashes", ks(times, nt, uniform10), nt);
	check(ng > 3000 && ks(gaps, ng, exp08) < 1.63, "5 storms of 1000 s: gaps exponential at the rate, "
	      "Kolmogorov-Smirnov at 1%", "D sqrt(n) %.3f over %d gaps", ks(gaps, ng, exp08), ng);
	for (k = 0, i = 0; k < NTYPES; k++) {
		double q = w[k] / 4, sd = sqrt(n * q * (1 - q));
		i += fabs(kind[k] - n * q) > 4 * sd;
	}
	check(!i, "200 storms: kinds in the mix's proportions 1 : 0.5 : 0.5 : 1.5 : 0.5", "%g %g %g %g %g of %g", kind[0],
	      kind[1], kind[2], kind[3], kind[4], n);
	check(same, "a storm's seed gives the same flashes", "");
	if (storm_parse(&st, "unit", "STORM(fps = 24, duration = 5, flash = 0, flash = 0.5, flash = 4.99)") != ZAP_OK) {
		printf("not ok - storm parse of listed flashes\n");
		exit(1);
	}
	check(st.nflash == 3 && st.flash[0].start == 1 && st.flash[1].start == 13 && st.flash[2].start == 120 &&
	      st.frames == 120, "listed flashes start at their frames (24 fps: 1, 13, 120 of 120)",
	      "%d flashes, starts %d %d %d, %d frames", st.nflash, st.nflash > 0 ? st.flash[0].start : 0,
	      st.nflash > 1 ? st.flash[1].start : 0, st.nflash > 2 ? st.flash[2].start : 0, st.frames);
	storm_free(&st);
	/* 10.01 s at 30 fps is 300 frames: a flash at 10.005 s would start
	 * at frame 301, and is dropped (it once looped for ever) */
	if (storm_parse(&st, "unit", "STORM(duration = 10.01, flash = 1, flash = 10.005)") != ZAP_OK) {
		printf("not ok - storm parse of a flash past the last frame\n");
		exit(1);
	}
	check(st.nflash == 1 && st.frames == 300 && st.flash[0].start == 31,
	      "a listed flash past the storm's last frame is dropped, the others kept",
	      "%d flashes, %d frames", st.nflash, st.frames);
	storm_free(&st);
}

/* Frames: the leader reaches ground zero at leader_frames and not before;
 * a frame's bolt is its reached segments, joined, with their intensity;
 * from the contact on, nothing more appears. */
static void
test_frames(void)
{
	Spec s;
	Bolt b, fb;
	int f, bad = 0, grew = 1, prev = 0, i, contact = 0, after = 0;

	must_parse(&s, "LIGHTNING(leader_frames = 10)");
	must_grow(&b, &s);
	for (f = 1; f <= (int)s.frames; f++) {
		int main_end = b.chan[0].count - 1, hit;
		if (anim_frame(&b, &s, f, &fb) < 0) {
			check(0, "anim_frame", "out of memory");
			return;
		}
		hit = anim_reached(&b, &s, main_end, f);
		bad += hit != (f >= 10);
		grew &= fb.nseg >= prev;
		prev = fb.nseg;
		if (f == 10)
			contact = fb.nseg;
		after += f > 10 && fb.nseg != contact;
		for (i = 0; i < fb.nseg; i++) {
			const Segment *g = &fb.seg[i];
			double want = g->level == 0 ? anim_main(&s, f) : anim_branch(&s, f);
			bad += g->bright != want;
			bad += g->pos > 0 && !vec_eq(g->a, fb.seg[g->parent].b);
			bad += g->pos == 0 && g->parent >= 0 && !vec_eq(g->a, fb.seg[g->parent].b);
			bad += fb.chan[g->channel].first > i || fb.chan[g->channel].first + fb.chan[g->channel].count <= i;
		}
		bolt_free(&fb);
	}
	check(!bad && grew && !after && contact > 0 && contact < b.nseg, "the leader reaches ground zero at "
	      "leader_frames = 10 exactly; each frame's segments joined, growing, with their curve's intensity; "
	      "every later frame holds the contact's segments, fewer than the still's",
	      "%d wrong, grew %d, %d later frames differ from the contact's %d segments (still %d)", bad, grew, after,
	      contact, b.nseg);
	bolt_free(&b);
}

/* Implicit models: the falloff at known points, an ellipsoid's matrix
 * mapping its axes' ends onto the unit sphere, and each primitive's largest
 * value along a ray equal to a brute-force search along it. */
static void
test_model(void)
{
	Model m;
	Rng r;
	double worst = 0;
	int i, k, s;

	if (model_parse(&m, "unit", "MODEL(SPHERE(centre = POINT{1, 2, 3}, radius = 2, strength = 0.8),"
	                " ELLIPSOID(centre = POINT{0, 1, 0}, radii = VECTOR{3, 1, 0.5}, rotate = VECTOR{20, 35, -50}),"
	                " CYLINDER(start = POINT{-1, 0, 0}, end = POINT{2, 1, 1}, radius = 0.7, strength = -1.5))") != 0) {
		check(0, "model_parse", "failed");
		return;
	}
	check(m.prim[0].strength == 0.8 && prim_field(&m.prim[0], vec(1, 2, 3)) == 0.8 &&
	      fabs(prim_field(&m.prim[0], vec(2, 2, 3)) - 0.8 * 0.5625) < 1e-12 &&
	      prim_field(&m.prim[0], vec(3, 2, 3)) == 0 && m.threshold == 0.5 && m.shells == 24,
	      "sphere field s (1 - (r/R)^2)^2: s at the centre, 0.5625 s at R/2, 0 at R; defaults k 0.5, 24 shells", "");
	{
		/* the ends of the rotated axes, p = q m + c for q = +-e_i */
		double far = 0;
		for (i = 0; i < 3; i++) {
			Vec axis = vec(m.prim[1].m[i][0], m.prim[1].m[i][1], m.prim[1].m[i][2]);
			Vec c = m.prim[1].centre;
			far = fmax(far, fabs(prim_field(&m.prim[1], vec_add(c, vec_scale(axis, 0.999999)))));
			far = fmax(far, fabs(prim_field(&m.prim[1], vec_sub(c, vec_scale(axis, 0.5))) - 0.5625));
		}
		check(far < 1e-5, "ellipsoid: its field is 0 at the ends of its axes and 0.5625 halfway", "%g", far);
	}
	rng_init(&r, 7, 1);
	for (k = 0; k < 300; k++) {
		Vec o = vec(rng_range(&r, -6, 6), rng_range(&r, -6, 6), rng_range(&r, -6, 6));
		Vec d = vec_unit(vec_sub(vec(rng_range(&r, -1, 2), rng_range(&r, 0, 2), rng_range(&r, -1, 1)), o));
		for (i = 0; i < m.n; i++) {
			double best = -HUGE_VAL, got = prim_ray_max(&m.prim[i], o, d);
			for (s = 0; s <= 40000; s++) {
				double v = prim_field(&m.prim[i], vec_add(o, vec_scale(d, s * 20.0 / 40000)));
				best = fmax(best, m.prim[i].strength > 0 ? v : -v);
			}
			best = m.prim[i].strength > 0 ? best : -best;
			/* negative: the paper's v_i is still the value at the
			 * closest point, the most negative one */
			worst = fmax(worst, fabs(got - best));
		}
	}
	check(worst < 1e-4, "each primitive's value at the ray's closest point is its extreme along the ray",
	      "worst %g", worst);
	model_free(&m);
}

/* fmt_g against printf's %.10g: fixed and exponent forms, signs, zeros,
 * and 10^6 random doubles from 1e-12 to 1e12. */
static void
test_fmt(void)
{
	static const double fixed[] = {0, -0.0, 1, -1, 0.1, 1e-4, 1e-5, 9.9999999995e-5, 1e9, 1e10, 9999999999.5,
	                               123456789.25, 0.30000000000000004, 1150, -0.03095991188, 5e-324, 1e300};
	char a[64], b[64];
	int i, bad = 0, far = 0, n = 1000000;
	Rng r;

	for (i = 0; i < (int)(sizeof fixed / sizeof fixed[0]); i++) {
		*fmt_g(a, fixed[i]) = 0;
		snprintf(b, sizeof b, "%.10g", fixed[i]);
		bad += strcmp(a, b) != 0;
	}
	check(!bad, "fmt_g writes what %.10g writes for zeros, signs, ties and both forms", "%d differ", bad);
	rng_init(&r, 7, 0);
	for (i = 0, bad = 0; i < n; i++) {
		double v = rng_range(&r, 1, 10) * pow(10, rng_int(&r, -12, 12)) * rng_sign(&r);
		*fmt_g(a, v) = 0;
		snprintf(b, sizeof b, "%.10g", v);
		if (strcmp(a, b)) {
			bad++;
			far += fabs(strtod(a, NULL) - strtod(b, NULL)) > 1.5e-9 * fabs(v);
		}
	}
	check(bad <= n / 100000 && !far, "fmt_g agrees with %.10g on 10^6 random doubles, but for ties",
	      "%d differ, %d by more than the last digit", bad, far);
	/* every length of either sign, 0 and 1, and both ends of int */
	for (i = 0, bad = 0; i < 24; i++) {
		int v = (int)(rng_range(&r, 1, i < 18 ? 10 : 2.147) * pow(10, i / 2)) * (i % 2 ? -1 : 1);
		if (i >= 20)
			v = i == 20 ? 0 : i == 21 ? 1 : i == 22 ? INT_MAX : INT_MIN;
		*fmt_d(a, v) = 0;
		snprintf(b, sizeof b, "%d", v);
		bad += strcmp(a, b) != 0;
	}
	check(!bad, "fmt_d writes what %d writes", "%d differ", bad);
}

/* zprintf against fprintf: one call whose output passes its buffer's
 * bound (4096 bytes, strings of 60 characters) and then writes a string
 * of 100 past it, with every conversion it takes. */
static void
test_zprintf(void)
{
	char fmt[512] = "", pfmt[1024] = "", s60[61], s100[101], got[8192], want[8192];
	FILE *f = tmpfile();
	size_t n = 0;
	int i;

	memset(s60, 'a', 60), s60[60] = 0;
	memset(s100, 'b', 100), s100[100] = 0;
	for (i = 0; i < 20; i++) {
		strcat(fmt, "%s%s%s%s|%g %d%c%%\n");
		strcat(pfmt, "%s%s%s%s|%.10g %d%c%%\n");
	}
	strcat(fmt, "%s"), strcat(pfmt, "%s");
	if (f) {
#define ARGS(i) s60, s60, s60, s60, -1.234567891e-100 * (i + 1), -2147483647 + (i), 'A' + (i)
		zprintf(f, fmt, ARGS(0), ARGS(1), ARGS(2), ARGS(3), ARGS(4), ARGS(5), ARGS(6), ARGS(7), ARGS(8), ARGS(9),
		        ARGS(10), ARGS(11), ARGS(12), ARGS(13), ARGS(14), ARGS(15), ARGS(16), ARGS(17), ARGS(18), ARGS(19), s100);
		snprintf(want, sizeof want, pfmt, ARGS(0), ARGS(1), ARGS(2), ARGS(3), ARGS(4), ARGS(5), ARGS(6), ARGS(7),
		         ARGS(8), ARGS(9), ARGS(10), ARGS(11), ARGS(12), ARGS(13), ARGS(14), ARGS(15), ARGS(16), ARGS(17),
		         ARGS(18), ARGS(19), s100);
#undef ARGS
		rewind(f);
		n = fread(got, 1, sizeof got - 1, f);
		fclose(f);
	}
	got[n] = 0;
	check(f && n > 5000 && !strcmp(got, want), "zprintf writes what fprintf writes, past its buffer",
	      "%zu bytes, %zu wanted", n, strlen(want));
}

/* pov_write_text's output for text, in a comment or a string, at out. */
static void
shown(const char *text, int in_string, char *out, size_t size)
{
	FILE *f = tmpfile();
	size_t n = 0;

	if (f) {
		pov_write_text(f, text, in_string);
		rewind(f);
		n = fread(out, 1, size - 1, f);
		fclose(f);
	}
	out[n] = 0;
}

/* A hostile name, shown in a comment and in a string; a long one cut to
 * its end in a string, within POV-Ray's 255 characters. */
static void
test_write_text(void)
{
	const char *name = "a\n#fopen \"x\" \\\r\x7f\xc3\xa9";
	char got[512], big[300];

	shown(name, 0, got, sizeof got);
	check(!strcmp(got, "a\\x0a#fopen \"x\" \\\\\\x0d\\x7f\\xc3\\xa9"), "a name in a comment: bytes shown as \\xNN",
	      "%s", got);
	shown(name, 1, got, sizeof got);
	check(!strcmp(got, "a\\\\x0a#fopen \\\"x\\\" \\\\\\\\\\\\x0d\\\\x7f\\\\xc3\\\\xa9"),
	      "a name in a string: quotes and backslashes escaped", "%s", got);
	memset(big, '\n', sizeof big - 1), big[sizeof big - 1] = 0;
	big[0] = 'A';
	shown(big, 1, got, sizeof got);
	check(!strncmp(got, "...\\\\x0a", 8) && strlen(got) == 3 + 100 && !strchr(got, 'A'),
	      "a long name in a string: \"...\" and its last 100 characters", "%zu: %s", strlen(got), got);
}

/* The prefilter's profiles against brute force: exp(-|x|^n) convolved
 * with the footprint's two boxes by a midpoint sum over both, and the
 * density's line integrals by a midpoint sum along the line; its half
 * balls' light (cap) over the cross-section integrated on a disc. And a
 * pixel's bucket: a camera 100 units away, 0.5 units a pixel there. */
static double
boxed(double n, double a, double b, double d)
{
	double s = 0;
	int i, j, m = 60;

	for (i = 0; i < m; i++)
		for (j = 0; j < m; j++)
			s += exp(-pow(fabs(d + a * ((i + 0.5) / m - 0.5) + b * ((j + 0.5) / m - 0.5)), n));
	return s / m / m;
}

/* The unconvolved density for pixel_ball: the include's map
 * (profile_abel_table), linear between its entries. */
typedef struct {
	double xn, peak;
	ProfileTable t;
} Rho0;

static double
rho0_at(double x, const void *arg)
{
	const Rho0 *r = arg;
	double u = x / r->xn;
	int k;

	for (k = 0; k + 1 < r->t.n && r->t.u[k + 1] <= u; k++)
		;
	if (k + 1 >= r->t.n)
		return 0;
	return r->peak * (r->t.v[k] + (r->t.v[k + 1] - r->t.v[k]) * (u - r->t.u[k]) / (r->t.u[k + 1] - r->t.u[k]));
}

/* The unconvolved ball's integral over the plane at distance d from its
 * middle: the line integral of its image exp(-r^n), by a midpoint sum. */
static double
plane0(double n, double xn, double d)
{
	double s = 0;
	int k, m = 200;

	for (k = 0; k < m; k++) {
		double y = (k + 0.5) * xn / m, r = sqrt(d * d + y * y);
		s += r < xn ? 2 * exp(-pow(r, n)) * xn / m : 0;
	}
	return s;
}

/* The half balls' plane integrals (pixel_ball) against the unconvolved
 * ball's convolved with the footprint's boxes by a midpoint sum, and
 * their light against the unconvolved ball's (within 0.5%: the map of
 * n = 1.5, clamped on its axis, holds 0.3% more light, which shade.c's
 * ball_scale takes back). */
static void
test_prefilter_ball(double n, PixelProfile *pp, const Rho0 *r0)
{
	double x = pp->xn + (pp->a + pp->b) / 2, err = 0, light = 0, light0 = 0, top = plane0(n, pp->xn, 0);
	char name[96];
	int t, i, j, k, m = 30, steps = 4000;

	if (pixel_ball(pp, rho0_at, r0) < 0) {
		check(0, "prefilter ball", "out of memory");
		return;
	}
	for (t = 0; t <= 10; t++) {
		double d = t * x / 10, want = 0, got = 0;
		for (i = 0; i < m; i++)
			for (j = 0; j < m; j++)
				want += plane0(n, pp->xn, fabs(d + pp->a * ((i + 0.5) / m - 0.5) + pp->b * ((j + 0.5) / m - 0.5)));
		want /= m * m;
		for (k = 0; k < steps; k++) {
			double r = d + (k + 0.5) * (x - d) / steps;
			got += 2 * 3.14159265358979323846 * r * pixel_ball_density(r / x, pp) * (x - d) / steps;
		}
		err = fmax(err, fabs(got - want));
	}
	for (k = 0; k < steps; k++) {
		double r = (k + 0.5) * x / steps;
		light += 4 * 3.14159265358979323846 * r * r * pixel_ball_density(r / x, pp) * x / steps;
		light0 += r < pp->xn ? 2 * 3.14159265358979323846 * r * exp(-pow(r, n)) * x / steps : 0;
	}
	snprintf(name, sizeof name, "prefilter n = %g, boxes %.3g and %.3g: the half balls' planes and light", n, pp->a,
	         pp->b);
	check(err < 2e-3 * top && fabs(light / light0 - 1) < 5e-3, name, "planes off by %g of %g, light %g of the unconvolved",
	      err, top, light / light0);
}

static void
test_prefilter(void)
{
	double ns[3] = {10, 4, 1.5};
	int ks[3] = {0, 100, 200}, i, j, t;
	static Rho0 r0;

	for (i = 0; i < 3; i++)
		for (j = 0; j < 3; j++) {
			PixelProfile pp;
			double xn = profile_extent(ns[i]), x, err = 0, line = 0, disc = 0, h;
			char name[96];
			if (j == 0)
				profile_abel_table(ns[i], &r0.t, &r0.xn, &r0.peak);
			if (pixel_profile(&pp, ns[i], ks[j], xn) < 0) {
				check(0, "prefilter profile", "out of memory");
				return;
			}
			x = xn + (pp.a + pp.b) / 2;
			for (t = 0; t <= 10; t++) {
				double d = t * x / 10, p = 0, want = boxed(ns[i], pp.a, pp.b, d);
				int k, m = 4000;
				for (k = 0; k < m; k++) {
					double z = (k + 0.5) * x / m, r = sqrt(d * d + z * z);
					p += r < x ? 2 * pixel_density(r / x, &pp) * x / m : 0;
				}
				err = fmax(err, fabs(p - want));
			}
			h = x / 400;
			for (t = 0; t < 400; t++) {
				double d = (t + 0.5) * h, v = boxed(ns[i], pp.a, pp.b, d);
				line += 2 * v * h;
				disc += 2 * 3.14159265358979323846 * d * v * h;
			}
			snprintf(name, sizeof name, "prefilter n = %g, boxes %.3g and %.3g: projection and caps", ns[i], pp.a,
			         pp.b);
			check(err < 1e-3 && fabs(pp.cap - disc / line) < 1e-3 * pp.cap, name, "projection off by %g, cap %g against %g",
			      err, pp.cap, disc / line);
			test_prefilter_ball(ns[i], &pp, &r0);
			pixel_profile_free(&pp);
		}
	{
		Pixel px = {0};
		double a, b;
		int k;
		ref_camera_default(&px.cam, 200, 100);
		px.on = 1;
		px.cam.location = vec(0, 0, -100);
		px.cam.look_at = vec(0, 0, 0);
		px.cam.angle = 2 * atan(0.5 * 200 / 2 / 100) * 180 / 3.14159265358979323846;
		/* a vertical segment of half-width 0.25: the pixel is 2 half-widths */
		k = pixel_bucket(&px, vec(0, -1, 0), vec(0, 1, 0), 0.25);
		a = 2 * pixel_reach(k);
		check(k >= 0 && k % 3 == 0 && fabs(a / (2 * (cos(7.5 * 3.14159265358979323846 / 180) +
		                                             sin(7.5 * 3.14159265358979323846 / 180))) - 1) < 0.045,
		      "prefilter bucket of a vertical channel 2 half-widths a pixel", "bucket %d, reach %g", k, a);
		/* twice as far, the pixel is 4 half-widths; its square across a
		 * diagonal reaches 4 (cos t + sin t) / 2, t taken at 37.5 degrees */
		k = pixel_bucket(&px, vec(-1, -1, 100), vec(1, 1, 100), 0.25);
		b = 2 * (cos(37.5 * 3.14159265358979323846 / 180) + sin(37.5 * 3.14159265358979323846 / 180));
		check(k % 3 == 2 && fabs(pixel_reach(k) / b - 1) < 0.045, "prefilter bucket of a diagonal channel twice as far",
		      "bucket %d, reach %g against %g", k, pixel_reach(k), b);
		check(pixel_bucket(&px, vec(0, -1, 0), vec(0, 1, 0), 100) == -1 &&
		      pixel_bucket(&px, vec(0, -1, -200), vec(0, 1, -200), 0.25) == -1,
		      "no prefilter for a channel 400 pixels wide, nor behind the camera", "");
	}
}

/* A bolt of one main channel through pts[0..n], for the measures. */
static void
path_bolt(Bolt *b, const Vec *pts, int n)
{
	int i;

	memset(b, 0, sizeof *b);
	b->seg = calloc((size_t)n, sizeof *b->seg);
	b->chan = calloc(1, sizeof *b->chan);
	for (i = 0; i < n; i++) {
		b->seg[i].a = pts[i];
		b->seg[i].b = pts[i + 1];
		b->seg[i].w = vec(0.1, 0.1, 0.1);
		b->seg[i].life = 1;
		b->seg[i].bright = 1;
		b->seg[i].pos = i;
		b->seg[i].parent = i - 1;
	}
	b->nseg = n;
	b->nchan = 1;
	b->chan[0].count = n;
	b->chan[0].parent = -1;
	bolt_bounds(b);
}

static int
cmp_double(const void *a, const void *b)
{
	double x = *(const double *)a, y = *(const double *)b;

	return (x > y) - (x < y);
}

static double
median(double *v, int n)
{
	qsort(v, (size_t)n, sizeof *v, cmp_double);
	return n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
}

/* zap stats' measures on bolts with known answers */
static void
test_shape_known(void)
{
	Vec pts[1025];
	Spec s;
	Bolt b;
	Shape sh;
	int i;

	must_parse(&s, "LIGHTNING(POINT{0, 256, 0}, 1, 0)");
	/* a zigzag of segments 10 degrees either side of straight down: a
	 * 20 degree turn at every joint, none between chords of 4 */
	for (i = 0; i <= 256; i++)
		pts[i] = vec(i % 2 ? sin(10 / DEG) : 0, 256 - i * cos(10 / DEG), 0);
	path_bolt(&b, pts, 256);
	stats_shape(&b, &s, &sh);
	check(fabs(sh.turn[0] - 20) < 1e-9 && sh.turns[0] == 255 && fabs(sh.turn[1]) < 1e-9 && fabs(sh.turn[3]) < 1e-9 &&
	      sh.turns[3] == 3, "chord turns of a zigzag: 20 degrees at k = 1, 0 at k = 4 and 64",
	      "%g (n %d), %g, %g (n %d)", sh.turn[0], sh.turns[0], sh.turn[1], sh.turn[3], sh.turns[3]);
	check(fabs(sh.length_ratio - 1 / cos(10 / DEG)) < 1e-9, "length over drop of the zigzag is 1/cos 10 degrees",
	      "%g", sh.length_ratio);
	bolt_free(&b);
	/* a straight line: dimension 1, and too few chords at k = 64 */
	for (i = 0; i <= 100; i++)
		pts[i] = vec(0.3, 256 - 2.56 * i, 0);
	path_bolt(&b, pts, 100);
	stats_shape(&b, &s, &sh);
	check(fabs(sh.dimension - 1) < 0.01 && isnan(sh.turn[3]) && sh.turns[3] == 0 && sh.length_ratio == 1,
	      "a straight channel: box dimension 1, no turn measured at k = 64", "%g, %g", sh.dimension, sh.turn[3]);
	bolt_free(&b);
	/* a serpentine filling a square: dimension 2 */
	for (i = 0; i <= 1024; i++)
		pts[i] = vec(i / 2 % 2 ? 256 : 0, 256 - (i + 1) / 2 * 0.5, 0);
	path_bolt(&b, pts, 1024);
	stats_shape(&b, &s, &sh);
	check(fabs(sh.dimension - 2) < 0.02, "a channel filling a square: box dimension 2", "%g", sh.dimension);
	bolt_free(&b);
}

/* A branch that runs along the ground is counted, and landing stops it. */
static void
test_landing(void)
{
	Spec s;
	Bolt b;
	Shape sh;
	int seed, crawl = 0, landed = 0;

	for (seed = 1; seed <= 8; seed++) {
		char text[256];
		snprintf(text, sizeof text, "LIGHTNING(POINT{0, 100, 0}, %d, 0, segment_length = UNIFORM{1, 2.5}, "
		         "twist = NORMAL{0.279, 0.1}, branch_probability = 0.04)", seed);
		must_parse(&s, text);
		must_grow(&b, &s);
		stats_shape(&b, &s, &sh);
		crawl += sh.crawling;
		bolt_free(&b);
		s.landing = 1.75;
		must_grow(&b, &s);
		stats_shape(&b, &s, &sh);
		landed += sh.crawling;
		bolt_free(&b);
	}
	check(crawl > 0 && landed == 0, "scenes/figure2.zap's branches run along the ground (seeds 1-8), none with landing",
	      "%d segments along it, %d with landing = 1.75", crawl, landed);
}

/* style = photo: the measures of a photograph at every drop, seeds 1-20
 * (medians), and no branch along the ground in any of them. */
static void
test_photo_measures(void)
{
	static const double drops[] = {10, 100, 1000, 10000};
	double turn[4][20], dim[20], len[20];
	int d, seed, k, crawl = 0, ok = 1;
	char what[512] = "";

	for (d = 0; d < 4; d++) {
		for (seed = 1; seed <= 20; seed++) {
			char text[256];
			Spec s;
			Bolt b;
			Shape sh;
			snprintf(text, sizeof text, "LIGHTNING(seed_point = POINT{0, %g, 0}, seed = %d, ground = 0, style = photo)",
			         drops[d], seed);
			must_parse(&s, text);
			must_grow(&b, &s);
			stats_shape(&b, &s, &sh);
			for (k = 0; k < 4; k++)
				turn[k][seed - 1] = sh.turn[k];
			dim[seed - 1] = sh.dimension;
			len[seed - 1] = sh.length_ratio;
			crawl += sh.crawling;
			bolt_free(&b);
		}
		snprintf(what + strlen(what), sizeof what - strlen(what), "drop %g:", drops[d]);
		for (k = 0; k < 4; k++) {
			double t = median(turn[k], 20);
			ok &= t >= 13 && t <= 21;
			snprintf(what + strlen(what), sizeof what - strlen(what), " %.1f", t);
		}
		ok &= median(dim, 20) >= 1.25 && median(dim, 20) <= 1.45;
		snprintf(what + strlen(what), sizeof what - strlen(what), " dim %.2f len %.2f; ", median(dim, 20),
		         median(len, 20));
	}
	check(ok && crawl == 0, "style = photo at drops 10 to 10,000: turns 13-21 degrees at k = 1, 4, 16, 64, "
	      "box dimension 1.25-1.45, nothing along the ground", "%s%d along the ground", what, crawl);
}

/* glow_sum = channel's balls stand at the channel's ends and every step
 * of arc between, the same whatever its segments: a straight channel of
 * 10 in 4 segments, W = 3, has balls at arcs 0, 2.5, 5, 7.5 and 10 of
 * masses 1.25, 2.5, 2.5, 2.5 and 1.25; cut in 3 every segment moves none
 * and weighs none differently; an unlit first segment takes its arc's
 * share from the first two. Along a straight channel 100 long their
 * glow is the tube exp(-(d/W)^2) to 2e-4, at any point beside it. */
static void
test_glow_balls(void)
{
	Vec pts[5] = {{0, 10, 0}, {0, 7.5, 0}, {0, 5, 0}, {0, 2.5, 0}, {0, 0, 0}}, line[51];
	double mass[5] = {1.25, 2.5, 2.5, 2.5, 1.25}, worst = 0, y;
	GlowBalls g1, g3;
	Bolt b;
	int k, same = 1, at = 1;

	path_bolt(&b, pts, 4);
	if (bolt_glow_balls(&b, 3, &g1) < 0)
		exit(1);
	for (k = 0; k < 5 && g1.count[0] == 5; k++)
		at &= fabs(g1.at[k].y - (10 - 2.5 * k)) < 1e-12 && fabs(g1.mass[k] - mass[k]) < 1e-12;
	check(g1.count[0] == 5 && at, "a 10-unit channel, W = 3: balls every 2.5, masses 1.25, 2.5, 2.5, 2.5, 1.25",
	      "%d balls", g1.count[0]);
	if (bolt_split(&b, 3) < 0 || bolt_glow_balls(&b, 3, &g3) < 0)
		exit(1);
	for (k = 0; k < 5; k++)
		same &= g3.count[0] == 5 && vec_len(vec_sub(g1.at[k], g3.at[k])) < 1e-12 && fabs(g1.mass[k] - g3.mass[k]) < 1e-12;
	check(same, "its segments cut in 3, the balls stand and weigh as they did", "%d balls", g3.count[0]);
	bolt_glow_balls_free(&g1);
	bolt_glow_balls_free(&g3);
	bolt_free(&b);
	path_bolt(&b, pts, 4);
	b.seg[0].life = 0;
	if (bolt_glow_balls(&b, 3, &g1) < 0)
		exit(1);
	check(g1.mass[0] == 0 && fabs(g1.mass[1] - 1.25) < 1e-12 && fabs(g1.mass[2] - 2.5) < 1e-12,
	      "the first segment unlit: the first ball dark, the second half its mass", "%g %g", g1.mass[0], g1.mass[1]);
	bolt_glow_balls_free(&g1);
	bolt_free(&b);
	for (k = 0; k <= 50; k++)
		line[k] = vec(0, 100 - 2 * k, 0);
	path_bolt(&b, line, 50);
	if (bolt_glow_balls(&b, 3, &g1) < 0)
		exit(1);
	/* a ray square to the channel at distance d, height y: the balls'
	 * sum is exp(-(d/W)^2) times their sum at d = 0, which must be 1 */
	for (y = 40; y <= 60; y += 0.37) {
		double sum = 0;
		for (k = 0; k < g1.count[0]; k++)
			sum += g1.mass[k] / (3 * sqrt(PI)) * exp(-pow(g1.at[k].y - y, 2) / 9);
		worst = fmax(worst, fabs(sum - 1));
	}
	check(worst < 2e-4, "along a straight channel the balls' glow is exp(-(d/W)^2) to 2e-4", "off by %g", worst);
	bolt_glow_balls_free(&g1);
	bolt_free(&b);
}

/* branch_fade: in the photo style a branch's channel dims along it and
 * every branch is dimmer than the main channel; in the paper's, all are m. */
static void
test_branch_fade(void)
{
	Spec s;
	Bolt b;
	int i, ok = 1, branches = 0;

	if (spec_parse(&s, "unit", "LIGHTNING(seed = 4)") != ZAP_OK)
		exit(1);
	must_grow(&b, &s);
	for (i = 0; i < b.nseg; i++) {
		const Segment *g = &b.seg[i];
		double k = bolt_gain(g, &s);
		if (g->level == 0)
			ok &= k == 1;
		else {
			branches++;
			ok &= k < 1 && (g->pos == 0 || k < bolt_gain(&b.seg[g->parent], &s));
		}
	}
	check(ok && branches > 100, "style = photo: branches dimmer than the main channel, dimming toward their tips",
	      "%d branch segments", branches);
	s.branch_fade = 0;
	for (i = 0, ok = 1; i < b.nseg; i++)
		ok &= bolt_gain(&b.seg[i], &s) == 1;
	check(ok, "branch_fade = 0: every segment's channel is m, the paper's", "");
	bolt_free(&b);
}

/* The paper's form is the paper's model; anything else is photo unless
 * it says style = paper. */
static void
test_style(void)
{
	Spec s;

	if (spec_parse(&s, "unit", "LIGHTNING()") != ZAP_OK)
		exit(1);
	check(s.style == STYLE_PHOTO && s.glow_sum == GLOW_CHANNEL && s.twist_scales > 0 && fabs(s.w.x - 95.0 / 800) < 1e-12,
	      "LIGHTNING() is style = photo, sized to its drop", "style %d, w %g", s.style, s.w.x);
	if (spec_parse(&s, "unit", "LIGHTNING(POINT{830,1150,3800}, 2, 1055, VECTOR{0.4,0.4,0.64}, VECTOR{0.7,1,0.7}, "
	               "VECTOR{10,10,4}, COLOUR{0.1,0.05,0.07}, 3.84, NORMAL{0.179,0.1}, UNIFORM{0.1,0.25}, "
	               "DISC_UNIFORM{10,20}, UNIFORM{0.18,0.75}, UNIFORM{0.45,0.6}, 0.025)") != ZAP_OK)
		exit(1);
	check(s.style == STYLE_PAPER && s.glow_sum == GLOW_SEGMENTS && s.twist_scales == 0 && s.landing == 0 &&
	      s.branch_fade == 0, "Figure 4's text is style = paper, no extension on", "style %d", s.style);
	if (spec_parse(&s, "unit", "LIGHTNING(style = paper)") != ZAP_OK)
		exit(1);
	check(s.w.x == 0.4 && s.segment_length.hi == 0.25 && s.twist_scales == 0, "LIGHTNING(style = paper) is Figure 4's",
	      "w %g", s.w.x);
}

/* A model's ellipsoid and capsule (solid.c) against brute force: the
 * distance the least over a fine grid of surface points, the nearest point
 * on the surface at that distance, and a segment's hit where one of its
 * many points lies inside (up to grazing, where the two may differ). */
static double
ellipsoid_grid_dist(const Solid *e, Vec p, int n)
{
	double best = INFINITY;
	int i, j;

	for (i = 0; i <= n; i++)
		for (j = 0; j < 2 * n; j++) {
			double th = PI_2 * 2 * i / n, ph = PI_2 * 2 * j / n;
			Vec q = vec(e->h.x * sin(th) * cos(ph), e->h.y * sin(th) * sin(ph), e->h.z * cos(th));
			Vec w = vec_add(e->c, vec_add(vec_scale(e->ax[0], q.x),
			                              vec_add(vec_scale(e->ax[1], q.y), vec_scale(e->ax[2], q.z))));
			best = fmin(best, vec_len(vec_sub(p, w)));
		}
	return best;
}

/* MODEL{} in a spec: a solid per primitive with a surface of its own,
 * whose nearest points lie where that primitive's field (model.c, POV-Ray's
 * blob field) is the threshold: the rotation and reach agree. */
static void
test_model_surfaces(void)
{
	Spec s;
	Model m;
	Rng r;
	double worst = 0;
	int i, j;

	if (spec_parse(&s, "tests/strike/unit.zap", "LIGHTNING(seed_point = POINT{0, 100, 0}, ground = 0, "
	               "obstacle = MODEL{\"haystack.soft\"}, style = paper)") != ZAP_OK ||
	    model_load(&m, "tests/strike/haystack.soft") != ZAP_OK) {
		check(0, "model solids: from a .soft", "tests/strike/haystack.soft did not load");
		return;
	}
	rng_init(&r, 12, 0);
	for (j = 0; j < s.nsolid && j < m.n; j++)
		for (i = 0; i < 200; i++) {
			Vec p = vec(rng_range(&r, -40, 40), rng_range(&r, 0, 100), rng_range(&r, -40, 40));
			worst = fmax(worst, fabs(prim_field(&m.prim[j], solid_nearest(&s.solid[j], p)) - m.threshold));
		}
	check(s.nsolid == 2 && s.solid[1].more && worst < 1e-9, "model solids: from a .soft",
	      "%d solids from 3 primitives (2 with surfaces), field at their nearest points off k by %g", s.nsolid, worst);
	model_free(&m);
	spec_free(&s);
}

static void
test_model_solids(void)
{
	Solid e = {0}, c = {0};
	Rng r;
	double worst_d = 0, worst_on = 0, dist_cap = 0;
	int i, k, disagree = 0, near_graze = 0, hits = 0;

	e.kind = SOLID_ELLIPSOID, e.c = vec(1, 2, 3), e.h = vec(4, 1.5, 0.5);
	e.ax[0] = vec_unit(vec(1, 1, 0)), e.ax[1] = vec_unit(vec(-1, 1, 1)), e.ax[2] = vec_cross(e.ax[0], e.ax[1]);
	c.kind = SOLID_CAPSULE, c.c = vec(-1, 0, 2), c.ax[0] = vec_unit(vec(1, 2, -2)), c.h = vec(0.7, 3, 0);
	rng_init(&r, 11, 0);
	for (i = 0; i < 60; i++) {
		Vec p = vec(rng_range(&r, -8, 10), rng_range(&r, -6, 10), rng_range(&r, -5, 11));
		double d = solid_dist(&e, p), g;
		Vec x = solid_nearest(&e, p), q = vec_sub(x, e.c);
		Vec u = vec(vec_dot(q, e.ax[0]) / e.h.x, vec_dot(q, e.ax[1]) / e.h.y, vec_dot(q, e.ax[2]) / e.h.z);
		Vec o, t;
		if (d <= 0)
			continue;
		g = ellipsoid_grid_dist(&e, p, 400);
		worst_d = fmax(worst_d, fabs(d - g) - 0.0005);  /* the grid's own error */
		worst_on = fmax(worst_on, fmax(fabs(vec_len(u) - 1), fabs(vec_len(vec_sub(p, x)) - d)));
		/* the capsule: the distance to its axis, less its radius */
		for (o = c.c, g = INFINITY, k = 0; k <= 3000; k++)
			t = vec_add(o, vec_scale(c.ax[0], c.h.y * k / 3000)), g = fmin(g, vec_len(vec_sub(p, t)) - c.h.x);
		dist_cap = fmax(dist_cap, fabs(solid_dist(&c, p) - g));
	}
	check(worst_d < 1e-9 && worst_on < 1e-9, "model ellipsoid: distance and nearest point",
	      "distance off the grid's by %g past its error; nearest point off the surface by %g", worst_d, worst_on);
	check(dist_cap < 1e-5, "model capsule: distance", "off by %g", dist_cap);
	for (i = 0; i < 400; i++) {
		Vec a0 = vec(rng_range(&r, -4, 4), rng_range(&r, -2, 2), rng_range(&r, -2, 2));
		Vec b0 = vec_add(vec_scale(a0, -rng_range(&r, 0, 1.2)), vec(rng_range(&r, -2, 2), rng_range(&r, -1, 1), rng_range(&r, -1, 1)));
		for (k = 0; k < 2; k++) {
			const Solid *s = k ? &c : &e;
			Vec a = vec_add(a0, s->c), b = vec_add(b0, s->c);
			double least = INFINITY;
			int j, in = 0;
			for (j = 0; j <= 20000; j++) {
				double d = solid_dist(s, vec_add(a, vec_scale(vec_sub(b, a), j / 20000.0)));
				in |= d <= 0, least = fmin(least, d);
			}
			hits += in;
			if (in != solid_hits(s, a, b))
				disagree += fabs(least) > 1e-3, near_graze += fabs(least) <= 1e-3;
		}
	}
	check(disagree == 0 && hits > 200, "model solids: segment tests", "%d of 800 segments disagree with "
	      "sampling away from grazing (%d hit)", disagree, hits);
	test_model_surfaces();
}

/* Thunder (thunder.c) against its own documented model: a bolt of
 * straight segments built here, heard at known distances. */
static void
straight_bolt(Bolt *b, Vec from, Vec to, int n)
{
	int i;

	memset(b, 0, sizeof *b);
	b->seg = calloc((size_t)n, sizeof *b->seg);
	b->chan = calloc(1, sizeof *b->chan);
	b->nseg = b->capseg = n, b->nchan = b->capchan = 1;
	b->chan[0].count = n;
	for (i = 0; i < n; i++) {
		b->seg[i].a = vec_add(from, vec_scale(vec_sub(to, from), (double)i / n));
		b->seg[i].b = vec_add(from, vec_scale(vec_sub(to, from), (double)(i + 1) / n));
		b->seg[i].life = 1, b->seg[i].bright = 1, b->seg[i].parent = i - 1, b->seg[i].pos = i;
	}
}

/* the first and last samples above 1e-6 of the loudest, the loudest, and
 * the rough frequency sqrt(sum of squared differences / sum of squares)
 * rate / (2 pi), a spectrum's second moment */
static void
sound_measure(const Sound *snd, double rate, long *first, long *last, double *top, double *freq)
{
	double d2 = 0, x2 = 0;
	long i;

	*top = 0, *first = -1, *last = -1;
	for (i = 0; i < snd->n; i++)
		*top = fmax(*top, fabs(snd->s[i]));
	for (i = 0; i < snd->n; i++) {
		if (fabs(snd->s[i]) > 1e-6 * *top) {
			*first = *first < 0 ? i : *first;
			*last = i;
		}
		x2 += (double)snd->s[i] * snd->s[i];
		if (i > 0)
			d2 += ((double)snd->s[i] - snd->s[i - 1]) * ((double)snd->s[i] - snd->s[i - 1]);
	}
	*freq = x2 > 0 ? sqrt(d2 / x2) * rate / (2 * PI) : 0;
}

/* A storm's thunder is the sum of its flashes': each flash's own, its
 * frame 1 at the storm frame the flash starts, before the normalising;
 * the last flash (frame 52 of 60, strokes at its frames 8, 12, ...) is
 * cut at the storm's last frame, after its first stroke. */
static void
test_storm_thunder(void)
{
	Storm st;
	Sound all, one;
	ThunderOptions o = {{40, 5, -300}, {0, 0, 0}, 6000};   /* 200 samples a frame */
	double secs, worst = 0, top = 0, s1;
	long i, lag;
	int k, rc;

	if (storm_parse(&st, "unit", "STORM(seed = 3, duration = 2, metres_per_unit = 4, flash = 0.25, flash = 1.1, "
	                               "flash = 1.7, cloud_to_ground = 1, cloud_to_cloud = 1, cloud_to_air = 0)") != ZAP_OK) {
		check(0, "thunder: a storm's is the sum of its flashes'", "%s", "the storm does not parse");
		return;
	}
	rc = thunder_storm(&st, &o, &all, &secs);
	for (i = 0; i < all.n; i++)
		top = fmax(top, fabs(all.s[i]));
	for (k = 0; k < st.nflash && rc == 0; k++) {
		Spec s;
		Bolt b;
		storm_flash_spec(&st, k, &s);
		bolt_grow(&b, &s);
		up_turn_bolt(&b, &s);
		s.strokes = k == 2 ? 1 : s.strokes;
		thunder_render(&b, &s, &o, &one, &s1);
		lag = (long)floor((st.flash[k].start - 1) / st.fps * o.rate + 0.5);
		for (i = 0; i < one.n; i++)
			if (i + lag < all.n)
				all.s[i + lag] -= one.s[i];
			else
				worst = fmax(worst, fabs(one.s[i]) > 0 ? 1 : 0);
		free(one.s);
		bolt_free(&b);
		spec_free(&s);
	}
	for (i = 0; i < all.n; i++)
		worst = fmax(worst, fabs(all.s[i]) / top);
	check(rc == 0 && st.nflash == 3 && top > 0 && worst < 1e-5, "thunder: a storm's is the sum of its flashes'",
	      "rc %d, %d flashes, the sum off by %.3g of the peak", rc, st.nflash, worst);
	free(all.s);
	storm_free(&st);
}

static void
test_thunder(void)
{
	Spec s;
	Bolt b;
	Sound snd;
	ThunderOptions o = {{0, 0, 0}, {0, 0, 0}, 48000};
	double rate = 48000, D = 1000, T = thunder_length(THUNDER_E0), top, f_near, f_far, top_end, top_side;
	double want, got, t[8], pk[8], secs, top16;
	long first, last, first2, last2;
	int ok;

	must_parse(&s, "LIGHTNING(seed_point = POINT{0, 100, 0}, ground = 0, metres_per_unit = 1, strokes = 1, "
	               "leader_frames = 1, frames = 2)");
	/* a 10 m segment broadside at 1 km: one N-wave, arriving at D / c to
	 * a sample, lasting T + the smoothing 2e-6 D */
	straight_bolt(&b, vec(-5, 0, 0), vec(5, 0, 0), 1);
	o.listener = vec(0, 0, D);
	thunder_render(&b, &s, &o, &snd, &secs);
	sound_measure(&snd, rate, &first, &last, &top, &f_far);
	want = (T + THUNDER_SMOOTH * D) * rate;
	check(labs(first - (long)ceil(D / THUNDER_C * rate)) <= 1 && fabs((last - first + 1) - want) <= 2,
	      "thunder: one segment broadside, D / c late, T + smoothing long",
	      "first sample %ld (want %.1f), %ld samples long (want %.1f; T = %.3g s, R0 = %.3g m)", first,
	      D / THUNDER_C * rate, last - first + 1, want, T, thunder_radius(THUNDER_E0));
	free(snd.s);
	/* nearer, the same wave carries more of its high frequencies */
	o.listener = vec(0, 0, 100);
	thunder_render(&b, &s, &o, &snd, &secs);
	sound_measure(&snd, rate, &first, &last, &top, &f_near);
	free(snd.s);
	o.listener = vec(0, 0, 5000);
	thunder_render(&b, &s, &o, &snd, &secs);
	sound_measure(&snd, rate, &first, &last, &top, &f_far);
	free(snd.s);
	check(f_far < 0.5 * f_near, "thunder: more distance, less high frequency",
	      "rough frequency %.0f Hz at 100 m, %.0f Hz at 5 km", f_near, f_far);
	bolt_free(&b);

	/* a straight 200 m channel of 20 segments end on from 1 km below its
	 * end rumbles for its length / c; broadside from 1 km it is shorter
	 * and louder; the first arrival is the nearest segment's */
	straight_bolt(&b, vec(0, 200, 0), vec(0, 0, 0), 20);
	o.listener = vec(0, -1000, 0);
	thunder_render(&b, &s, &o, &snd, &secs);
	sound_measure(&snd, rate, &first, &last, &top_end, &f_far);
	free(snd.s);
	got = (last - first) / rate;
	want = 200 / THUNDER_C + T + THUNDER_SMOOTH * 1200;
	o.listener = vec(1000, 100, 0);
	thunder_render(&b, &s, &o, &snd, &secs);
	sound_measure(&snd, rate, &first2, &last2, &top_side, &f_far);
	free(snd.s);
	ok = fabs(got - want) < 0.02 * want && labs(first - (long)ceil(1000 / THUNDER_C * rate)) <= 1;
	check(ok && (last2 - first2) / rate < 0.1 * got && top_side > 2 * top_end &&
	          labs(first2 - (long)ceil(1000 / THUNDER_C * rate)) <= 1,
	      "thunder: end on it rumbles for the channel's length / c, broadside it is shorter and louder",
	      "end on %.4f s (want %.4f), first at %ld; broadside %.4f s, first at %ld; peaks %.3g and %.3g", got, want,
	      first, (last2 - first2) / rate, first2, top_end, top_side);
	bolt_free(&b);

	/* however finely a channel is cut, it sounds the same: 200 m broadside
	 * from 1 km in 16 segments and in 64 */
	straight_bolt(&b, vec(0, 200, 0), vec(0, 0, 0), 16);
	o.listener = vec(1000, 100, 0);
	thunder_render(&b, &s, &o, &snd, &secs);
	sound_measure(&snd, rate, &first, &last, &top16, &f_far);
	free(snd.s);
	bolt_free(&b);
	straight_bolt(&b, vec(0, 200, 0), vec(0, 0, 0), 64);
	thunder_render(&b, &s, &o, &snd, &secs);
	sound_measure(&snd, rate, &first, &last, &top, &f_far);
	free(snd.s);
	bolt_free(&b);
	check(fabs(top / top16 - 1) < 0.05, "thunder: a channel in 64 segments is as loud as in 16",
	      "peaks %.4g and %.4g", top, top16);
	/* stereo: a source on the listener's right (up y, looking along +z:
	 * POV-Ray's right is +x) is louder in the right channel */
	straight_bolt(&b, vec(300, 0, -5), vec(300, 0, 5), 1);
	o.listener = vec(0, 0, 0), o.right = vec(1, 0, 0);
	thunder_render(&b, &s, &o, &snd, &secs);
	{
		double e[2] = {0, 0};
		long i;
		for (i = 0; i < snd.n; i++)
			e[0] += (double)snd.s[2 * i] * snd.s[2 * i], e[1] += (double)snd.s[2 * i + 1] * snd.s[2 * i + 1];
		check(snd.channels == 2 && e[1] > 100 * e[0], "thunder: stereo, a source on the right in the right channel",
		      "%d channels, energy left %.3g, right %.3g", snd.channels, e[0], e[1]);
	}
	free(snd.s);
	bolt_free(&b);
	o.right = vec(0, 0, 0);

	/* two strokes: two claps, the second at its stroke's frame time, the
	 * later stroke (later_strokes 0.5) with a shorter wave */
	must_parse(&s, "LIGHTNING(seed_point = POINT{0, 100, 0}, ground = 0, metres_per_unit = 1, strokes = 2, "
	               "return_strokes = strokes, leader_frames = 1, frames = 30, fps = 30, stroke_interval = 0.1, "
	               "slow_motion = 1)");
	straight_bolt(&b, vec(-5, 0, 0), vec(5, 0, 0), 1);
	o.listener = vec(0, 0, D);
	thunder_render(&b, &s, &o, &snd, &secs);
	ok = thunder_strokes(&s, t, pk, 8) == 2 && fabs(t[1] - 3 / 30.0) < 1e-12 && pk[1] == 0.5;
	{
		long a0 = (long)ceil(D / THUNDER_C * rate), a1 = (long)ceil((t[1] + D / THUNDER_C) * rate), i, gap = 0;
		double e = THUNDER_E0 * 0.5, len1 = (thunder_length(e) + THUNDER_SMOOTH * D) * rate;
		for (i = a0 + (long)((T + THUNDER_SMOOTH * D) * rate) + 2; i < a1 - 1; i++)
			gap += snd.s[i] != 0;
		for (i = a1 + (long)len1 + 2; i < snd.n; i++)
			gap += snd.s[i] != 0;
		ok &= gap == 0 && snd.s[a1] != 0 && snd.s[a1 - 2] == 0;
		check(ok, "thunder: two strokes, two claps, the second at its stroke's time",
		      "strokes at %g s and %g s (peaks %g, %g); %ld samples sound between or after the claps", t[0], t[1],
		      pk[0], pk[1], gap);
	}
	free(snd.s);
	bolt_free(&b);
	test_storm_thunder();
}

int
main(void)
{
	test_fmt();
	test_zprintf();
	test_write_text();
	test_normal();
	test_int_ends();
	test_twist_geometry();
	test_lengths_and_ground();
	test_width_life();
	test_kinds();
	test_branching_modes();
	test_streams();
	test_probability_and_depth();
	test_target();
	test_split();
	test_lights();
	test_curves();
	test_kind_curves();
	test_storm();
	test_frames();
	test_model();
	test_abel_tables();
	test_reference_segment();
	test_fog_ball();
	test_sections();
	test_classes();
	test_containers();
	test_skeleton_runs();
	test_prefilter();
	test_shape_known();
	test_landing();
	test_photo_measures();
	test_style();
	test_glow_balls();
	test_branch_fade();
	test_model_solids();
	test_thunder();
	return failures ? 1 : 0;
}
