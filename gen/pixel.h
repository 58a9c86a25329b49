/*
** Channels prefiltered to the pixels of a camera (zap bolt with camera
** options; README, "Fast renders"). A channel's cross-section, eq. (1),
** is convolved with its pixel's footprint across it, the pixel square
** projected on the channel's normal in the image, its light kept: a ray
** through each pixel's centre then sees about what supersampling would
** (the README gives how closely, and for which pixels), and POV-Ray
** renders it without anti-aliasing, where 3 x 3 supersampling costs nine
** rays a pixel.
*/
#ifndef ZAP_PIXEL_H
#define ZAP_PIXEL_H

#include "bolt.h"
#include "ref.h"

typedef struct {
	int on;             /* 0: no prefilter */
	Camera cam;
} Pixel;

/* The footprints: a pixel over the channel's half-width in 80 steps of
 * an eighth of an octave, times 3 angles between the channel and the
 * image's nearer axis */
#define PIXEL_BUCKETS 240

/* Zap_Frame_Camera_Up(Zap_Min, Zap_Max, up, width / height, margin)
 * (zap.inc) for b, at width x height pixels. */
void pixel_frame(Pixel *px, const Bolt *b, int width, int height, double margin, Vec up);

/* The footprint's bucket for a channel of half-width hw along segment
 * a-b: -1 where the pixel is so small against the channel that it needs
 * no prefilter, or the segment is behind the camera. */
int pixel_bucket(const Pixel *px, Vec a, Vec b, double hw);
/* Bucket k's footprint: boxes *a and *b wide, in channel half-widths. */
void pixel_footprint(int k, double *a, double *b);
/* How far bucket k's footprint reaches from its middle, in channel
 * half-widths. */
double pixel_reach(int k);

/* The cross-section exp(-|x|^n) (unit half-width) convolved with a
 * footprint, as the radial density whose line integrals give it. */
typedef struct {
	double n, a, b;     /* the footprint: boxes a and b wide convolved */
	double xn;          /* where exp(-x^n) ends: the profile's extent is xn + (a + b) / 2 */
	double *F, *G;      /* the integral of exp(-x^n) from 0, and of that */
	double h;           /* their grid's step */
	double cap;         /* its half balls' light over its cylinder's per unit length */
	double *F1, *G1;    /* the integral of x rho0(x) from 0, and of that (pixel_ball) */
} PixelProfile;

/* Bucket k's profile (k -1: unconvolved); -1 when out of memory. Free
 * it with pixel_profile_free. */
int pixel_profile(PixelProfile *pp, double n, int k, double xn);
void pixel_profile_free(PixelProfile *pp);
/* The density at r = u times the extent, for shade.c's tables (arg a
 * PixelProfile). */
double pixel_density(double u, const void *arg);
/* A capsule's half balls, for pp of a footprint (k >= 0), from rho0
 * (arg), the unconvolved density at x half-widths: a ball whose
 * integrals over planes are the unconvolved ball's convolved with the
 * footprint, as the cylinder's line integrals are. So a run of short
 * segments is a channel prefiltered as a long one is, and a ball keeps
 * its light. A radial density from its plane integrals R is
 * -R'(r) / (2 pi r), and R' = -2 pi r rho0(r): the density is
 * (x rho0(|x|) convolved with the footprint)(r) / r. -1 when out of
 * memory. */
int pixel_ball(PixelProfile *pp, double (*rho0)(double x, const void *arg), const void *arg);
/* The half balls' density at r = u times the extent, as pixel_density
 * the cylinder's. */
double pixel_ball_density(double u, const void *arg);

#endif
