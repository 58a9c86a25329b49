/* The channel's profiles as numbers; see profile.h. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "profile.h"
#include "vec.h"

/* x^e, by multiplying where e is a whole number up to 64 (n = 10 and 4
 * take q^(n/2) that way): the tables call it hundreds of thousands of
 * times, where pow would dominate what every include costs */
static double
pow_e(double x, double e)
{
	double y = 1;
	int k;

	if (!(e >= 0 && e <= 64) || e != (int)e)
		return pow(x, e);
	for (k = (int)e; k > 0; k >>= 1, x *= x)
		if (k & 1)
			y *= x;
	return y;
}

/* rho(r) = -(1/pi) int_r^inf f'(d) / sqrt(d^2 - r^2) dd for f = exp(-d^n);
 * with d = sqrt(r^2 + s^2) this is (n/pi) int_0^inf q^(n-2) exp(-q^n) ds,
 * q = sqrt(r^2 + s^2), an integrand without the singularity. Simpson's
 * rule out to q^n = 60 on m intervals (abel_intervals). */
static double
abel_inverse(double n, double r, int m)
{
	double qmax = pow(60.0, 1.0 / n), smax, h, sum = 0;
	int k;

	if (r >= qmax)
		return 0;
	smax = sqrt(qmax * qmax - r * r);
	h = smax / m;
	for (k = 0; k <= m; k++) {
		double s = k * h, q2 = r * r + s * s, qn = pow_e(q2, n / 2);
		/* q^(n-2) exp(-q^n); at q = 0 (r = 0 only for n >= 2) q^(n-2) is 1 or 0 */
		double v = q2 > 0 ? qn / q2 * exp(-qn) : n == 2;
		sum += v * (k == 0 || k == m ? 1 : k % 2 ? 4 : 2);
	}
	return n / PI * sum * h / 3;
}

/* A profile's n, its extent x and the innermost radius it is read at. */
typedef struct {
	double n, x, r0;
	int m;
} Abel;

/* The fewest intervals, 128 to 1024 (4096 for n < 2, whose integrand is
 * steep at small q), whose rule agrees with twice as many to 1e-12 of the
 * axis value at radii from the axis to 0.9 of the extent, the small ones
 * where q^(n-2) bends sharply. Even n is smooth there and takes 128 (n = 2
 * to 20); n = 3 and 5 take 1024, n = 50 512. Checked in Python against
 * 8192 on 300 radii: as close as 1024 everywhere, 3e-13 of the peak at
 * worst. */
static int
abel_intervals(const Abel *a)
{
	double f[7] = {0, 1.0 / 512, 1.0 / 128, 1.0 / 32, 1.0 / 8, 0.5, 0.9};
	int m, max = a->n < 2 ? 4096 : 1024, i;

	for (m = 128; m < max; m *= 2) {
		double top = fabs(abel_inverse(a->n, a->r0, 2 * m));
		for (i = 0; i < 7; i++) {
			double r = i ? f[i] * a->x : a->r0;
			if (fabs(abel_inverse(a->n, r, m) - abel_inverse(a->n, r, 2 * m)) > 1e-12 * top)
				break;
		}
		if (i == 7)
			break;
	}
	return m;
}

/* A profile f over u in [0, 1] on the grid k / PROFILE_GRID, evaluated
 * where needed: val[k] once have[k]. */
typedef struct {
	double (*f)(double u, const void *arg);
	const void *arg;
	double top, tol;
	double val[PROFILE_GRID + 1];
	char have[PROFILE_GRID + 1];
} Grid;

static double
grid_at(Grid *g, int k)
{
	if (!g->have[k]) {
		g->val[k] = g->f((double)k / PROFILE_GRID, g->arg);
		g->have[k] = 1;
	}
	return g->val[k];
}

/* Halve [a, b] while its middle is off the chord by more than tol x top. */
static void
refine(Grid *g, int a, int b)
{
	int m = (a + b) / 2;

	if (b - a > 1 && fabs(grid_at(g, m) - (grid_at(g, a) + grid_at(g, b)) / 2) > g->tol * g->top) {
		refine(g, a, m);
		refine(g, m, b);
	}
}

/* Whether the chord from grid point a to b is within tol x top of every
 * evaluated point between. */
static int
chord_fits(Grid *g, int a, int b, double tol)
{
	int k;

	for (k = a + 1; k < b; k++)
		if (g->have[k] && fabs(g->val[a] + (g->val[b] - g->val[a]) * (k - a) / (b - a) - g->val[k]) > tol * g->top)
			return 0;
	return 1;
}

/* f's map: the grid refined by halving to a quarter of the tolerance,
 * then the fewest of its points (greedily, from u = 0) whose chords stay
 * within the tolerance of all the others. At most max entries (up to
 * PROFILE_TABLE): failing that, twice the tolerance. Returns the largest
 * value. */
double
profile_table(double (*f)(double u, const void *arg), const void *arg, ProfileTable *t, int max)
{
	static _Thread_local Grid g;   /* 37 KB: not on the stack */
	double tol = PROFILE_TOL;
	int k, a, b, coarse = PROFILE_GRID / 16;

	for (;;) {
		memset(g.have, 0, sizeof g.have);
		g.f = f;
		g.arg = arg;
		g.top = 0;
		g.tol = tol / 4;
		for (k = 0; k <= PROFILE_GRID; k += coarse)
			g.top = fmax(g.top, grid_at(&g, k));
		for (k = 0; k < PROFILE_GRID; k += coarse)
			refine(&g, k, k + coarse);
		for (k = 0; k <= PROFILE_GRID; k++)
			if (g.have[k])
				g.top = fmax(g.top, g.val[k]);
		t->n = 0;
		for (a = 0; a < PROFILE_GRID && t->n < max - 1; a = b) {
			t->u[t->n] = (double)a / PROFILE_GRID;
			t->v[t->n++] = g.val[a] / g.top;
			for (b = a + 1; !g.have[b]; b++)
				;
			for (k = b + 1; k <= PROFILE_GRID; k++)
				if (g.have[k]) {
					if (!chord_fits(&g, a, k, tol))
						break;
					b = k;
				}
		}
		if (a == PROFILE_GRID)
			break;
		tol *= 2;
	}
	/* beyond the extent the density is zero: the lookup clamps there */
	t->u[t->n] = 1;
	t->v[t->n++] = 0;
	return g.top;
}

double
profile_extent(double n)
{
	return pow(log(1 / PROFILE_EPS), 1 / n);
}

/* rho(u x); n < 2 is singular on the axis: there, its value a quarter of
 * a 255th of the extent out */
static double
abel_at(double u, const void *arg)
{
	const Abel *a = arg;

	return abel_inverse(a->n, u == 0 ? a->r0 : u * a->x, a->m);
}

void
profile_abel_table(double n, ProfileTable *t, double *extent, double *peak)
{
	Abel a;

	a.n = n;
	a.x = *extent = profile_extent(n);
	a.r0 = n < 2 ? a.x / (4 * 255) : 0;
	a.m = abel_intervals(&a);
	*peak = profile_table(abel_at, &a, t, PROFILE_TABLE);
}

