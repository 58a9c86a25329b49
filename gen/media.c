/* The shading's media as line integrals; see media.h. */
#include <math.h>
#include <stdlib.h>

#include "media.h"

#define PROFILE_STEPS 4096   /* table entries over [0, reach] */
#define ABEL_PANELS 2000     /* Simpson panels of one inverse Abel integral */

/* rho(x) = (n / pi) int_0^inf y^(n-2) exp(-y^n) ds, y = sqrt(x^2 + s^2):
 * the inverse Abel transform of exp(-x^n), with s = u^2 so that the
 * integrand, 2 u^(2n-3) at x = 0, stays finite there for n >= 1.5 (the
 * comparisons' range; below it rho(0) comes out low, by 3e-3 of the
 * peak side on at n = 1). */
static double
abel_rho(double n, double x)
{
	double top = pow(50, 1 / (2 * n)), h = top / ABEL_PANELS, sum = 0;
	int k;

	for (k = 0; k <= ABEL_PANELS; k++) {
		double u = k * h, y2 = x * x + u * u * u * u, v = 0;
		if (y2 > 0)
			v = 2 * u * pow(y2, (n - 2) / 2) * exp(-pow(y2, n / 2));
		sum += v * (k == 0 || k == ABEL_PANELS ? 1 : k % 2 ? 4 : 2);
	}
	return n / PI * sum * h / 3;
}

int
media_profile(MediaProfile *p, double n, double reach)
{
	int k;

	p->n = n;
	p->reach = reach;
	p->len = PROFILE_STEPS + 1;
	p->step = reach / PROFILE_STEPS;
	p->rho = malloc((size_t)p->len * sizeof *p->rho);
	if (!p->rho)
		return -1;
	for (k = 0; k < p->len; k++)
		p->rho[k] = abel_rho(n, k * p->step);
	return 0;
}

void
media_profile_free(MediaProfile *p)
{
	free(p->rho);
	p->rho = NULL;
}

static double
profile_at(const MediaProfile *p, double x)
{
	double f = x / p->step;
	int k = (int)f;

	if (x >= p->reach)
		return 0;
	return p->rho[k] + (p->rho[k + 1] - p->rho[k]) * (f - k);
}

/* A stretch [t0, t1] of the ray over which the squared distance to the
 * segment is one quadratic, q(t) = qa t^2 + qb t + qc: beside the
 * segment, or beyond one of its ends. */
typedef struct {
	double t0, t1, qa, qb, qc;
} Piece;

/* Cuts p to where q(t) < R^2; 0 when nothing is left. */
static int
clip(Piece *p, double R2)
{
	double c = p->qc - R2, disc, r0, r1;

	if (p->qa < 1e-14)  /* a ray along the axis: q is constant */
		return c < 0 && p->t1 > p->t0;
	disc = p->qb * p->qb - 4 * p->qa * c;
	if (disc <= 0)
		return 0;
	r0 = (-p->qb - sqrt(disc)) / (2 * p->qa);
	r1 = (-p->qb + sqrt(disc)) / (2 * p->qa);
	p->t0 = fmax(p->t0, r0);
	p->t1 = fmin(p->t1, r1);
	return p->t1 > p->t0;
}

/* The ray's pieces within distance R of segment a-b, at most three. */
static int
pieces(Vec a, Vec b, double R, Vec o, Vec d, Piece *out)
{
	Vec ab = vec_sub(b, a), w0 = vec_sub(o, a), w1 = vec_sub(o, b);
	double L = vec_len(ab), bu = 0, e = 0, lo = -HUGE_VAL, hi = HUGE_VAL;
	Piece body, ca = {0, HUGE_VAL, 1, 2 * vec_dot(d, w0), vec_dot(w0, w0)};
	Piece cb = {0, HUGE_VAL, 1, 2 * vec_dot(d, w1), vec_dot(w1, w1)};
	int n = 0;

	if (L <= 0) {
		out[0] = ca;
		return clip(&out[0], R * R);
	}
	ab = vec_scale(ab, 1 / L);
	bu = vec_dot(d, ab);
	e = vec_dot(w0, ab);
	body = (Piece){0, HUGE_VAL, 1 - bu * bu, 2 * (vec_dot(d, w0) - e * bu), vec_dot(w0, w0) - e * e};
	/* s(t) = e + t bu along the axis: the body where 0 <= s <= L */
	if (fabs(bu) < 1e-12) {
		if (e < 0)
			body.t1 = 0, cb.t1 = 0;
		else if (e > L)
			body.t1 = 0, ca.t1 = 0;
		else
			ca.t1 = 0, cb.t1 = 0;
	} else {
		lo = -e / bu, hi = (L - e) / bu;
		if (bu < 0) {
			double t = lo;
			lo = hi, hi = t;
		}
		/* body on [lo, hi]; the start's side below lo when bu > 0 */
		body.t0 = fmax(0, lo), body.t1 = hi;
		if (bu > 0)
			ca.t1 = lo, cb.t0 = fmax(0, hi);
		else
			cb.t1 = lo, ca.t0 = fmax(0, hi);
	}
	if (clip(&body, R * R))
		out[n++] = body;
	if (clip(&ca, R * R))
		out[n++] = ca;
	if (clip(&cb, R * R))
		out[n++] = cb;
	return n;
}

/* A density along one piece of the ray, times the fog's transmittance
 * exp(-t / fog) to where it is emitted (fog 0: none). */
typedef struct Integrand {
	double (*at)(const struct Integrand *, double q);
	const MediaProfile *p;
	const Piece *pc;
	double w, fog;
} Integrand;

static double
channel_q(const Integrand *f, double q)
{
	return profile_at(f->p, sqrt(fmax(q, 0)) / f->w) / f->w;
}

static double
gauss_q(const Integrand *f, double q)
{
	return exp(-fmax(q, 0) / (f->w * f->w)) / (f->w * sqrt(PI));
}

static double
integrand_at(const Integrand *f, double t)
{
	double v = f->at(f, f->pc->qa * t * t + f->pc->qb * t + f->pc->qc);

	return f->fog > 0 ? v * exp(-t / f->fog) : v;
}

static double
simpson(const Integrand *f, double a, double fa, double m, double fm, double b, double fb, double whole,
        double eps, int depth)
{
	double lm = (a + m) / 2, rm = (m + b) / 2, flm = integrand_at(f, lm), frm = integrand_at(f, rm);
	double left = (m - a) / 6 * (fa + 4 * flm + fm), right = (b - m) / 6 * (fm + 4 * frm + fb);

	if (depth <= 0 || fabs(left + right - whole) <= 15 * eps)
		return left + right + (left + right - whole) / 15;
	return simpson(f, a, fa, lm, flm, m, fm, left, eps / 2, depth - 1) +
	       simpson(f, m, fm, rm, frm, b, fb, right, eps / 2, depth - 1);
}

/* The integral of f over the piece by adaptive Simpson. */
static double
quadrature(Integrand *f)
{
	/* eight panels first, so that no panel straddles the rim unseen */
	double h = (f->pc->t1 - f->pc->t0) / 8, sum = 0;
	int k;

	for (k = 0; k < 8; k++) {
		double a0 = f->pc->t0 + k * h, b0 = a0 + h, m0 = (a0 + b0) / 2;
		double fa = integrand_at(f, a0), fm = integrand_at(f, m0), fb = integrand_at(f, b0);
		sum += simpson(f, a0, fa, m0, fm, b0, fb, h / 6 * (fa + 4 * fm + fb), 1e-8, 40);
	}
	return sum;
}

double
media_channel(const MediaProfile *p, Vec a, Vec b, double w, double fog, Vec o, Vec d)
{
	Piece pc[3];
	double sum = 0;
	int i, n = pieces(a, b, p->reach * w, o, d, pc);

	for (i = 0; i < n; i++) {
		Integrand f = {channel_q, p, &pc[i], w, fog};
		sum += quadrature(&f);
	}
	return sum;
}

/* The integral of exp(-q(t)/W^2) / (W sqrt(pi)) over the piece. */
static double
gauss_piece(const Piece *p, double W)
{
	double tc, m, s;

	if (p->qa < 1e-14)
		return exp(-p->qc / (W * W)) * (p->t1 - p->t0) / (W * sqrt(PI));
	/* q = qa (t - tc)^2 + m */
	tc = -p->qb / (2 * p->qa), m = p->qc - p->qb * p->qb / (4 * p->qa), s = sqrt(p->qa) / W;
	return exp(-m / (W * W)) / (2 * sqrt(p->qa)) * (erf(s * (p->t1 - tc)) - erf(s * (p->t0 - tc)));
}

/* In fog, by quadrature: the closed form's erf differences lose their
 * digits where the fog's term shifts the Gaussian far off the piece. */
static double
glow_piece(Piece *p, double W, double fog)
{
	Integrand f = {gauss_q, NULL, p, W, fog};

	return fog > 0 ? quadrature(&f) : gauss_piece(p, W);
}

double
media_glow(Vec a, Vec b, double W, double reach, double fog, Vec o, Vec d)
{
	Piece pc[3];
	double sum = 0;
	int i, n = pieces(a, b, reach, o, d, pc);

	for (i = 0; i < n; i++)
		sum += glow_piece(&pc[i], W, fog);
	return sum;
}

double
media_ball(Vec c, double W, double reach, double fog, Vec o, Vec d)
{
	Vec w = vec_sub(o, c);
	Piece p = {0, HUGE_VAL, 1, 2 * vec_dot(d, w), vec_dot(w, w)};

	return clip(&p, reach * reach) ? glow_piece(&p, W, fog) : 0;
}
