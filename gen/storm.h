/*
** Storms (README, "Storms"): a STORM( ... ) file, in the spec's syntax,
** gives a duration, a box, a flash rate and the mix of kinds, or the
** flashes' times; each flash is a bolt of the storm's look spec placed in
** the box, and a frame's include holds every flash alive at it.
*/
#ifndef ZAP_STORM_H
#define ZAP_STORM_H

#include <stdio.h>

#include "lex.h"
#include "pixel.h"
#include "spec.h"

#define STORM_MAX_FLASHES 10000

typedef struct {
	double t;           /* its time, seconds */
	int start;          /* the storm's frame that is the flash's frame 1 */
	int frames;         /* its spec's frames */
	int type;
	double seed;
	Vec seed_point, target;
} Flash;

typedef struct {
	/* the fields */
	double seed, duration, fps, rate, lights;
	double metres_per_unit;     /* every flash's scale; 0: the look spec's */
	Vec box_min, box_max;       /* the ground is box_min.y, the cloud box_max.y */
	double weight[NTYPES];      /* of cloud_to_ground, ground_to_cloud, ... */
	char spec_file[LEX_STRING_MAX];
	double at[STORM_MAX_FLASHES];   /* listed flashes' times, seconds */
	int nat;
	/* what they give */
	int frames;
	Flash *flash;
	int nflash;
	char *look;                 /* the look spec's text, and its path */
	char look_path[4096 + LEX_STRING_MAX + 2];   /* the storm's folder, '/', spec */
	const char *file;
} Storm;

/* Whether text is a storm: STORM after blanks and comments. */
int storm_is(const char *text);
int storm_load(Storm *st, const char *path);
int storm_parse(Storm *st, const char *file, const char *text);
void storm_free(Storm *st);
/* Flash k's spec: the look spec with the flash's kind, points and seed. */
int storm_flash_spec(const Storm *st, int k, Spec *s);
/* Frame f's include under prefix P: each flash alive at f under
 * P_F<k>, then the storm's names, P_Flashes to P_Camera, and last P_Bolt
 * and P_Lights() (at most the storm's lights in all; README, "Storms"). */
int storm_write_frame(FILE *f, const Storm *st, int frame, const char *P, const Pixel *px);
int storm_timeline(FILE *f, const Storm *st);
void storm_list(FILE *f, const Storm *st);

#endif
