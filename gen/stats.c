/* zap stats; see stats.h. */
#include <math.h>
#include <string.h>

#include "stats.h"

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

void
stats_write(FILE *f, const Bolt *b, const Spec *s, int json)
{
	int chans[MAXLEVEL] = {0}, segs[MAXLEVEL] = {0}, maxlevel = 0, i;
	Acc dev = {0}, turn = {0}, angle = {0}, height = {0};
	double main_len = 0;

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
		fprintf(f, "],\n  \"main_length\": %.6g,\n  \"drop\": %.6g,\n", main_len,
		        s->seed_point.y - s->target.y);
		fprintf(f, "  \"branching\": \"%s\",\n  \"expected_branches\": %.6g,\n",
		        s->branching == BRANCH_RANDOM ? "random" : "controlled", b->expected_branches);
	} else {
		fprintf(f, "seed                         %.0f\n", s->seed);
		fprintf(f, "segments                     %d\n", b->nseg);
		fprintf(f, "channels                     %d\n", b->nchan);
		for (i = 0; i <= maxlevel; i++)
			fprintf(f, "level %-2d                     %d channels, %d segments\n", i, chans[i],
			        segs[i]);
		fprintf(f, "main channel length          %.4f (drop %.4f)\n", main_len,
		        s->seed_point.y - s->target.y);
		fprintf(f, "branches off main, expected  %.4f (branching %s)\n", b->expected_branches,
		        s->branching == BRANCH_RANDOM ? "random" : "controlled");
	}
	acc_write(f, "deviation_deg", &dev, json, 0);
	acc_write(f, "turn_deg", &turn, json, 0);
	acc_write(f, "branch_angle_deg", &angle, json, 0);
	acc_write(f, "branch_height", &height, json, 1);
	if (json)
		fprintf(f, "}\n");
}
