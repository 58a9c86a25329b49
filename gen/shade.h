/*
** Shading (paper section 4) as POV-Ray emissive media: densities whose line
** integrals are eq. (1) for the channel and eq. (3) for the glow, grouped
** into few containers so that no ray crosses more than POV-Ray can take.
*/
#ifndef ZAP_SHADE_H
#define ZAP_SHADE_H

#include <stdio.h>

#include "bolt.h"
#include "pixel.h"
#include "spec.h"

#define SHADE_TABLE 256      /* entries in a density map: POV-Ray's most */
#define SHADE_EPS 1e-4       /* profile value at a container's edge */
#define SHADE_SECTIONS 24    /* most sections along the main channel */
#define SHADE_SLABS 128      /* most slabs of a section's density: a power of 2 */
#define SHADE_CELL 8         /* most terms of a slab not cut into cells */
#define SHADE_CELL_WIDE 4    /* a cell's width, in the width asked of the slabs */
#define SHADE_PER_MAP 255    /* most entries of an average, besides its padding */
#define SHADE_STRAY 0.05     /* a container capsule's joints from its axis, of its radius */
#define SHADE_CHAIN 64       /* most links in one container capsule */
#define SHADE_BOUND 8        /* container capsules to a bounded group */
#define SHADE_ARRAY 2048     /* a section's most segments with names of their own */
#define SHADE_CLASS 1.002    /* ratio of one capsule class's half length to the next's */

#define SHADE_TOL 1e-4       /* a density map's most error between entries, of its peak */
#define SHADE_GRID 4096      /* a map's entries stand at multiples of 1/SHADE_GRID */

/* A profile as a density map: n entries, at u[0] = 0 < ... < u[n-1] = 1
 * (multiples of 1/SHADE_GRID), v[k] the profile there over its largest
 * value; linear between them to SHADE_TOL of it (the entries are few
 * where the profile is nearly straight, which shortens POV-Ray's linear
 * search of a map), 0 at u = 1. */
typedef struct {
	int n;
	double u[SHADE_TABLE], v[SHADE_TABLE];
} ShadeTable;

/* How far out, in half-widths, exp(-x^n) is SHADE_EPS. */
double shade_extent(double n);

/* The inverse Abel transform of exp(-x^n) (unit half-width): the radial
 * density whose line integrals through a straight segment give eq. (1),
 * over r = u * extent, divided by its largest value *peak. */
void shade_abel_table(double n, ShadeTable *t, double *extent, double *peak);

/* Channel groups: colour channels that share w and n share one density.
 * Returns the number of groups; group[c] is the group of channel c. */
int shade_groups(const Spec *s, int group[3]);

/* Section of every segment: main-channel segments by arc length, branch
 * segments with the main segment their level-1 ancestor leaves from;
 * sections are at least min_len long (where the main channel allows one)
 * and *seclen is a section's length. Returns the number of sections, every
 * one holding segments; -1 when out of memory. */
int shade_sections(const Bolt *b, double min_len, int *section, double *seclen);

/* The channel, glow and bolt objects for a bolt include, the channels
 * prefiltered to px (px->size 0: not); -1 when out of memory. */
int shade_write(FILE *f, const Bolt *b, const Spec *s, const char *prefix, const Pixel *px);

#endif
