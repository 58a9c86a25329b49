/*
** The shading's media as line integrals (zap render --media): along any
** ray, what the include's densities add up to, computed here on its own,
** so that POV-Ray can be checked at every angle, not only side on.
*/
#ifndef ZAP_MEDIA_H
#define ZAP_MEDIA_H

#include "vec.h"

/* The channel's radial density for exp(-x^n), unit half-width: the
 * inverse Abel transform, tabulated out to x = reach and 0 past it. */
typedef struct {
	double n, reach, step;
	int len;
	double *rho;
} MediaProfile;

/* 0, or -1 when out of memory. */
int media_profile(MediaProfile *p, double n, double reach);
void media_profile_free(MediaProfile *p);

/* Along the ray o + t d (d a unit vector, t >= 0): the integral of
 * rho(r / w) / w, r the distance to the segment a-b, where r < w reach;
 * with fog > 0, each point's weighted by the fog's exp(-t / fog). */
double media_channel(const MediaProfile *p, Vec a, Vec b, double w, double fog, Vec o, Vec d);

/* The same for the glow's exp(-(r/W)^2) / (W sqrt(pi)), cut at r = reach,
 * in closed form without fog. */
double media_glow(Vec a, Vec b, double W, double reach, double fog, Vec o, Vec d);

/* glow_sum = channel: a ball's exp(-(|p - c|/W)^2) / (W sqrt(pi)), cut
 * at |p - c| = reach. */
double media_ball(Vec c, double W, double reach, double fog, Vec o, Vec d);

#endif
