/*
** A model's glow drawn for the camera at Zap_Glow_Camera: each positive
** primitive has a shell about its reach whose pigment computes eq. (5)-(6)
** for the camera's ray through the point shaded, lit only where that
** primitive has the ray's largest v; the surface adds what the crossings
** before it did not.
*/
#ifndef ZAP_GLOW_H
#define ZAP_GLOW_H

#include <stdio.h>

#include "model.h"

/* The max_trace_level the shells need: two crossings each, plus 10, at
 * most 256; 10 when no primitive is positive (there is no glow). */
int glow_trace_level(const Model *m);

/* The SDL of P_Glow and P_Surface_Glow (and the functions they use);
 * a model without a positive primitive has no glow. */
void glow_write_camera(FILE *f, const Model *m, const char *P);

#endif
