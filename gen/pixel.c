/* The channels' prefilter; see pixel.h. */
#include <math.h>
#include <stdlib.h>

#include "pixel.h"
#include "up.h"

/* A pixel at most 1/8 of the channel's half-width (the channel 16
 * pixels wide or more) is left out; then buckets an eighth of an octave
 * apart, the footprint within 4.4% of the pixel's (a quarter octave let
 * a random case fall to 98.7% of its pixels, make verify). The pixel
 * square projected on a line at angle t to an image axis is a box cos t
 * wide convolved with one sin t wide: t is taken at 7.5, 22.5 or 37.5
 * degrees. */
#define PIXEL_Q0 (1.0 / 8)
#define PIXEL_STEPS 8
#define PIXEL_ANGLES 3
#define PIXEL_GRID 8192     /* F's and G's steps over exp(-x^n)'s extent */
#define PIXEL_SIMPSON 512  /* intervals of the inverse Abel transform's rule */

/* The box's extent along a unit axis a: its size d projected. */
static double
extent(Vec a, Vec d)
{
	return fabs(a.x) * d.x + fabs(a.y) * d.y + fabs(a.z) * d.z;
}

void
pixel_frame(Pixel *px, const Bolt *b, int width, int height, double margin, Vec up)
{
	double t = tan(15 * PI / 180), aspect = (double)width / height, h;
	Vec c = vec_scale(vec_add(b->lo, b->hi), 0.5), d = vec_scale(vec_sub(b->hi, b->lo), 1 + 2 * margin);
	Turn u = up_turn(up);   /* the camera's right, up and forward */
	Vec sz = vec(extent(u.x, d), extent(u.y, d), extent(u.z, d));

	h = fmax(fmax(sz.y, sz.x / aspect), 1e-6);
	ref_camera_default(&px->cam, width, height);
	px->on = 1;
	px->cam.location = vec_sub(c, vec_scale(u.z, h / 2 / t + sz.z / 2));
	px->cam.look_at = c;
	px->cam.right = vec_scale(u.x, aspect);
	px->cam.up = px->cam.sky = u.y;
	px->cam.angle = 2 * atan(t * aspect) * 180 / PI;
}

int
pixel_bucket(const Pixel *px, Vec a, Vec b, double hw)
{
	const Camera *c = &px->cam;
	Vec dir, right, up, m = vec_scale(vec_add(a, b), 0.5), rel = vec_sub(m, c->location), u = vec_sub(b, a);
	double size, depth = 1, x = 0, y = 0, sx, sy, t, k;

	ref_camera_vectors(c, &dir, &right, &up);
	if (!c->orthographic) {
		depth = vec_dot(rel, dir) / vec_len(dir);
		if (!(depth > 0))
			return -1;
		x = vec_dot(rel, right) / vec_len(right) / depth;
		y = vec_dot(rel, up) / vec_len(up) / depth;
		depth /= vec_len(dir);
	}
	size = depth * vec_len(right) / c->width;
	if (!(hw > 0))
		return -1;
	k = floor(PIXEL_STEPS * log2(size / hw / PIXEL_Q0) + 0.5);
	if (k < 0)
		return -1;
	k = k >= PIXEL_BUCKETS / PIXEL_ANGLES ? PIXEL_BUCKETS / PIXEL_ANGLES - 1 : k;
	/* the segment's direction in the image: a segment seen end on, 22.5 */
	sx = fabs(vec_dot(u, right) / vec_len(right) - x * vec_dot(u, dir) / vec_len(dir));
	sy = fabs(vec_dot(u, up) / vec_len(up) - y * vec_dot(u, dir) / vec_len(dir));
	t = fmax(sx, sy) > 1e-9 * vec_len(u) ? atan2(fmin(sx, sy), fmax(sx, sy)) * 180 / PI : 22.5;
	return (int)k * PIXEL_ANGLES + (int)fmin(t / 45 * PIXEL_ANGLES, PIXEL_ANGLES - 1);
}

void
pixel_footprint(int k, double *a, double *b)
{
	double q = PIXEL_Q0 * pow(2, (double)(k / PIXEL_ANGLES) / PIXEL_STEPS);
	double t = (k % PIXEL_ANGLES + 0.5) * 45 / PIXEL_ANGLES * PI / 180;

	*a = q * cos(t);
	*b = q * sin(t);
}

double
pixel_reach(int k)
{
	double a, b;

	pixel_footprint(k, &a, &b);
	return (a + b) / 2;
}

/* F(x) and G(x), odd and even, linear between grid points and beyond
 * the extent as the integrals of a profile that is 0 there */
static double
F_at(const PixelProfile *pp, double x)
{
	double a = fabs(x) / pp->h, v;
	int k = (int)a;

	v = k >= PIXEL_GRID ? pp->F[PIXEL_GRID] : pp->F[k] + (pp->F[k + 1] - pp->F[k]) * (a - k);
	return x < 0 ? -v : v;
}

static double
G_at(const PixelProfile *pp, double x)
{
	double a = fabs(x) / pp->h;
	int k = (int)a;

	if (k >= PIXEL_GRID)
		return pp->G[PIXEL_GRID] + pp->F[PIXEL_GRID] * (fabs(x) - pp->xn);
	return pp->G[k] + (pp->G[k + 1] - pp->G[k]) * (a - k);
}

/* The convolved cross-section P(d): the profile's second integral's
 * second difference over the boxes, u and v the footprint's corners. a
 * 0: the profile itself. */
static double
cross(const PixelProfile *pp, double d)
{
	double a = pp->a, b = pp->b, u = (a + b) / 2, v = (a - b) / 2;

	if (a == 0)
		return exp(-pow(fabs(d), pp->n));
	return (G_at(pp, d + u) - G_at(pp, d + v) - G_at(pp, d - v) + G_at(pp, d - u)) / (a * b);
}

/* P'(d) / d: the first integral's second difference, over d */
static double
slope_over(const PixelProfile *pp, double d)
{
	double a = pp->a, b = pp->b, u = (a + b) / 2, v = (a - b) / 2, n = pp->n;

	if (d == 0)     /* P'(d) / d at 0 is P''(0) */
		return 2 * (exp(-pow(u, n)) - exp(-pow(v, n))) / (a * b);
	return (F_at(pp, d + u) - F_at(pp, d + v) - F_at(pp, d - v) + F_at(pp, d - u)) / (a * b) / d;
}

/* rho(r) = -(1/pi) int_r^inf P'(d) / sqrt(d^2 - r^2) dd; with
 * d = sqrt(r^2 + s^2) this is -(1/pi) int_0^inf P'(d) / d ds, whose
 * integrand has no singularity (Simpson's rule) */
double
pixel_density(double u, const void *arg)
{
	const PixelProfile *pp = arg;
	double x = pp->xn + (pp->a + pp->b) / 2, r = u * x, smax, h, sum = 0;
	int k;

	if (r >= x)
		return 0;
	smax = sqrt(x * x - r * r);
	h = smax / PIXEL_SIMPSON;
	for (k = 0; k <= PIXEL_SIMPSON; k++) {
		double s = k * h;
		sum += slope_over(pp, sqrt(r * r + s * s)) * (k == 0 || k == PIXEL_SIMPSON ? 1 : k % 2 ? 4 : 2);
	}
	return -sum * h / 3 / PI;
}

/* f's integral from 0 over the grid of step h (the trapezoid rule), and
 * that one's, in one block: F, then G at F + PIXEL_GRID + 1. NULL when
 * out of memory. */
static double *
integrals(double h, double (*f)(double x, const void *arg), const void *arg)
{
	double *F = malloc(2 * (PIXEL_GRID + 1) * sizeof *F), *G, fa = f(0, arg);
	int i;

	if (!F)
		return NULL;
	G = F + PIXEL_GRID + 1;
	F[0] = G[0] = 0;
	for (i = 1; i <= PIXEL_GRID; i++) {
		double fb = f(i * h, arg);
		F[i] = F[i - 1] + (fa + fb) / 2 * h;
		G[i] = G[i - 1] + (F[i - 1] + F[i]) / 2 * h;
		fa = fb;
	}
	return F;
}

/* exp(-x^n), arg n */
static double
power_profile(double x, const void *arg)
{
	return exp(-pow(x, *(const double *)arg));
}

int
pixel_profile(PixelProfile *pp, double n, int k, double xn)
{
	double line = 0, disc = 0, x, h;
	int i;

	pp->n = n, pp->xn = xn;
	pp->a = pp->b = 0;
	if (k >= 0)
		pixel_footprint(k, &pp->a, &pp->b);
	x = xn + (pp->a + pp->b) / 2;
	pp->h = xn / PIXEL_GRID;
	pp->F = integrals(pp->h, power_profile, &pp->n);
	if (!pp->F)
		return -1;
	pp->G = pp->F + PIXEL_GRID + 1;
	/* its light: per unit length of cylinder the cross-section's integral,
	 * in a whole ball (the two half balls) the same over a disc */
	h = x / PIXEL_GRID;
	for (i = 0; i <= PIXEL_GRID; i++) {
		double v = cross(pp, i * h), wt = i == 0 || i == PIXEL_GRID ? 1 : i % 2 ? 4 : 2;
		line += 2 * v * wt;
		disc += 2 * PI * i * h * v * wt;
	}
	pp->cap = disc / line;
	pp->F1 = pp->G1 = NULL;
	return 0;
}

void
pixel_profile_free(PixelProfile *pp)
{
	free(pp->F);
	free(pp->F1);
	pp->F = pp->G = pp->F1 = pp->G1 = NULL;
}

/* G1, the second integral of x rho0(|x|), odd; linear between grid
 * points and beyond the extent as that of a density 0 there */
static double
G1_at(const PixelProfile *pp, double x)
{
	double a = fabs(x) / pp->h, v;
	int k = (int)a;

	if (k >= PIXEL_GRID)
		v = pp->G1[PIXEL_GRID] + pp->F1[PIXEL_GRID] * (fabs(x) - pp->xn);
	else
		v = pp->G1[k] + (pp->G1[k + 1] - pp->G1[k]) * (a - k);
	return x < 0 ? -v : v;
}

/* x rho0(x), for integrals */
typedef struct {
	double (*rho0)(double x, const void *arg);
	const void *arg;
} Moment;

static double
moment_at(double x, const void *arg)
{
	const Moment *m = arg;

	return x * m->rho0(x, m->arg);
}

int
pixel_ball(PixelProfile *pp, double (*rho0)(double x, const void *arg), const void *arg)
{
	Moment m = {rho0, arg};

	pp->F1 = integrals(pp->h, moment_at, &m);
	if (!pp->F1)
		return -1;
	pp->G1 = pp->F1 + PIXEL_GRID + 1;
	return 0;
}

double
pixel_ball_density(double u, const void *arg)
{
	const PixelProfile *pp = arg;
	double a = pp->a, b = pp->b, hu = (a + b) / 2, hv = (a - b) / 2, x = pp->xn + hu, r = fmax(u * x, pp->h);

	if (u * x >= x)
		return 0;
	return (G1_at(pp, r + hu) - G1_at(pp, r + hv) - G1_at(pp, r - hv) + G1_at(pp, r - hu)) / (a * b) / r;
}
