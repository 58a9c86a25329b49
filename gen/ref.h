/*
** Reference renderer (zap render): the paper's own algorithm, eq. (1) plus
** eq. (2)-(3) summed over segments for each pixel's ray, through POV-Ray's
** camera, so its image lines up with POV-Ray's pixel for pixel.
*/
#ifndef ZAP_REF_H
#define ZAP_REF_H

#include <stdio.h>

#include "bolt.h"
#include "model.h"
#include "spec.h"

typedef struct {
	int orthographic;
	Vec location, look_at, right, up, sky;
	double angle;            /* degrees; 0: from the direction vector */
	int width, height;
	int mirrored;            /* right reversed: POV-Ray's handedness rule */
} Camera;

typedef struct {
	int channel, glow;       /* which terms to sum */
	Vec glow_colour;         /* g */
	int media;               /* the media's line integrals, not eq. (1)-(3) */
	double fog;              /* black fog's distance (POV-Ray's); 0: none */
} RefOptions;

void ref_camera_default(Camera *c, int width, int height);
/* The camera's direction, right and up as POV-Ray's look_at makes them. */
void ref_camera_vectors(const Camera *c, Vec *dir, Vec *right, Vec *up);
/* POV-Ray's look_at reverses right unless (up x direction) . right > 0,
 * with the direction before it (+z unless given): a camera given up z and
 * right x, as a z-up scene's often is, is mirrored. Sets c->mirrored. */
void ref_camera_handedness(Camera *c);
/* The image as width x height RGB floats, top row first; NULL on failure. */
float *ref_render(const Bolt *b, const Spec *s, const Camera *c, const RefOptions *o);
/* The glow of an implicit model, eq. (5)-(6) with the model's m. */
float *ref_render_model(const Model *m, const Camera *c);
void ref_write_pfm(FILE *f, const float *img, int width, int height);
void ref_write_pov_camera(FILE *f, const Camera *c);

#endif
