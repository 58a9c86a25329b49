/* Lightning spec parser; see spec.h and the README's field table. */
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "lex.h"
#include "msg.h"
#include "spec.h"
#include "up.h"

#define MAX_SPEC_BYTES (16 << 20)

static const char *const branching_words[] = {"random", "controlled", NULL};
static const char *const stroke_words[] = {"sinusoid", "strokes", NULL};
static const char *const glow_words[] = {"segments", "channel", NULL};
static const char *const style_words[] = {"paper", "photo", NULL};
const char *const spec_type_words[] = {"cloud_to_ground", "ground_to_cloud", "cloud_to_cloud", "cloud_to_air", "intracloud",
                                      NULL};

#define F(name, type, member, lo, hi, open, what) \
	{name, type, offsetof(Spec, member), lo, hi, open, what, NULL}
#define FW(name, member, words, what) \
	{name, T_WORD, offsetof(Spec, member), 0, 0, 0, what, words}

static const Field fields[] = {
	/* the paper's Figure 4, in order */
	F("seed_point", T_POINT, seed_point, -INF, INF, 0, "where the leader starts"),
	F("seed", T_INT, seed, 0, 9007199254740991.0, 0, "random number generator seed"),
	F("ground", T_REAL, ground, -INF, INF, 0, "ground elevation (y)"),
	F("w", T_VECTOR, w, 0, INF, LO_OPEN, "channel half-width per r, g, b"),
	F("m", T_VECTOR, m, 0, INF, 0, "channel peak brightness per r, g, b"),
	F("n", T_VECTOR, n, 1, INF, 0, "channel contrast exponent per r, g, b"),
	F("glow_colour", T_COLOUR, glow_colour, 0, INF, 0, "glow peak g per r, g, b"),
	F("glow_width", T_REAL, glow_width, 0, INF, LO_OPEN, "glow half-width W"),
	F("twist", T_NORMAL, twist_mean, 0, PI / 2, HI_OPEN, "turn angle alpha, radians"),
	F("segment_length", T_UNIFORM, segment_length, 0, INF, LO_OPEN, "segment length"),
	F("branch_segments", T_DISC, branch_segments, 1, 100000, 0, "segments per branch"),
	F("branch_angle", T_UNIFORM, branch_angle, 0, PI, 0, "branch angle to parent, radians"),
	F("branch_width", T_UNIFORM, branch_width, 0, 1, LO_OPEN, "branch width factor c"),
	F("branch_probability", T_REAL, branch_probability, 0, 1, 0, "branch probability p0"),
	/* named extensions */
	F("target", T_POINT, target, -INF, INF, 0, "ground zero (default: below seed_point)"),
	FW("type", type, spec_type_words, "cloud_to_ground | ground_to_cloud | cloud_to_cloud | cloud_to_air | intracloud"),
	F("cloud_base", T_REAL, cloud_base, -INF, INF, 0, "intracloud: the cloud's bottom (default: a tenth of the way below)"),
	F("cloud_top", T_REAL, cloud_top, -INF, INF, 0, "intracloud: the cloud's top (default: a tenth of the way above)"),
	FW("branching", branching, branching_words, "random | controlled"),
	F("branch_growth", T_REAL, branch_growth, 0, 100, 0, "p = p0 (1 + growth t)"),
	F("max_depth", T_INT, max_depth, 0, 16, 0, "deepest branch level"),
	F("max_segments", T_INT, max_segments, 1, 10000000, 0, "limit on segments"),
	F("frames", T_INT, frames, 1, 100000, 0, "animation frames"),
	F("fps", T_REAL, fps, 0, 1000, LO_OPEN, "frames per second"),
	F("leader_frames", T_INT, leader_frames, 1, 100000, 0, "frame the leader reaches ground zero"),
	F("leader_brightness", T_REAL, leader_brightness, 0, 1, LO_OPEN, "intensity of the leader's channel"),
	FW("return_strokes", return_strokes, stroke_words, "sinusoid | strokes"),
	F("strokes", T_INT, strokes, 1, 100, 0, "return strokes (peaks of the flicker)"),
	F("stroke_interval", T_REAL, stroke_interval, 0, 10, LO_OPEN, "seconds between strokes"),
	F("slow_motion", T_REAL, slow_motion, 0, 1000, LO_OPEN, "how much slower than life"),
	F("later_strokes", T_REAL, later_strokes, 0, 1, LO_OPEN, "later strokes' peak, first = 1"),
	F("lights", T_INT, lights, 0, 10000, 0, "line lights K; 0: one per segment"),
	F("fade_distance", T_REAL, fade_distance, 0, INF, LO_OPEN, "light falloff distance (default 4 glow_width)"),
	F("light_colour", T_COLOUR, light_colour, 0, INF, 0, "light at fade_distance (default: the channel's)"),
	FW("style", style, style_words, "paper | photo (default photo unless all 14 above are given)"),
	F("branch_fade", T_REAL, branch_fade, 0, 4, 0, "channel brightness m l^fade; 0: the paper's m"),
	FW("glow_sum", glow_sum, glow_words, "segments (eq. 2) | channel: joints once"),
	F("landing", T_REAL, landing, 0, INF, 0, "branches this near the ground land; 0: the paper's"),
	F("twist_scales", T_INT, twist_scales, 0, 12, 0, "coarser scales (x4 each) twisted too; 0: the paper's"),
	F("flat", T_INT, flat, 0, 1, 0, "1: grow in the plane z = seed_point.z"),
	F("up", T_VECTOR, up, -INF, INF, 0, "the scene's up; ground and heights along it"),
	F("terrain", T_STRING, terrain_file, 0, 0, 0, "a height_field's PNG, beside the spec: the ground"),
	F("terrain_transform", T_TRANSFORM, terrain_transform, 0, 0, 0, "the height_field's scale, rotate, translate"),
	F("conductor", T_SHAPE, solid, 0, 0, 0, "can be struck (README, \"Strike points\"); repeated"),
	F("obstacle", T_SHAPE, solid, 0, 0, 0, "every channel goes round it; repeated"),
	F("peak_current", T_REAL, peak_current, 1, 500, 0, "kA, for the striking distance 10 I^0.65 m"),
	F("metres_per_unit", T_REAL, metres_per_unit, 0, INF, LO_OPEN, "the scene's scale: striking distances, thunder"),
};
#define NFIELDS (int)(sizeof fields / sizeof fields[0])
#define NPAPER 14
#define F_TARGET 14

/* NAME as written, or with "color" for its "colour", as COLOR{} is
 * accepted for COLOUR{}. */
static void
spelled(char *out, size_t size, const char *name, int american)
{
	const char *u = american ? strstr(name, "colour") : NULL;

	if (u)
		snprintf(out, size, "%.*scolor%s", (int)(u - name), name, u + 6);
	else
		snprintf(out, size, "%s", name);
}

static const Field *
field_named(const Token *t)
{
	char alt[64];
	int i, a;

	for (i = 0; i < NFIELDS; i++)
		for (a = 0; a < 2; a++) {
			spelled(alt, sizeof alt, fields[i].name, a);
			if (lex_is_word(t, alt))
				return &fields[i];
		}
	return NULL;
}

/* Edit distance (insertions, deletions, substitutions, and swaps of two
 * neighbours) between the token and NAME, at most 64 letters each. */
static int
distance(const Token *t, const char *name)
{
	int n = (int)strlen(name), m = t->len, d[3][65], i, j;

	if (m > 64 || n > 64)
		return 99;
	for (j = 0; j <= n; j++)
		d[0][j] = j;
	for (i = 1; i <= m; i++) {
		int *r = d[i % 3], *p = d[(i - 1) % 3], *q = d[(i + 1) % 3];
		r[0] = i;
		for (j = 1; j <= n; j++) {
			int c = t->p[i - 1] != name[j - 1], v = p[j - 1] + c;
			v = p[j] + 1 < v ? p[j] + 1 : v;
			v = r[j - 1] + 1 < v ? r[j - 1] + 1 : v;
			if (i > 1 && j > 1 && t->p[i - 1] == name[j - 2] && t->p[i - 2] == name[j - 1] && q[j - 2] + 1 < v)
				v = q[j - 2] + 1;
			r[j] = v;
		}
	}
	return d[m % 3][n];
}

/* "; did you mean NAME?" for the field nearest a misspelled name (within
 * a quarter of its length in edits, at least one), else "". */
static const char *
suggestion(const Token *t)
{
	static char buf[96];
	int i, best = 99, k = -1, most = t->len / 4 > 1 ? t->len / 4 : 1;

	for (i = 0; i < NFIELDS; i++) {
		int d = distance(t, fields[i].name);
		if (d < best)
			best = d, k = i;
	}
	if (k < 0 || best > most)
		return "";
	snprintf(buf, sizeof buf, "; did you mean %s?", fields[k].name);
	return buf;
}

/* NAME '=' starts a named field; the lexer is copied to look ahead. */
static int
is_named(const Lexer *lx, const Field **f)
{
	Lexer ahead = *lx;

	if (lx->tok.kind != TK_IDENT || (*f = field_named(&lx->tok)) == NULL)
		return 0;
	lex_next(&ahead);
	return lex_is_punct(&ahead.tok, '=');
}

static int
is_unknown_name(const Lexer *lx)
{
	Lexer ahead = *lx;

	if (lx->tok.kind != TK_IDENT || field_named(&lx->tok))
		return 0;
	lex_next(&ahead);
	return lex_is_punct(&ahead.tok, '=');
}

/* A field's name, or one near it, not followed by '=' (nor by '{', as a
 * constructor is): a name that lost its '='. */
static int
is_bare_name(const Lexer *lx)
{
	Lexer ahead = *lx;

	if (lx->tok.kind != TK_IDENT || (!field_named(&lx->tok) && !*suggestion(&lx->tok)))
		return 0;
	lex_next(&ahead);
	return !lex_is_punct(&ahead.tok, '{') && !lex_is_punct(&ahead.tok, '=');
}

/* Figure 4's values, so that a spec needs only what it changes. */
static void
defaults(Spec *s)
{
	memset(s, 0, sizeof *s);
	s->terrain_transform = (Affine){{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0, 0, 0}};
	s->seed_point = vec(830.0, 1150.0, 3800.0);
	s->seed = 2;
	s->ground = 1055.0;
	s->w = vec(0.4, 0.4, 0.64);
	s->m = vec(0.7, 1.0, 0.7);
	s->n = vec(10.0, 10.0, 4.0);
	s->glow_colour = vec(0.1, 0.05, 0.07);
	s->glow_width = 3.84;
	s->twist_mean = 0.179;
	s->twist_sd = 0.1;
	s->segment_length = (Range){0.1, 0.25};
	s->branch_segments = (Range){10, 20};
	s->branch_angle = (Range){0.18, 0.75};
	s->branch_width = (Range){0.45, 0.6};
	s->branch_probability = 0.025;
	s->branching = BRANCH_RANDOM;
	s->branch_growth = 1;
	s->max_depth = 4;
	s->max_segments = 1000000;
	s->frames = 30;
	s->fps = 30;
	s->leader_frames = 8;
	s->leader_brightness = 0.5;
	s->strokes = 4;
	s->stroke_interval = 0.06;
	s->slow_motion = 2;
	s->later_strokes = 0.5;
	s->lights = 16;
	s->light_colour = vec(-1, -1, -1);   /* unset: the channel's colour */
	s->up = vec(0, 1, 0);
	s->peak_current = 30;   /* a first negative stroke's median (Berger et al. 1975) */
}

/* The colour of the channel's light: eq. (1) integrated across the channel,
 * m w 2 Gamma(1 + 1/n) per r, g, b, scaled so that its largest part is 4,
 * a flash that lights the ground of scenes/strike.pov well. */
Vec
spec_channel_colour(const Spec *s)
{
	Vec c = vec(s->m.x * s->w.x * tgamma(1 + 1 / s->n.x), s->m.y * s->w.y * tgamma(1 + 1 / s->n.y),
	            s->m.z * s->w.z * tgamma(1 + 1 / s->n.z));
	double top = fmax(c.x, fmax(c.y, c.z));

	return top > 0 ? vec_scale(c, 4 / top) : vec(4, 4, 4);
}

static int
field_index(size_t off)
{
	int i = 0;

	while (fields[i].off != off)
		i++;
	return i;
}

#define UNSET(member) (!line[field_index(offsetof(Spec, member))])

/* style = photo: every field a spec leaves out sized to its drop D, so
 * that a bolt looks the same at any scale, with the extensions on: the
 * twist at every scale up to the main channel's, the glow of the channel
 * rather than of each segment, branches that dim, thin and land. The
 * values were chosen by eye against photographs and by zap stats'
 * measures (README, The look). */
static void
photo_defaults(Spec *s, const int *line)
{
	double D = s->type == TYPE_CLOUD_TO_GROUND ? s->seed_point.y - s->target.y
	                                           : vec_len(vec_sub(s->target, s->seed_point));
	double len, keep, need;

	if (UNSET(w))
		s->w = vec_scale(vec(1, 1, 1.6), D / 800);
	if (UNSET(m))
		s->m = vec(0.9, 0.92, 1.0);
	if (UNSET(n))
		s->n = vec(8, 8, 3);
	if (UNSET(glow_colour))
		s->glow_colour = vec(0.05, 0.045, 0.1);
	if (UNSET(glow_width))
		s->glow_width = D / 40;
	if (UNSET(twist_mean))
		s->twist_mean = 0.15, s->twist_sd = 0.08;
	if (UNSET(segment_length))
		s->segment_length = (Range){D / 200, D / 80};
	if (UNSET(branch_segments))
		s->branch_segments = (Range){17, 47};
	if (UNSET(branch_angle))
		s->branch_angle = (Range){0.3, 0.9};
	if (UNSET(branch_width))
		s->branch_width = (Range){0.35, 0.55};
	if (UNSET(branch_probability))
		s->branch_probability = 0.038;
	if (UNSET(max_depth))
		s->max_depth = 3;
	/* upward lightning fans out as it nears the cloud */
	if (UNSET(branch_growth) && s->type == TYPE_GROUND_TO_CLOUD)
		s->branch_growth = 3;
	if (UNSET(glow_sum))
		s->glow_sum = GLOW_CHANNEL;
	if (UNSET(branch_fade))
		s->branch_fade = 0.5;
	len = (s->segment_length.lo + s->segment_length.hi) / 2;
	if (UNSET(landing))
		s->landing = s->type == TYPE_CLOUD_TO_GROUND ? len : 0;   /* nothing lands in the air */
	/* scales up to the main channel's segment count, 4 to a scale */
	keep = cos(s->twist_mean) * exp(-s->twist_sd * s->twist_sd / 2);
	need = vec_len(vec_sub(s->target, s->seed_point)) / (len * keep * keep);
	if (UNSET(twist_scales))
		s->twist_scales = need >= 4 ? fmin(floor(log(need) / log(4)), 12) : 0;
}

/* Before anything grows: the main channel must reach ground zero within
 * max_segments. Each step of mean length L advances along the line to the
 * target by L E[cos a1] E[cos a2] (one factor when flat), and E[cos a] =
 * cos(mean) e^(-sd^2/2) for a normal a. An estimate over twice the limit
 * is an error, named at the field most likely to blame; one that grows past
 * the limit anyway stops in bolt_grow. */
static int
check_main_length(Lexer *lx, Spec *s, const int *line, const int *col)
{
	static const size_t blame[] = {offsetof(Spec, segment_length), offsetof(Spec, twist_mean),
	                               offsetof(Spec, max_segments), offsetof(Spec, target),
	                               offsetof(Spec, seed_point), offsetof(Spec, ground)};
	double len = (s->segment_length.lo + s->segment_length.hi) / 2;
	double keep = cos(s->twist_mean) * exp(-s->twist_sd * s->twist_sd / 2);
	double dist = vec_len(vec_sub(s->target, s->seed_point)), need;
	int i, at = -1;

	keep = s->flat ? keep : keep * keep;
	keep = pow(keep, 1 + s->twist_scales);   /* every scale turns the path */
	need = dist / (len * keep);
	if (need <= 2 * s->max_segments)
		return 0;
	for (i = 0; i < (int)(sizeof blame / sizeof blame[0]) && at < 0; i++)
		if (line[field_index(blame[i])])
			at = field_index(blame[i]);
	lex_error(lx, at < 0 ? s->limit_line : line[at], at < 0 ? s->limit_col : col[at],
	         "expected a main channel within max_segments = %.0f, found about %.3g segments needed "
	         "for the %g to ground zero (segment_length %g on average, twist keeping %.3g of each): "
	         "raise segment_length or max_segments, or lower twist",
	         s->max_segments, need, dist, len, keep);
	return -1;
}

/* The terrain, read and placed in zap's space (y up), a file name relative
 * to the spec's folder; ground zero on it, a given target's height its. */
static int
load_terrain(Lexer *lx, Spec *s, const int *line, const int *col, int target_given)
{
	int tf = field_index(offsetof(Spec, terrain_file)), sp = 0;
	const char *why;
	char path[2 * LEX_STRING_MAX];
	Turn t = up_turn(s->up);
	Affine undo = {{t.x.x, t.y.x, t.z.x}, {t.x.y, t.y.y, t.z.y}, {t.x.z, t.y.z, t.z.z}, {0, 0, 0}};
	Affine place = affine_then(&s->terrain_transform, &undo);
	double y;

	path_beside(path, sizeof path, s->file, s->terrain_file);
	if (terrain_load(&s->terrain, path, &place, &why) < 0) {
		lex_error(lx, line[tf], col[tf], "expected terrain a grey or palette PNG, found '%s', which %s",
		         path, why);
		return -1;
	}
	s->has_terrain = 1;
	if (terrain_below(&s->terrain, s->seed_point.x, s->seed_point.z, &y) && !(s->seed_point.y > y)) {
		lex_error(lx, line[sp], col[sp], "expected seed_point above the terrain (%g there), found %g",
		         y, s->seed_point.y);
		return -1;
	}
	if (!terrain_below(&s->terrain, s->target.x, s->target.z, &y)) {
		if (target_given) {
			lex_error(lx, line[F_TARGET], col[F_TARGET],
			         "expected target over the terrain, found it beyond the terrain's edge");
			return -1;
		}
		return 0;
	}
	s->target.y = target_given ? y : fmax(y, s->ground);
	return 0;
}

static int finish_spec(Lexer *lx, Spec *s, const int *line, const int *col);

/* An intracloud flash's cloud, the heights it stays between: by default a
 * tenth of the way below the lower of its ends and above the higher, the
 * bottom never below halfway down to the ground. No other kind has one. */
static int
check_cloud(Lexer *lx, Spec *s, const int *line, const int *col)
{
	int cb = field_index(offsetof(Spec, cloud_base)), ct = field_index(offsetof(Spec, cloud_top)), sp = 0;
	double L = vec_len(vec_sub(s->target, s->seed_point));
	double lo = fmin(s->seed_point.y, s->target.y), hi = fmax(s->seed_point.y, s->target.y);

	if (s->type != TYPE_INTRACLOUD) {
		if (line[cb] || line[ct]) {
			int at = line[cb] ? cb : ct;
			lex_error(lx, line[at], col[at], "expected %s only with type = intracloud, found type = %s",
			         fields[at].name, spec_type_words[s->type]);
			return -1;
		}
		return 0;
	}
	if (!line[cb])
		s->cloud_base = fmax(lo - 0.1 * L, (s->ground + lo) / 2);
	if (!line[ct])
		s->cloud_top = hi + 0.1 * L;
	if (!(s->cloud_base > s->ground)) {
		lex_error(lx, line[cb], col[cb], "expected cloud_base above the ground (%g), found %g", s->ground,
		         s->cloud_base);
		return -1;
	}
	if (!(s->cloud_base <= lo && s->cloud_top >= hi)) {
		int at = line[cb] && s->cloud_base > lo ? cb : line[ct] ? ct : sp;
		lex_error(lx, line[at], col[at], "expected seed_point and target inside the cloud (%g to %g high), "
		         "found them %g to %g high", s->cloud_base, s->cloud_top, lo, hi);
		return -1;
	}
	return 0;
}

/* The points of a discharge that is not cloud-to-ground (zap's space, y
 * up): their defaults (an upward bolt rises the default bolt's drop of 95;
 * the others reach as far as their seed is high) and where each kind may
 * end. */
static int
check_kind(Lexer *lx, Spec *s, const int *line, const int *col, int target_given)
{
	int sp = 0, tg = F_TARGET, ty = field_index(offsetof(Spec, type));
	int seed_given = line[sp] != 0, up = line[field_index(offsetof(Spec, up))];
	const char *h = up ? "height along up" : "y", *kind = spec_type_words[s->type];
	double rise = 95, above = s->seed_point.y - s->ground;

	if (line[field_index(offsetof(Spec, terrain_file))]) {
		int tf = field_index(offsetof(Spec, terrain_file));
		lex_error(lx, line[tf], col[tf], "expected a terrain only with type = cloud_to_ground, found type = %s",
		         kind);
		return -1;
	}
	if (s->type == TYPE_GROUND_TO_CLOUD) {
		/* upward: from the top of a tall object into the cloud */
		if (!seed_given)
			s->seed_point = target_given ? vec(s->target.x, s->ground, s->target.z)
			                             : vec(s->seed_point.x, s->ground, s->seed_point.z);
		if (!target_given)
			s->target = vec_add(s->seed_point, vec(0, rise, 0));
		if (!(s->seed_point.y >= s->ground)) {
			lex_error(lx, line[sp], col[sp],
			         "expected seed_point on or above the ground (%s >= %g), found %s = %g", h, s->ground, h,
			         s->seed_point.y);
			return -1;
		}
		if (!(s->target.y > s->seed_point.y)) {
			lex_error(lx, line[tg] ? line[tg] : line[ty], line[tg] ? col[tg] : col[ty],
			         "expected target above seed_point for type = ground_to_cloud (%s > %g), found %s = %g", h,
			         s->seed_point.y, h, s->target.y);
			return -1;
		}
	} else {
		/* in the air: sideways between clouds or within one, or down
		 * into clear air */
		if (!(above > 0)) {
			lex_error(lx, line[sp], col[sp], "expected seed_point above the ground (%s > %g), found %s = %g", h,
			         s->ground, h, s->seed_point.y);
			return -1;
		}
		if (!target_given)
			s->target = vec_add(s->seed_point, s->type == TYPE_CLOUD_TO_AIR ? vec(0.4 * above, -0.5 * above, 0)
			                                                              : vec(above, 0, 0));
		if (!(s->target.y > s->ground)) {
			lex_error(lx, line[tg], col[tg], "expected target in the air for type = %s (%s > %g), found %s = %g",
			         kind, h, s->ground, h, s->target.y);
			return -1;
		}
		if (!(vec_len(vec_sub(s->target, s->seed_point)) > 0)) {
			lex_error(lx, line[tg], col[tg], "expected target apart from seed_point, found them the same point");
			return -1;
		}
	}
	s->aim = 1;
	if (s->flat && s->target.z != s->seed_point.z) {
		lex_error(lx, line[tg], col[tg], "expected target in the plane of a flat bolt (z = %g), found z = %g",
		         s->seed_point.z, s->target.z);
		return -1;
	}
	if (check_cloud(lx, s, line, col) < 0)
		return -1;
	return finish_spec(lx, s, line, col);
}

/* Conductors and obstacles (solid.h): a cloud-to-ground leader, finding
 * its own way (the scene's scale given) or steering to a target outside
 * them or on one's surface; the seed point outside them. */
static int
check_solids(Lexer *lx, Spec *s, const int *line, int target_given)
{
	int mpu = field_index(offsetof(Spec, metres_per_unit)), i, any = -1;

	for (i = s->nsolid - 1; i >= 0; i--)
		any = s->solid[i].conductor ? i : any;
	if (s->type != TYPE_CLOUD_TO_GROUND) {
		lex_error(lx, s->solid[0].line, s->solid[0].col,
		         "expected conductors and obstacles with a cloud_to_ground bolt, found %s", spec_type_words[s->type]);
		return -1;
	}
	if (any >= 0 && !line[mpu] && !target_given) {
		lex_error(lx, s->solid[any].line, s->solid[any].col,
		         "expected metres_per_unit with a conductor (the striking distance is 10 I^0.65 metres), found none");
		return -1;
	}
	for (i = 0; i < s->nsolid; i++)
		if (solid_dist(&s->solid[i], s->seed_point) <= 0) {
			lex_error(lx, s->solid[i].line, s->solid[i].col, "expected seed_point outside every %s, found it "
			         "inside this one", s->solid[i].conductor ? "conductor" : "obstacle");
			return -1;
		}
	return 0;
}

/* A target among solids, where it stands once a terrain has placed it:
 * outside every obstacle, and outside every conductor or on its surface
 * (the conductor it strikes). */
static int
check_target(Lexer *lx, const Spec *s)
{
	int i;

	for (i = 0; i < s->nsolid; i++) {
		const Solid *o = &s->solid[i];
		double d = solid_dist(o, s->target), on = SOLID_ON * solid_size(o);
		if (o->conductor ? d < -on : d <= on) {
			lex_error(lx, o->line, o->col, "expected target outside every obstacle, and outside every conductor or on "
			         "its surface, found it %s this %s", d < -on ? "inside" : "on", o->conductor ? "conductor" : "obstacle");
			return -1;
		}
	}
	return 0;
}

/* Relations between fields, checked once all are known. */
static int
check_spec(Lexer *lx, Spec *s, const int *line, const int *col, int target_given)
{
	int sp = 0, tg = F_TARGET, lf = field_index(offsetof(Spec, leader_frames));
	int ms = field_index(offsetof(Spec, max_segments)), up = field_index(offsetof(Spec, up));
	int tx = field_index(offsetof(Spec, terrain_transform));
	const char *h = line[up] ? "height along up" : "y";   /* zap's y is the height */
	int i, k;

	if (line[ms]) {
		s->limit_line = line[ms];
		s->limit_col = col[ms];
	}
	if (!line[lf] && s->leader_frames > s->frames)
		s->leader_frames = s->frames;
	if (s->leader_frames > s->frames) {
		lex_error(lx, line[lf], col[lf], "expected leader_frames at most frames (%.0f), found %.0f",
		         s->frames, s->leader_frames);
		return -1;
	}

	/* the points into zap's space, y up (up.h) */
	if (line[up]) {
		Turn t;

		if (!(vec_len(s->up) > 0)) {
			lex_error(lx, line[up], col[up], "expected up of a length above 0, found VECTOR{0, 0, 0}");
			return -1;
		}
		s->up = vec_unit(s->up);
		t = up_turn(s->up);
		s->seed_point = up_undo(&t, s->seed_point);
		if (target_given)
			s->target = up_undo(&t, s->target);
		for (i = 0; i < s->nsolid; i++) {
			Solid *sh = &s->solid[i];
			/* a box or a model keeps to the scene's axes; a mast
			 * stands along up */
			sh->c = up_undo(&t, sh->c);
			for (k = 0; k < 3 && sh->kind != SOLID_MAST; k++)
				sh->ax[k] = up_undo(&t, sh->ax[k]);
		}
	}
	if (s->nsolid > 0 && check_solids(lx, s, line, target_given) < 0)
		return -1;
	if (s->type != TYPE_CLOUD_TO_GROUND)
		return check_kind(lx, s, line, col, target_given);
	if (check_cloud(lx, s, line, col) < 0)
		return -1;
	if (!target_given)
		s->target = vec(s->seed_point.x, s->ground, s->seed_point.z);
	s->aim = target_given && s->nsolid == 0;
	s->home = target_given && s->nsolid > 0;
	s->target_line = line[F_TARGET], s->target_col = col[F_TARGET];
	if (line[tx] && !line[field_index(offsetof(Spec, terrain_file))]) {
		lex_error(lx, line[tx], col[tx], "expected terrain_transform with a terrain, found it alone");
		return -1;
	}
	if (line[field_index(offsetof(Spec, terrain_file))] && load_terrain(lx, s, line, col, target_given) < 0)
		return -1;
	if (s->home && check_target(lx, s) < 0)
		return -1;
	if (!(s->seed_point.y > s->ground)) {
		lex_error(lx, line[sp], col[sp], "expected seed_point above the ground (%s > %g), found %s = %g",
		         h, s->ground, h, s->seed_point.y);
		return -1;
	}
	if (s->flat && s->target.z != s->seed_point.z) {
		lex_error(lx, line[tg], col[tg], "expected target in the plane of a flat bolt (z = %g), found z = %g",
		         s->seed_point.z, s->target.z);
		return -1;
	}
	if (target_given && !(s->target.y >= s->ground && s->target.y < s->seed_point.y)) {
		lex_error(lx, line[tg], col[tg],
		         "expected target between the ground and seed_point (%g <= %s < %g), found %s = %g",
		         s->ground, h, s->seed_point.y, h, s->target.y);
		return -1;
	}
	return finish_spec(lx, s, line, col);
}

/* The defaults that depend on the points, once they are known. */
static int
finish_spec(Lexer *lx, Spec *s, const int *line, const int *col)
{
	/* the paper's form, all fourteen values, is the paper's model */
	if (!line[field_index(offsetof(Spec, style))]) {
		int i, all = 1;
		for (i = 0; i < NPAPER; i++)
			all &= line[i] != 0;
		s->style = all ? STYLE_PAPER : STYLE_PHOTO;
	}
	if (s->style == STYLE_PHOTO)
		photo_defaults(s, line);
	if (s->fade_distance == 0)
		s->fade_distance = 4 * s->glow_width;
	if (s->light_colour.x < 0)
		s->light_colour = spec_channel_colour(s);
	return check_main_length(lx, s, line, col);
}

/* spec := 'LIGHTNING' '(' [item (',' item)* [',']] ')' EOF
 * item := value | NAME '=' value; positional items come first, in the
 * paper's order. */
int
spec_parse(Spec *s, const char *file, const char *text)
{
	return spec_parse_with(s, file, text, NULL);
}

/* o's values in place of the spec's, each marked given at line -1, which
 * messages show as the file without a position */
static void
override(Spec *s, const SpecOverride *o, int *line)
{
	if (o->has_target)
		s->target = o->target, line[F_TARGET] = -1;
	if (o->has_seed_point)
		s->seed_point = o->seed_point, line[field_index(offsetof(Spec, seed_point))] = -1;
	if (o->has_ground)
		s->ground = o->ground, line[field_index(offsetof(Spec, ground))] = -1;
	if (o->has_up)
		s->up = o->up, line[field_index(offsetof(Spec, up))] = -1;
	if (o->has_type)
		s->type = o->type, line[field_index(offsetof(Spec, type))] = -1;
	if (o->has_cloud) {
		s->cloud_base = o->cloud_base, line[field_index(offsetof(Spec, cloud_base))] = -1;
		s->cloud_top = o->cloud_top, line[field_index(offsetof(Spec, cloud_top))] = -1;
	}
	if (o->has_scale)
		s->metres_per_unit = o->metres_per_unit, line[field_index(offsetof(Spec, metres_per_unit))] = -1;
}

int
spec_parse_with(Spec *s, const char *file, const char *text, const SpecOverride *o)
{
	Lexer lx = {file, text, 1, 1, {0}};
	int line[NFIELDS] = {0}, col[NFIELDS] = {0};
	int npos = 0, named = 0, i, k;
	Value v;

	defaults(s);
	s->file = file;
	lex_next(&lx);
	if (!lex_is_word(&lx.tok, "LIGHTNING")) {
		lex_error(&lx, lx.tok.line, lx.tok.col, "expected LIGHTNING(, found %s", lex_found(&lx.tok));
		return ZAP_EINPUT;
	}
	s->limit_line = lx.tok.line;
	s->limit_col = lx.tok.col;
	lex_next(&lx);
	if (lex_expect_punct(&lx, '(', "'(' after LIGHTNING") < 0)
		return ZAP_EINPUT;
	while (!lex_is_punct(&lx.tok, ')')) {
		const Field *f;
		Token at = lx.tok;

		if (is_named(&lx, &f)) {
			lex_next(&lx);
			lex_next(&lx);
			named = 1;
		} else if (is_unknown_name(&lx)) {
			lex_error(&lx, at.line, at.col, "expected a field name (zap --help lists them), found %s%s",
			         lex_found(&at), suggestion(&at));
			return ZAP_EINPUT;
		} else if (!named && npos < NPAPER && is_bare_name(&lx)) {
			lex_error(&lx, at.line, at.col, "expected %s for %s, found %s, a name without '='%s",
			         lex_ctor_names[fields[npos].type], fields[npos].name, lex_found(&at),
			         field_named(&at) ? "" : suggestion(&at));
			return ZAP_EINPUT;
		} else if (!named && npos < NPAPER) {
			f = &fields[npos++];
		} else if (lx.tok.kind == TK_IDENT) {
			lex_error(&lx, at.line, at.col, "expected a field name (zap --help lists them), found %s%s",
			         lex_found(&at), suggestion(&at));
			return ZAP_EINPUT;
		} else {
			lex_error(&lx, at.line, at.col, "expected a named field (name = value) or ')', found %s%s",
			         lex_found(&at), named ? " (positional values come first, in the paper's order)"
			                               : " (the paper's 14 positional values are all given)");
			return ZAP_EINPUT;
		}
		i = (int)(f - fields);
		if (f->type == T_SHAPE) {
			/* conductors and obstacles may repeat */
			if (s->nsolid == SOLID_MAX) {
				lex_error(&lx, at.line, at.col, "expected at most %d conductors and obstacles, found more",
				         SOLID_MAX);
				return ZAP_EINPUT;
			}
			if (!line[i])
				line[i] = at.line, col[i] = at.col;
			if ((k = solid_parse(&lx, &s->solid[s->nsolid], SOLID_MAX - s->nsolid, *f->name == 'c')) < 0 ||
			    lex_item_end(&lx) < 0)
				return ZAP_EINPUT;
			s->nsolid += k;
			continue;
		}
		if (line[i]) {
			lex_error(&lx, at.line, at.col, "expected each field once, found %s again (first at %d:%d)",
			         f->name, line[i], col[i]);
			return ZAP_EINPUT;
		}
		line[i] = lx.tok.line;
		col[i] = lx.tok.col;
		if (lex_value(&lx, f, &v) < 0 || lex_store(&lx, f, &v, s) < 0)
			return ZAP_EINPUT;
		if (lex_item_end(&lx) < 0)
			return ZAP_EINPUT;
	}
	if (lex_close(&lx) < 0)
		return ZAP_EINPUT;
	if (o)
		override(s, o, line);
	if (check_spec(&lx, s, line, col, line[F_TARGET] != 0) < 0) {
		spec_free(s);
		return ZAP_EINPUT;
	}
	return ZAP_OK;
}

void
spec_free(Spec *s)
{
	if (s->has_terrain)
		terrain_free(&s->terrain);
	s->has_terrain = 0;
}

int
spec_load(Spec *s, const char *path, const SpecOverride *o)
{
	char *text;
	int rc = read_text(path, MAX_SPEC_BYTES, &text);

	if (rc != ZAP_OK)
		return rc;
	rc = spec_parse_with(s, path, text, o);
	free(text);
	return rc;
}

void
spec_fields_help(void)
{
	int i;

	for (i = 0; i < NFIELDS; i++) {
		if (i == 0)
			printf("spec fields, positional in this order (Figure 4), then name = value:\n");
		if (i == NPAPER)
			printf("named only:\n");
		printf("  %-19s %-21s %s\n", fields[i].name, lex_ctor_names[fields[i].type], fields[i].what);
	}
}
