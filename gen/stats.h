/*
** Bolt statistics (zap stats): counts per branch level and the angles and
** heights that section 3 specifies, as text or JSON.
*/
#ifndef ZAP_STATS_H
#define ZAP_STATS_H

#include <stdio.h>

#include "bolt.h"
#include "spec.h"

/* The measures a photograph of lightning is held to (README, "The look"). */
enum { STATS_SCALES = 4 };
extern const int stats_scale[STATS_SCALES];   /* 1, 4, 16, 64 segments */

typedef struct {
	double turn[STATS_SCALES];   /* mean turn between successive chords, degrees; NAN if under 2 chords */
	int turns[STATS_SCALES];     /* how many turns each mean is of */
	double dimension;            /* box-counting, x-y projection, boxes 1/4 to 1/256 of the height */
	double length_ratio;         /* main channel's length over its drop */
	int ground_branches;         /* branches whose tip is on the ground */
	int crawling;                /* branch segments on the ground after one on the ground */
} Shape;

void stats_shape(const Bolt *b, const Spec *s, Shape *out);
void stats_write(FILE *f, const Bolt *b, const Spec *s, int json);
/* zap stats --seeds A-B [--spread R]: how often the ground and each
 * conductor is struck over those seeds, each seed's seed_point moved
 * uniformly over a disc of radius R about the spec's (across the
 * scene's up). Returns an exit code. */
int stats_strikes(FILE *f, Spec *s, double first, double last, double spread, int json);

#endif
