/*
** Terrain as ground: POV-Ray's height_field from the same PNG a scene
** gives it, placed by the same transform, so that the bolt ends on it
** (README, "Terrain as ground").
*/
#ifndef ZAP_TERRAIN_H
#define ZAP_TERRAIN_H

#include "vec.h"

typedef struct {
	int w, h;                /* pixels; the field has (w - 1) x (h - 1) cells */
	unsigned short *map;     /* map[z * w + x], POV-Ray's Map[z][x] */
	double lo, hi;           /* its lowest and highest point, in the scene */
	Affine to_local, to_scene;   /* (cells, map value, cells) to zap's space */
} Terrain;

/* Read PATH (a grey PNG of 8 or 16 bits, or a palette PNG) as POV-Ray
 * 3.7.0.10 reads it for height_field; 0, or -1 with *why set (a static
 * message). */
int terrain_load(Terrain *t, const char *path, const Affine *place, const char **why);
void terrain_free(Terrain *t);
/* The first point of segment a-b (the scene's space) at or below the
 * surface, where it crosses from above: *u its fraction of the way, 1
 * if found. */
int terrain_hit(const Terrain *t, Vec a, Vec b, double *u);
/* The surface's height under (x, z), y up: 1 if the terrain is there. */
int terrain_below(const Terrain *t, double x, double z, double *y);
#endif
