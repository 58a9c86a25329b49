/*
** Animation (paper section 6): the leader's progression toward ground zero,
** then the return strokes' flicker on the main channel and the branches'
** fading, as an intensity per segment and frame.
*/
#ifndef ZAP_ANIM_H
#define ZAP_ANIM_H

#include <stdio.h>

#include "bolt.h"
#include "spec.h"

enum { STROKES_SINUSOID, STROKES_DISCRETE };

/* The stroke period in whole frames: stroke_interval x slow_motion x fps,
 * rounded, at least 2. */
int anim_period(const Spec *s);

/* Intensity of the main channel and of the branches at frame f (1-based)
 * once the leader has reached ground zero at frame leader_frames; before
 * that, every reached segment has leader_brightness. */
double anim_main(const Spec *s, int f);
double anim_branch(const Spec *s, int f);

/* Whether segment i of b has been reached by frame f: its age, in frames,
 * is leader_frames (age + 1) / (A + 1), A the main channel's last age.
 * The return stroke stops the leader: from the contact on, a frame holds
 * what the contact's did, and a branch not reached by then never shows. */
int anim_reached(const Bolt *b, const Spec *s, int i, int f);

/* The bolt as frame f shows it: the reached segments of full, each with
 * its intensity in bright. -1 when out of memory. */
int anim_frame(const Bolt *full, const Spec *s, int f, Bolt *out);

/* zap timeline: one line per frame with the intensities, the reached
 * segments and the bolt's total light sum l |S| bright. */
int anim_timeline(FILE *f, const Bolt *b, const Spec *s);

#endif
