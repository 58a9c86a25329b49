/*
** Thunder (README, "Thunder"): every segment lit by a return stroke is a
** line source of one N-wave (Few 1969), heard at a listener after the
** time sound takes to cross the distance, spread cylindrically near the
** segment and spherically far from it, and smoothed by the air the more
** the farther it travels.
*/
#ifndef ZAP_THUNDER_H
#define ZAP_THUNDER_H

#include <stdio.h>

#include "bolt.h"
#include "spec.h"
#include "storm.h"

#define THUNDER_C 343.0        /* m/s, sound in air at 20 C */
#define THUNDER_P0 101325.0    /* Pa, the air's pressure */
#define THUNDER_E0 1e5         /* J/m a channel dissipates in a stroke of intensity 1 */
#define THUNDER_SMOOTH 2e-6    /* s of smoothing a metre travelled: the air's absorption */
#define THUNDER_LINE 10.0      /* m: a channel sounds as a line within it, as a point beyond */
#define THUNDER_LONGEST 3600.0 /* s: the longest sound zap writes */

typedef struct {
	Vec listener;      /* in the scene's space, as the bolt is */
	Vec right;         /* the listener's right (unit): stereo; 0: mono */
	double rate;       /* samples a second */
} ThunderOptions;

typedef struct {
	float *s;          /* frames of 1 or 2 channels, interleaved */
	long n;            /* frames */
	int channels;
} Sound;

/* N-wave of a channel dissipating e J/m: Few's relaxation radius
 * R0 = sqrt(e / (pi p0)), and the wave's length T = 0.66 R0 / (0.63 c):
 * an N-wave's spectrum peaks at 0.66 / T, here Few's 0.63 c / R0. */
double thunder_radius(double e);
double thunder_length(double e);

/* The strokes of s's timeline that light b: their count, and for stroke k
 * its time in seconds from the start of frame 1 and its peak intensity on
 * the main channel (branches sound with the first alone). */
int thunder_strokes(const Spec *s, double *t, double *peak, int most);

/* The pressure at the listener, long enough for the last wave to arrive
 * and the animation to end; -1 when out of memory, -2 when that would be
 * longer than THUNDER_LONGEST (*seconds says how long), THUNDER_INSIDE
 * when the listener is within a segment's relaxation radius. */
#define THUNDER_INSIDE (-3)
int thunder_render(const Bolt *b, const Spec *s, const ThunderOptions *o, Sound *out, double *seconds);

/* A storm's thunder: every flash's, its frame 1 at the storm frame it
 * starts, its strokes up to the storm's last frame. 0, or -1, -2 and
 * THUNDER_INSIDE as thunder_render's, THUNDER_UNSCALED when a flash's spec has no
 * metres_per_unit, or a flash's spec's or growth's ZAP_ code (said). */
#define THUNDER_UNSCALED 100
int thunder_storm(const Storm *st, const ThunderOptions *o, Sound *out, double *seconds);
/* seconds of silence: 0, -1 or -2 as thunder_render's */
int thunder_silence(const ThunderOptions *o, double seconds, Sound *out);

/* out (scaled in place) as a 16-bit WAV, its loudest sample at peak of
 * full scale. -1 after saying why, when libsndfile or memory fails. */
int thunder_write_wav(FILE *f, const Sound *out, double rate, double peak);

#endif
