/* The scene's up: zap grows every bolt with y up, then turns it so that y
 * is the spec's up (README, "Your own scene"). */
#ifndef ZAP_UP_H
#define ZAP_UP_H

#include "bolt.h"
#include "spec.h"
#include "vec.h"

/* The turn's columns: where zap's x, y and z go. */
typedef struct {
	Vec x, y, z;
} Turn;

Turn up_turn(Vec up);
Vec up_apply(const Turn *t, Vec p);  /* zap's space to the scene's */
Vec up_undo(const Turn *t, Vec p);   /* the scene's to zap's */

/* The bolt, and the spec's seed point and target, into the scene's space;
 * nothing changes for up = y. */
void up_turn_bolt(Bolt *b, Spec *s);

#endif
