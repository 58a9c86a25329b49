/* Line lights; see light.h and the README's "Lights". */
#include <stdlib.h>

#include "fmt.h"
#include "light.h"

#define NUM "%g"  /* zprintf's: as printf's %.10g */

static double
seg_power(const Segment *g)
{
	return g->life * g->bright * vec_len(vec_sub(g->b, g->a));
}

/* Runs of about q light along every channel, pw[i] segment i's light;
 * out may be NULL (count only). owner[i] is the light segment i's light
 * went to. */
static int
runs_for(const Bolt *b, const double *pw, double q, Light *out, int *owner)
{
	int n = 0, c, j;

	for (c = 0; c < b->nchan; c++) {
		const Channel *ch = &b->chan[c];
		int start = ch->first, end = ch->first + ch->count;
		double acc = 0;

		for (j = start; j < end; j++) {
			acc += pw[j];
			owner[j] = n;
			if (acc >= q) {
				if (out)
					out[n] = (Light){start, j, acc};
				n++, start = j + 1, acc = 0;
			}
		}
		if (start == end)
			continue;
		if (acc >= q / 2 || (start == ch->first && ch->parent < 0)) {
			if (out)
				out[n] = (Light){start, end - 1, acc};
			n++;
		} else if (start > ch->first) {
			/* a faint end lengthens the channel's last light */
			for (j = start; j < end; j++)
				owner[j] = n - 1;
			if (out)
				out[n - 1].last = end - 1, out[n - 1].power += acc;
		} else {
			/* a faint branch gives its light to its branch point's */
			for (j = start; j < end; j++)
				owner[j] = owner[ch->parent];
			if (out)
				out[owner[ch->parent]].power += acc;
		}
	}
	return n;
}

int
light_runs(const Bolt *b, int k, Light **out)
{
	double total = 0, lo = 0, hi, *pw;
	int *owner, n, i, it;

	*out = NULL;
	if (b->nseg == 0)
		return 0;
	if (k == 0 || k >= b->nseg) {
		if (!(*out = malloc((size_t)b->nseg * sizeof **out)))
			return -1;
		for (i = 0; i < b->nseg; i++)
			(*out)[i] = (Light){i, i, seg_power(&b->seg[i])};
		return b->nseg;
	}
	owner = malloc((size_t)b->nseg * sizeof *owner);
	pw = malloc((size_t)b->nseg * sizeof *pw);
	if (!owner || !pw) {
		free(owner), free(pw);
		return -1;
	}
	for (i = 0; i < b->nseg; i++)
		total += pw[i] = seg_power(&b->seg[i]);
	/* the smallest share q that gives at most k lights; at q = 2 total
	 * every branch is faint and the main channel is one light */
	hi = 2 * total;
	for (it = 0; it < 60 && hi - lo > 1e-12 * hi; it++) {
		double mid = (lo + hi) / 2;
		if (runs_for(b, pw, mid, NULL, owner) <= k)
			hi = mid;
		else
			lo = mid;
	}
	n = runs_for(b, pw, hi, NULL, owner);
	if (!(*out = malloc((size_t)n * sizeof **out))) {
		free(owner), free(pw);
		return -1;
	}
	runs_for(b, pw, hi, *out, owner);
	free(owner), free(pw);
	return n;
}

int
light_write(FILE *f, const Bolt *b, const Spec *s, const char *P)
{
	Light *L;
	int n = light_runs(b, (int)s->lights, &L), i, written = 0;
	Vec c = s->light_colour;

	if (n < 0)
		return -1;
	zprintf(f, "// Lights (README, \"Lights\"): line lights carrying l |S| each, as the\n"
	           "// illuminance %s_Light_Color at %s_Fade_Distance from a long main channel.\n", P, P);
	zprintf(f, "#ifndef (%s_Light_Color) #declare %s_Light_Color = rgb <" NUM "," NUM "," NUM ">; #end\n",
	        P, P, c.x, c.y, c.z);
	zprintf(f, "#ifndef (%s_Light_Spacing) #declare %s_Light_Spacing = " NUM "; #end\n", P, P,
	        s->glow_width);
	zprintf(f, "#declare %s_Fade_Distance = " NUM " * %s_Place_Scale;\n", P, s->fade_distance, P);
	for (i = 0; i < n; i++)
		written += L[i].power > 0;
	zprintf(f, "#declare %s_Light_Count = %d;\n", P, written);
	zprintf(f, "#macro %s_Lights()\n", P);
	for (i = 0; i < n; i++) {
		Vec a = b->seg[L[i].first].a, e = b->seg[L[i].last].b;
		if (L[i].power <= 0)
			continue;
		zprintf(f, "Zap_Line_Light(%s_Place_F(" NUM "," NUM "," NUM "),%s_Place_F(" NUM "," NUM "," NUM "),%s_Light_Color*"
		           NUM ",%s_Fade_Distance,%s_Light_Spacing*%s_Place_Scale)\n",
		        P, a.x, a.y, a.z, P, e.x, e.y, e.z, P, L[i].power / (LIGHT_LINE_GAIN * s->fade_distance), P, P, P);
	}
	zprintf(f, "#end\n");
	zprintf(f, "#macro %s_Light_Group(Zap_Object, Zap_Global)\n"
	           "  light_group { %s_Lights() object { Zap_Object } global_lights Zap_Global }\n#end\n",
	        P, P);
	free(L);
	return 0;
}
