/* Animation curves and frames; see anim.h and the README's "Animation". */
#include <limits.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "anim.h"

/* No intensity falls below this, so a long fade never leaves a container
 * without light (whose density POV-Ray would be given as 0/0). */
#define ANIM_FLOOR 1e-9

int
anim_period(const Spec *s)
{
	double p = floor(s->stroke_interval * s->slow_motion * s->fps + 0.5);

	return p < 2 ? 2 : (int)p;
}

/* Sinusoid (the paper): peaks at the strokes, each later_strokes times the
 * one before, never below a quarter of the envelope between them, and the
 * envelope alone after the last. Strokes: each a jump to its peak (1, then
 * later_strokes) decaying by e^-4 over a period, the strokes' tails added. */
double
anim_main(const Spec *s, int f)
{
	int P = anim_period(s), S = (int)s->strokes, k;
	double u = f - s->leader_frames, v = 0, c;

	if (u < 0)
		return s->leader_brightness;
	if (s->type != TYPE_CLOUD_TO_GROUND) {
		/* no ground, no return stroke: once the leader has made its way, a
		 * continuing current from the leader's light up to 1, flickering
		 * at the stroke period and fading by later_strokes a period */
		c = cos(PI * u / P);
		return fmax(pow(s->later_strokes, u / P) *
		                (s->leader_brightness + (1 - s->leader_brightness) * c * c),
		            ANIM_FLOOR);
	}
	if (s->return_strokes == STROKES_SINUSOID) {
		double env = pow(s->later_strokes, u / P);
		if (u > (double)(S - 1) * P)
			return fmax(env, ANIM_FLOOR);
		c = cos(PI * u / P);
		return fmax(env * (0.25 + 0.75 * c * c), ANIM_FLOOR);
	}
	for (k = 0; k < S && (double)k * P <= u; k++)
		v += (k ? s->later_strokes : 1) * exp(-4 * (u - (double)k * P) / P);
	return fmax(v, ANIM_FLOOR);
}

/* The branches light with the first stroke only and fade as its pulse;
 * with no return stroke, they carry the continuing current with the main
 * channel. */
double
anim_branch(const Spec *s, int f)
{
	double u = f - s->leader_frames;

	if (s->type != TYPE_CLOUD_TO_GROUND)
		return anim_main(s, f);

	return u < 0 ? s->leader_brightness : fmax(exp(-4 * u / anim_period(s)), ANIM_FLOOR);
}

int
anim_reached(const Bolt *b, const Spec *s, int i, int f)
{
	double last = b->seg[b->chan[0].count - 1].age, age = b->seg[i].age;
	double now = fmin((double)f, s->leader_frames);

	return age == 0 || (age + 1) * s->leader_frames <= now * (last + 1);
}

int
anim_frame(const Bolt *full, const Spec *s, int f, Bolt *out)
{
	int *map = malloc((size_t)full->nseg * sizeof *map), c, j;
	double main = anim_main(s, f), branch = anim_branch(s, f);

	memset(out, 0, sizeof *out);
	out->seg = malloc((size_t)full->nseg * sizeof *out->seg);
	out->chan = malloc((size_t)full->nchan * sizeof *out->chan);
	if (!map || !out->seg || !out->chan) {
		free(map);
		bolt_free(out);
		return -1;
	}
	for (j = 0; j < full->nseg; j++)
		map[j] = -1;
	out->capseg = full->nseg;
	out->capchan = full->nchan;
	/* ages grow along a channel and from a branch point into its
	 * branch, so what is reached is a prefix of each channel, and a
	 * segment's parent is reached before it */
	for (c = 0; c < full->nchan; c++) {
		const Channel *ch = &full->chan[c];
		Channel *nc = &out->chan[out->nchan];

		*nc = *ch;
		nc->first = out->nseg;
		nc->parent = ch->parent >= 0 ? map[ch->parent] : -1;
		for (j = ch->first; j < ch->first + ch->count && anim_reached(full, s, j, f); j++) {
			Segment *g = &out->seg[out->nseg];
			*g = full->seg[j];
			g->parent = g->parent >= 0 ? map[g->parent] : -1;
			g->channel = out->nchan;
			g->bright = g->level == 0 ? main : branch;
			map[j] = out->nseg++;
		}
		nc->count = out->nseg - nc->first;
		if (nc->count > 0)
			out->nchan++;
	}
	out->expected_branches = full->expected_branches;
	out->struck = full->struck;
	out->strike = full->strike;
	bolt_bounds(out);
	free(map);
	return 0;
}

/* The frame from which segment i shows (reached frames are the f >= it),
 * or INT_MAX for a segment the contact leaves out. */
static int
first_frame(const Bolt *b, const Spec *s, int i)
{
	double last = b->seg[b->chan[0].count - 1].age;
	int f = (int)ceil((b->seg[i].age + 1) * s->leader_frames / (last + 1));

	if (!anim_reached(b, s, i, (int)ceil(s->leader_frames)))
		return INT_MAX;
	f = f < 1 ? 1 : f;
	while (f > 1 && anim_reached(b, s, i, f - 1))
		f--;
	while (!anim_reached(b, s, i, f))
		f++;
	return f;
}

/* One pass over the segments, bucketing each by the frame it first shows,
 * then one over the frames: time linear in segments plus frames. */
int
anim_timeline(FILE *f, const Bolt *b, const Spec *s)
{
	int nf = (int)s->frames, fr, i, n = 0;
	double *lm = calloc((size_t)nf + 2, sizeof *lm), *lb = calloc((size_t)nf + 2, sizeof *lb);
	int *cnt = calloc((size_t)nf + 2, sizeof *cnt);
	double sum_main = 0, sum_branch = 0;

	if (!lm || !lb || !cnt) {
		free(lm);
		free(lb);
		free(cnt);
		return -1;
	}
	for (i = 0; i < b->nseg; i++) {
		const Segment *g = &b->seg[i];
		int k = first_frame(b, s, i);
		double l = g->life * vec_len(vec_sub(g->b, g->a));
		if (k > nf)
			k = nf + 1;
		cnt[k]++;
		if (g->level == 0)
			lm[k] += l;
		else
			lb[k] += l;
	}
	fprintf(f, "# contact_frame %.0f stroke_period %d strokes %.0f fps %g\n", s->leader_frames,
	        anim_period(s), s->strokes, s->fps);
	fprintf(f, "# frame main branch segments light\n");
	for (fr = 1; fr <= nf; fr++) {
		double main = anim_main(s, fr), branch = anim_branch(s, fr);
		n += cnt[fr];
		sum_main += lm[fr];
		sum_branch += lb[fr];
		fprintf(f, "%d %.6f %.6f %d %.6f\n", fr, main, branch, n, sum_main * main + sum_branch * branch);
	}
	free(lm);
	free(lb);
	free(cnt);
	return 0;
}
