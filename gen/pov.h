/*
** POV-Ray writer: one include per bolt, its segment data as arrays and a
** skeleton object, every name under one prefix (../shared/STYLE.md).
*/
#ifndef ZAP_POV_H
#define ZAP_POV_H

#include <stdio.h>

#include "bolt.h"
#include "pixel.h"
#include "spec.h"

#define ZAP_VERSION "0.1.0"

int pov_prefix_ok(const char *prefix);
/* Text from outside zap (a file name) at f, as every output shows it:
 * printable ASCII as is, a backslash doubled, any other byte as \xNN, so
 * it can end no comment ('\n' and '\r' end POV-Ray's) and no string. In
 * a string literal (in_string), quotes and backslashes are escaped too,
 * and a long name is cut to "..." and its last 100 characters. */
void pov_write_text(FILE *f, const char *text, int in_string);
/* frame: 0 for a still, else the animation frame b shows (anim_frame);
 * px: the camera whose pixels its channels are prefiltered to (px->on
 * 0: none). */
int pov_write_bolt(FILE *f, const Bolt *b, const Spec *s, const char *prefix, int frame, const Pixel *px);

#endif
