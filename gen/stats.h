/*
** Bolt statistics (zap stats): counts per branch level and the angles and
** heights that section 3 specifies, as text or JSON.
*/
#ifndef ZAP_STATS_H
#define ZAP_STATS_H

#include <stdio.h>

#include "bolt.h"
#include "spec.h"

void stats_write(FILE *f, const Bolt *b, const Spec *s, int json);

#endif
