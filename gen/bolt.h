/*
** Particle system (paper section 3): the stepped leader grows from the seed
** segment toward ground zero and branches recursively; every segment carries
** the attributes of sections 4 and 6.
*/
#ifndef ZAP_BOLT_H
#define ZAP_BOLT_H

#include "spec.h"
#include "vec.h"

typedef struct {
	Vec a, b;          /* start and end */
	Vec w;             /* half-width per r, g, b */
	double life;       /* l */
	int level;         /* 0 main channel, 1 off it, ... */
	int pos;           /* 0 for a channel's seed segment */
	int parent;        /* predecessor, or the segment a branch leaves; -1 */
	int age;           /* leader step that created it */
	int channel;
	double bright;     /* intensity this frame (anim.h); 1 in a still */
} Segment;

/* A channel's segments are consecutive in the bolt. */
typedef struct {
	Vec dir;           /* seed direction every segment is rotated from */
	int first, count;
	int parent;        /* segment it leaves from, -1 for the main channel */
	double angle;      /* between dir and the parent segment, radians */
} Channel;

typedef struct {
	Segment *seg;
	int nseg, capseg;
	Channel *chan;
	int nchan, capchan;
	double expected_branches;  /* off the main channel, from p(t) */
	Vec strike;                /* where the whole main channel ends */
	int struck;                /* the conductor it ends on (its index among the
	                              spec's conductors), or -1 */
	Vec lo, hi;                /* bounding box of the segment ends */
} Bolt;

int bolt_grow(Bolt *b, const Spec *s);
void bolt_free(Bolt *b);
int bolt_split(Bolt *b, int n);
double bolt_branch_p(const Spec *s, double y);
void bolt_frame(Vec d, Vec *u, Vec *v);
void bolt_bounds(Bolt *b);
double bolt_gain(const Segment *g, const Spec *s);
/* glow_sum = channel: balls along each channel, at its ends and every
 * step of arc between (its length cut into equal steps at most W long),
 * each standing for the channel's life x brightness under its hat (the
 * triangle one step wide on each side): channel c's balls are first[c]
 * .. first[c] + count[c] - 1, ball k at arc arc[k], point at[k], of
 * mass[k] (in units of arc); arc0[i] is the arc from segment i's
 * channel's start to its start. */
typedef struct {
	double *arc0, *length;     /* per segment; per channel */
	int *first, *count;        /* per channel */
	double *arc, *mass;        /* per ball */
	Vec *at;
} GlowBalls;

int bolt_glow_balls(const Bolt *b, double W, GlowBalls *gb);
void bolt_balls_in(const GlowBalls *gb, int c, double s0, double s1, int *k0, int *k1);
void bolt_glow_balls_free(GlowBalls *gb);

#endif
