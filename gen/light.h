/*
** The bolt as a light source (paper section 5): line lights whose light is
** the segments' life l times their length, falling off as 1/d^2 through
** POV-Ray's fade_power 2.
*/
#ifndef ZAP_LIGHT_H
#define ZAP_LIGHT_H

#include <math.h>
#include <stdio.h>

#include "bolt.h"
#include "spec.h"

/* The illuminance, on a surface facing it at distance D, of a long straight
 * line light of intensity 1 per unit length under POV-Ray's attenuation
 * 2 / (1 + (d / D)^2), divided by D: 2 sqrt(2) ln(1 + sqrt(2)). */
#define LIGHT_LINE_GAIN (2 * sqrt(2.0) * log(1 + sqrt(2.0)))

/* One line light: the chord from the start of segment first to the end of
 * segment last (consecutive in one channel) with the light of every
 * segment it stands for, sum l_i |S_i|. */
typedef struct {
	int first, last;
	double power;
} Light;

/* At most k lights (k = 0: one per segment) that together carry all of
 * the bolt's light; a branch too faint for a light of its own adds its light
 * to the light its branch point belongs to. Returns the count, -1 when out
 * of memory; *out is malloc'ed. */
int light_runs(const Bolt *b, int k, Light **out);

/* P_Light_Color, P_Fade_Distance, P_Light_Spacing, P_Light_Count and the
 * macros P_Lights() and P_Light_Group(Object, Global). -1 when out of
 * memory. */
int light_write(FILE *f, const Bolt *b, const Spec *s, const char *prefix);

#endif
