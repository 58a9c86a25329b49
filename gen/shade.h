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
#include "profile.h"
#include "spec.h"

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
