/*
** Lightning spec: the paper's Figure 4 LIGHTNING( ... ) language, its
** positional fields in the paper's order, then named fields for the rest.
*/
#ifndef ZAP_SPEC_H
#define ZAP_SPEC_H

#include "exit.h"
#include "lex.h"
#include "solid.h"
#include "terrain.h"
#include "vec.h"

enum { BRANCH_RANDOM, BRANCH_CONTROLLED };
enum { GLOW_SEGMENTS, GLOW_CHANNEL };
enum { STYLE_PAPER, STYLE_PHOTO };
/* the discharge's kind (README, "Kinds of discharge") */
enum { TYPE_CLOUD_TO_GROUND, TYPE_GROUND_TO_CLOUD, TYPE_CLOUD_TO_CLOUD, TYPE_CLOUD_TO_AIR, TYPE_INTRACLOUD, NTYPES };
extern const char *const spec_type_words[];   /* the type field's words, by TYPE_ */

typedef struct {
	double lo, hi;
} Range;

typedef struct {
	/* the paper's fields, Figure 4 order */
	Vec seed_point;
	double seed;
	double ground;
	Vec w, m, n;
	Vec glow_colour;
	double glow_width;
	double twist_mean, twist_sd;     /* radians */
	Range segment_length;
	Range branch_segments;           /* integers */
	Range branch_angle;              /* radians */
	Range branch_width;
	double branch_probability;
	/* named extensions */
	Vec target;                      /* ground zero; where the main channel ends */
	int type;                        /* TYPE_CLOUD_TO_GROUND, ... */
	double cloud_base, cloud_top;    /* intracloud: the cloud it stays in, heights */
	Vec up;                          /* the scene's up, unit; zap grows with y up */
	int branching;                   /* BRANCH_RANDOM or BRANCH_CONTROLLED */
	double branch_growth;
	double max_depth;
	double max_segments;
	double frames;
	double fps;
	double leader_frames;            /* the frame the leader reaches ground zero */
	double leader_brightness;
	int return_strokes;              /* STROKES_SINUSOID or STROKES_DISCRETE */
	double strokes;
	double stroke_interval;          /* seconds of real time */
	double slow_motion;
	double later_strokes;
	double lights;                   /* K line lights; 0: one per segment */
	double fade_distance;
	Vec light_colour;
	int style;                       /* STYLE_PAPER or STYLE_PHOTO: the defaults */
	double branch_fade;              /* the channel's brightness m l^branch_fade */
	int glow_sum;                    /* GLOW_SEGMENTS (eq. 2) or GLOW_CHANNEL */
	double landing;                  /* branches this near the ground reach it, none leaves */
	double twist_scales;             /* coarser scales the twist rule also acts at */
	double flat;                     /* 1: the bolt lies in the plane z = seed_point.z */
	int aim;                         /* target given: the main channel ends there, sheared */
	int home;                        /* target given among solids: it steers there */
	Solid solid[SOLID_MAX];          /* conductors and obstacles (solid.h) */
	int nsolid;
	double peak_current;             /* kA: the striking distance */
	double metres_per_unit;          /* the scene's scale; 0: not given */
	char terrain_file[LEX_STRING_MAX];  /* as written; "" for none */
	Affine terrain_transform;        /* the height_field's, in the scene */
	int has_terrain;                 /* terrain below read, in zap's space */
	Terrain terrain;
	const char *file;                /* for messages */
	int limit_line, limit_col;       /* max_segments, or LIGHTNING if not given */
	int target_line, target_col;     /* a given target, for messages */
} Spec;


/* Values from the command line (zap bolt --target X,Y,Z, ...), each as if
 * the spec gave it, in place of the spec's own. */
typedef struct {
	int has_target, has_seed_point, has_ground, has_up, has_type, has_cloud, has_scale;
	Vec target, seed_point, up;
	double ground, cloud_base, cloud_top, metres_per_unit;
	int type;
} SpecOverride;

int spec_parse(Spec *s, const char *file, const char *text);
int spec_parse_with(Spec *s, const char *file, const char *text, const SpecOverride *o);
int spec_load(Spec *s, const char *path, const SpecOverride *o);
/* What a parsed spec holds beyond itself (its terrain); growing a bolt
 * needs it, writing one does not. */
void spec_free(Spec *s);
void spec_fields_help(void);
Vec spec_channel_colour(const Spec *s);

#endif
