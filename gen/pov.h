/*
** POV-Ray writer: one include per bolt, its segment data as arrays and a
** skeleton object, every name under one prefix (../shared/STYLE.md).
*/
#ifndef ZAP_POV_H
#define ZAP_POV_H

#include <stdio.h>

#include "bolt.h"
#include "spec.h"

#define ZAP_VERSION "0.1.0"

int pov_prefix_ok(const char *prefix);
/* frame: 0 for a still, else the animation frame b shows (anim_frame). */
int pov_write_bolt(FILE *f, const Bolt *b, const Spec *s, const char *prefix, int frame);

#endif
