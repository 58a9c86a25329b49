/* zap stats; see stats.h. */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "msg.h"
#include "rng.h"
#include "stats.h"
#include "up.h"

#define DEG (180.0 / 3.14159265358979323846)
#define MAXLEVEL 17

typedef struct {
	double n, sum, sum2, min, max;
} Acc;

static void
acc_add(Acc *a, double x)
{
	if (a->n == 0 || x < a->min)
		a->min = x;
	if (a->n == 0 || x > a->max)
		a->max = x;
	a->n++;
	a->sum += x;
	a->sum2 += x * x;
}

static double
acc_mean(const Acc *a)
{
	return a->n ? a->sum / a->n : 0;
}

/* sample standard deviation */
static double
acc_sd(const Acc *a)
{
	double m = acc_mean(a), v;

	if (a->n < 2)
		return 0;
	v = (a->sum2 - a->n * m * m) / (a->n - 1);
	return v > 0 ? sqrt(v) : 0;
}

static Vec
seg_dir(const Segment *s)
{
	return vec_unit(vec_sub(s->b, s->a));
}

const int stats_scale[STATS_SCALES] = {1, 4, 16, 64};

/* Mean turn between successive chords of the main channel, each chord k
 * segments long (the coarse-graining Uman and Hill's photographs give 16-17
 * degrees at every scale). */
static double
chord_turn(const Bolt *b, int k, int *n)
{
	const Channel *c = &b->chan[0];
	int chords = c->count / k, j;
	double sum = 0;

	*n = chords > 1 ? chords - 1 : 0;
	for (j = 1; j < chords; j++) {
		const Segment *s = b->seg + c->first;
		Vec p = vec_sub(s[j * k - 1].b, s[(j - 1) * k].a), q = vec_sub(s[(j + 1) * k - 1].b, s[j * k].a);
		sum += vec_angle(vec_unit(p), vec_unit(q)) * DEG;
	}
	return *n ? sum / *n : NAN;
}

static int
key_cmp(const void *pa, const void *pb)
{
	uint64_t x = *(const uint64_t *)pa, y = *(const uint64_t *)pb;

	return (x > y) - (x < y);
}

/* Boxes of side h, from the bounding box's low corner, that the skeleton's
 * x-y projection touches; each segment is sampled every h/8, which misses
 * only corners clipped less than that deep. */
static long
boxes(const Bolt *b, double h, uint64_t **keys, size_t *cap)
{
	size_t n = 0, i, j;
	long count = 0;
	double nx = fmax(ceil((b->hi.x - b->lo.x) / h) - 1, 0), ny = fmax(ceil((b->hi.y - b->lo.y) / h) - 1, 0);

	for (i = 0; i < (size_t)b->nseg; i++) {
		const Segment *g = &b->seg[i];
		double len = hypot(g->b.x - g->a.x, g->b.y - g->a.y);
		size_t steps = (size_t)ceil(len / (h / 8)) + 1;
		for (j = 0; j <= steps; j++) {
			double u = (double)j / (double)steps;
			/* a point on the far edge is in the last box, not past it */
			uint64_t x = (uint64_t)fmin(floor((g->a.x + (g->b.x - g->a.x) * u - b->lo.x) / h), nx);
			uint64_t y = (uint64_t)fmin(floor((g->a.y + (g->b.y - g->a.y) * u - b->lo.y) / h), ny);
			if (n == *cap) {
				size_t nc = *cap ? 2 * *cap : 4096;
				uint64_t *nk = realloc(*keys, nc * sizeof *nk);
				if (!nk)
					return -1;
				*keys = nk;
				*cap = nc;
			}
			(*keys)[n++] = x << 32 | (y & 0xffffffffu);
		}
	}
	qsort(*keys, n, sizeof **keys, key_cmp);
	for (i = 0; i < n; i++)
		count += i == 0 || (*keys)[i] != (*keys)[i - 1];
	return count;
}

/* Least-squares slope of log N(h) over log(1/h), h = H/4 ... H/256. */
static double
box_dimension(const Bolt *b)
{
	double H = b->hi.y - b->lo.y, sx = 0, sy = 0, sxx = 0, sxy = 0;
	uint64_t *keys = NULL;
	size_t cap = 0;
	int j, n = 0;

	for (j = 2; j <= 8 && H > 0; j++) {
		long c = boxes(b, ldexp(H, -j), &keys, &cap);
		double x = j * log(2), y;
		if (c <= 0)
			break;
		y = log((double)c);
		sx += x, sy += y, sxx += x * x, sxy += x * y, n++;
	}
	free(keys);
	return n == 7 ? (n * sxy - sx * sy) / (n * sxx - sx * sx) : NAN;
}

/* A segment runs along the ground when both its ends are within h of it:
 * h the larger of the spec's w and its mean segment length. */
static int
grounded(const Segment *g, double ground, double h)
{
	return g->a.y - ground <= h && g->b.y - ground <= h;
}

void
stats_shape(const Bolt *b, const Spec *s, Shape *out)
{
	const Channel *m = &b->chan[0];
	double len = 0, h = fmax(fmax(s->w.x, fmax(s->w.y, s->w.z)), (s->segment_length.lo + s->segment_length.hi) / 2);
	int i;

	memset(out, 0, sizeof *out);
	for (i = 0; i < STATS_SCALES; i++)
		out->turn[i] = chord_turn(b, stats_scale[i], &out->turns[i]);
	out->dimension = box_dimension(b);
	for (i = m->first; i < m->first + m->count; i++)
		len += vec_len(vec_sub(b->seg[i].b, b->seg[i].a));
	/* over the drop, or for the other kinds over the way from end to end */
	out->length_ratio = len / (s->type == TYPE_CLOUD_TO_GROUND
	                               ? b->seg[m->first].a.y - b->seg[m->first + m->count - 1].b.y
	                               : vec_len(vec_sub(b->seg[m->first + m->count - 1].b, b->seg[m->first].a)));
	for (i = 1; i < b->nchan; i++) {
		const Channel *c = &b->chan[i];
		int j;
		out->ground_branches += b->seg[c->first + c->count - 1].b.y <= s->ground;
		for (j = c->first + 1; j < c->first + c->count; j++)
			out->crawling += grounded(&b->seg[j], s->ground, h) && grounded(&b->seg[j - 1], s->ground, h);
	}
}

static void
acc_write(FILE *f, const char *name, const Acc *a, int json, int last)
{
	if (json)
		fprintf(f, "  \"%s\": {\"n\": %.0f, \"mean\": %.6g, \"sd\": %.6g, \"min\": %.6g, \"max\": %.6g}%s\n",
		        name, a->n, acc_mean(a), acc_sd(a), a->min, a->max, last ? "" : ",");
	else
		fprintf(f, "%-28s mean %9.4f  sd %9.4f  min %9.4f  max %9.4f  (n = %.0f)\n", name,
		        acc_mean(a), acc_sd(a), a->min, a->max, a->n);
}

/* JSON has no NaN: a measure with too few chords is null. */
static void
json_num(FILE *f, double x)
{
	if (isnan(x))
		fprintf(f, "null");
	else
		fprintf(f, "%.6g", x);
}

static void
shape_write(FILE *f, const Bolt *b, const Spec *s, int json)
{
	Shape sh;
	int i;

	stats_shape(b, s, &sh);
	if (json) {
		fprintf(f, "  \"chord_turn_deg\": [");
		for (i = 0; i < STATS_SCALES; i++) {
			fprintf(f, "%s{\"k\": %d, \"turns\": %d, \"mean\": ", i ? ", " : "", stats_scale[i], sh.turns[i]);
			json_num(f, sh.turn[i]);
			fprintf(f, "}");
		}
		fprintf(f, "],\n  \"box_dimension\": ");
		json_num(f, sh.dimension);
		fprintf(f, ",\n  \"length_over_drop\": %.6g,\n  \"ground_branches\": %d,\n  \"crawling_segments\": %d\n",
		        sh.length_ratio, sh.ground_branches, sh.crawling);
		return;
	}
	for (i = 0; i < STATS_SCALES; i++)
		fprintf(f, "chord_turn_deg k = %-2d        %9.4f  (n = %d)\n", stats_scale[i], sh.turn[i], sh.turns[i]);
	fprintf(f, "box_dimension                %9.4f\n", sh.dimension);
	fprintf(f, "length_over_drop             %9.4f\n", sh.length_ratio);
	fprintf(f, "ground_branches              %d\n", sh.ground_branches);
	fprintf(f, "crawling_segments            %d\n", sh.crawling);
}

/* What a kind other than cloud-to-ground must hold: nothing below the
 * ground, the main channel ending on its target, nothing past the plane
 * through the target across the flash's way (an upward bolt's cloud), an
 * intracloud flash inside its cloud. */
static void
kind_write(FILE *f, const Bolt *b, const Spec *s, int json)
{
	Vec way = vec_unit(vec_sub(s->target, s->seed_point));
	double low = INFINITY, high = -INFINITY, past = -INFINITY, miss;
	int i, tips = 0;

	for (i = 0; i < b->nseg; i++) {
		const Segment *g = &b->seg[i];
		low = fmin(low, fmin(g->a.y, g->b.y) - s->ground);
		high = fmax(high, fmax(g->a.y, g->b.y));
		past = fmax(past, fmax(vec_dot(vec_sub(g->a, s->target), way), vec_dot(vec_sub(g->b, s->target), way)));
	}
	for (i = 0; i < b->nchan; i++)
		tips += b->seg[b->chan[i].first + b->chan[i].count - 1].b.y <= s->ground;
	miss = vec_len(vec_sub(b->seg[b->chan[0].count - 1].b, s->target));
	if (json)
		fprintf(f, "  \"type\": \"%s\",\n  \"lowest_above_ground\": %.6g,\n  \"tips_on_ground\": %d,\n"
		           "  \"main_end_from_target\": %.6g,\n  \"past_target_plane\": %.6g,\n",
		        spec_type_words[s->type], low, tips, miss, past);
	else
		fprintf(f, "type                         %s\nlowest_above_ground          %9.4f\ntips_on_ground               %d\n"
		           "main_end_from_target         %9.4f\npast_target_plane            %9.4f\n",
		        spec_type_words[s->type], low, tips, miss, past);
	/* intracloud: how far inside its cloud it keeps, at its lowest and
	 * highest (both >= 0) */
	if (s->type == TYPE_INTRACLOUD && json)
		fprintf(f, "  \"above_cloud_base\": %.6g,\n  \"below_cloud_top\": %.6g,\n", low + s->ground - s->cloud_base,
		        s->cloud_top - high);
	else if (s->type == TYPE_INTRACLOUD)
		fprintf(f, "above_cloud_base             %9.4f\nbelow_cloud_top              %9.4f\n",
		        low + s->ground - s->cloud_base, s->cloud_top - high);
}

/* Where the main channel ends, in the scene's space, and on what
 * (solid.h) */
static void
strike_write(FILE *f, const Bolt *b, const Spec *s, int json)
{
	Turn t = up_turn(s->up);
	Vec p = up_apply(&t, b->strike);

	if (json)
		fprintf(f, "  \"strike_point\": [%.6g, %.6g, %.6g],\n  \"struck\": %d,\n", p.x, p.y, p.z, b->struck);
	else
		fprintf(f, "strike_point                 %.4f %.4f %.4f\nstruck                       %d%s\n", p.x, p.y, p.z,
		        b->struck, b->struck < 0 ? " (the ground)" : "");
}

int
stats_strikes(FILE *f, Spec *s, double first, double last, double spread, int json)
{
	int nc = 0, k, *hits;
	double seed, n = last - first + 1;
	Vec sp = s->seed_point, tg = s->target;

	for (k = 0; k < s->nsolid; k++)
		nc += s->solid[k].conductor && !s->solid[k].more;
	hits = calloc((size_t)nc + 1, sizeof *hits);
	if (!hits) {
		warnf("out of memory counting strikes");
		return ZAP_EIO;
	}
	for (seed = first; seed <= last; seed++) {
		Bolt b;
		int rc;
		s->seed = seed;
		s->seed_point = sp, s->target = tg;
		if (spread > 0 && !s->aim && !s->home) {
			/* the flash's own stream, apart from the growth's */
			Rng r;
			double u, a;
			int j, tries;
			rng_init(&r, (uint64_t)seed, 0x5350524541ULL);
			/* and ground zero below it; drawn again where it falls
			 * inside a solid */
			for (tries = 0; tries < 1000; tries++) {
				u = spread * sqrt(rng_uniform(&r)), a = 2 * PI * rng_uniform(&r);
				s->seed_point = vec(sp.x + u * cos(a), sp.y, s->flat ? sp.z : sp.z + u * sin(a));
				s->target = vec(tg.x + u * cos(a), tg.y, s->flat ? tg.z : tg.z + u * sin(a));
				for (j = 0; j < s->nsolid && solid_dist(&s->solid[j], s->seed_point) > 0; j++)
					;
				if (j == s->nsolid)
					break;
			}
		}
		rc = bolt_grow(&b, s);
		if (rc != ZAP_OK) {
			free(hits);
			return rc;
		}
		hits[b.struck + 1]++;
		bolt_free(&b);
	}
	s->seed_point = sp, s->target = tg;
	if (json) {
		fprintf(f, "{\n  \"seeds\": [%.0f, %.0f],\n  \"ground\": %d,\n  \"conductors\": [", first, last, hits[0]);
		for (k = 0; k < nc; k++)
			fprintf(f, "%s%d", k ? ", " : "", hits[k + 1]);
		fprintf(f, "]\n}\n");
	} else {
		fprintf(f, "seeds                        %.0f-%.0f (%.0f)\n", first, last, n);
		fprintf(f, "struck ground                %-8d %.4f\n", hits[0], hits[0] / n);
		for (k = 0; k < nc; k++)
			fprintf(f, "struck conductor %-4d        %-8d %.4f\n", k, hits[k + 1], hits[k + 1] / n);
	}
	free(hits);
	if (fflush(f) != 0) {
		warnf("cannot write standard output:");
		return ZAP_EIO;
	}
	return ZAP_OK;
}

void
stats_write(FILE *f, const Bolt *b, const Spec *s, int json)
{
	int chans[MAXLEVEL] = {0}, segs[MAXLEVEL] = {0}, maxlevel = 0, i;
	Acc dev = {0}, turn = {0}, angle = {0}, height = {0};
	double main_len = 0;
	/* cloud-to-ground's drop, the other kinds' way from end to end */
	int way = s->type != TYPE_CLOUD_TO_GROUND;
	double reach = way ? vec_len(vec_sub(s->target, s->seed_point)) : s->seed_point.y - s->target.y;

	for (i = 0; i < b->nseg; i++) {
		const Segment *sg = &b->seg[i];
		const Channel *c = &b->chan[sg->channel];
		Vec d = seg_dir(sg);

		segs[sg->level]++;
		if (sg->level > maxlevel)
			maxlevel = sg->level;
		if (sg->level == 0)
			main_len += vec_len(vec_sub(sg->b, sg->a));
		if (sg->pos > 0) {
			acc_add(&dev, vec_angle(d, c->dir) * DEG);
			acc_add(&turn, vec_angle(d, seg_dir(&b->seg[sg->parent])) * DEG);
		}
	}
	for (i = 0; i < b->nchan; i++) {
		const Channel *c = &b->chan[i];
		chans[b->seg[c->first].level]++;
		if (c->parent >= 0) {
			acc_add(&angle, c->angle * DEG);
			acc_add(&height, b->seg[c->first].a.y - s->ground);
		}
	}
	if (json) {
		fprintf(f, "{\n  \"seed\": %.0f,\n  \"segments\": %d,\n  \"channels\": %d,\n  \"levels\": [",
		        s->seed, b->nseg, b->nchan);
		for (i = 0; i <= maxlevel; i++)
			fprintf(f, "%s{\"level\": %d, \"channels\": %d, \"segments\": %d}", i ? ", " : "", i,
			        chans[i], segs[i]);
		fprintf(f, "],\n  \"main_length\": %.6g,\n  \"%s\": %.6g,\n", main_len, way ? "way" : "drop", reach);
		fprintf(f, "  \"branching\": \"%s\",\n  \"expected_branches\": %.6g,\n",
		        s->branching == BRANCH_RANDOM ? "random" : "controlled", b->expected_branches);
	} else {
		fprintf(f, "seed                         %.0f\n", s->seed);
		fprintf(f, "segments                     %d\n", b->nseg);
		fprintf(f, "channels                     %d\n", b->nchan);
		for (i = 0; i <= maxlevel; i++)
			fprintf(f, "level %-2d                     %d channels, %d segments\n", i, chans[i],
			        segs[i]);
		fprintf(f, "main channel length          %.4f (%s %.4f)\n", main_len, way ? "way" : "drop", reach);
		fprintf(f, "branches off main, expected  %.4f (branching %s)\n", b->expected_branches,
		        s->branching == BRANCH_RANDOM ? "random" : "controlled");
	}
	if (way)
		kind_write(f, b, s, json);
	if (s->nsolid > 0)
		strike_write(f, b, s, json);
	acc_write(f, "deviation_deg", &dev, json, 0);
	acc_write(f, "turn_deg", &turn, json, 0);
	acc_write(f, "branch_angle_deg", &angle, json, 0);
	acc_write(f, "branch_height", &height, json, 0);
	shape_write(f, b, s, json);
	if (json)
		fprintf(f, "}\n");
}
