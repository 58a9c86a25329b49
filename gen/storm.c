/* Storms; see storm.h and the README's "Storms". */
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "anim.h"
#include "bolt.h"
#include "fmt.h"
#include "light.h"
#include "msg.h"
#include "pov.h"
#include "ref.h"
#include "rng.h"
#include "storm.h"
#include "up.h"

#define MAX_STORM_BYTES (1 << 20)
#define NUM "%g"  /* zprintf's: as printf's %.10g */
/* stream ids: the flash times, and each flash's kind, place and seed */
enum { STREAM_TIMES = 1, STREAM_FLASHES = 2 };


#define S(name, type, member, lo, hi, open, what) \
	{name, type, offsetof(Storm, member), lo, hi, open, what, NULL}

static const Field fields[] = {
	S("seed", T_INT, seed, 0, 9007199254740991.0, 0, "the storm's seed: flash times, kinds, places, bolts"),
	S("duration", T_REAL, duration, 0, 3600, LO_OPEN, "seconds of animation"),
	S("fps", T_REAL, fps, 0, 1000, LO_OPEN, "frames per second, every flash's too"),
	S("rate", T_REAL, rate, 0, 1000, LO_OPEN, "flashes per second, a Poisson process"),
	S("box_min", T_POINT, box_min, -INF, INF, 0, "the storm's box: the ground at its y"),
	S("box_max", T_POINT, box_max, -INF, INF, 0, "the other corner: the cloud base at its y"),
	S("cloud_to_ground", T_REAL, weight[0], 0, 1e6, 0, "the kinds' weights in the mix"),
	S("ground_to_cloud", T_REAL, weight[1], 0, 1e6, 0, ""),
	S("cloud_to_cloud", T_REAL, weight[2], 0, 1e6, 0, ""),
	S("cloud_to_air", T_REAL, weight[3], 0, 1e6, 0, ""),
	S("intracloud", T_REAL, weight[4], 0, 1e6, 0, ""),
	S("lights", T_INT, lights, 1, 10000, 0, "line lights in a frame at most, all flashes'"),
	S("metres_per_unit", T_REAL, metres_per_unit, 0, INF, LO_OPEN, "every flash's scale (thunder, conductors)"),
	S("spec", T_STRING, spec_file, 0, 0, 0, "the flashes' look: a LIGHTNING spec beside the storm"),
	S("flash", T_REAL, at[0], 0, 3600, 0, "a listed flash's time, seconds (repeatable)"),
};
#define NFIELDS (int)(sizeof fields / sizeof fields[0])
#define F_FLASH (NFIELDS - 1)

int
storm_is(const char *text)
{
	Lexer lx = {"", text, 1, 1, {0}};

	lex_next(&lx);
	return lex_is_word(&lx.tok, "STORM");
}

static void
defaults(Storm *st)
{
	memset(st, 0, sizeof *st);
	st->seed = 1;
	st->duration = 10;
	st->fps = 30;
	st->rate = 0.8;
	st->box_min = vec(-300, 0, 0);
	st->box_max = vec(300, 160, 600);
	st->weight[0] = 1, st->weight[2] = 0.5, st->weight[3] = 0.3;
	st->lights = 32;
}

/* u in [lo, hi) */
static double
between(Rng *r, double lo, double hi)
{
	return lo + (hi - lo) * rng_uniform(r);
}

static double
clampd(double x, double lo, double hi)
{
	return x < lo ? lo : x > hi ? hi : x;
}

/* Flash k's kind, points and seed, from its own stream: the same flash
 * whatever the others. Heights from the box: ground g, cloud base c. */
static void
place(const Storm *st, Flash *fl, int k)
{
	Rng r;
	double g = st->box_min.y, c = st->box_max.y, H = c - g, total = 0, u, phi, L;
	double x, z;
	int i;

	rng_init(&r, (uint64_t)st->seed, STREAM_FLASHES + 2 * (uint64_t)k);
	for (i = 0; i < NTYPES; i++)
		total += st->weight[i];
	u = rng_uniform(&r) * total;
	for (i = 0; i < NTYPES - 1 && u >= st->weight[i]; i++)
		u -= st->weight[i];
	while (st->weight[i] == 0)   /* a rounding step past the last weight */
		i--;
	fl->type = i;
	x = between(&r, st->box_min.x, st->box_max.x);
	z = between(&r, st->box_min.z, st->box_max.z);
	phi = between(&r, 0, 2 * PI);
	L = between(&r, 0.6, 1.2) * H;
	fl->seed = (double)rng_u32(&r);
	switch (fl->type) {
	case TYPE_CLOUD_TO_GROUND:
		fl->seed_point = vec(x, c, z);
		fl->target = vec(clampd(x + 0.15 * L * cos(phi), st->box_min.x, st->box_max.x), g,
		                 clampd(z + 0.15 * L * sin(phi), st->box_min.z, st->box_max.z));
		break;
	case TYPE_GROUND_TO_CLOUD:
		fl->seed_point = vec(x, g, z);
		fl->target = vec(clampd(x + 0.1 * L * cos(phi), st->box_min.x, st->box_max.x), c,
		                 clampd(z + 0.1 * L * sin(phi), st->box_min.z, st->box_max.z));
		break;
	case TYPE_CLOUD_TO_CLOUD:
		fl->seed_point = vec(x, c - between(&r, 0.05, 0.2) * H, z);
		fl->target = vec(clampd(x + L * cos(phi), st->box_min.x, st->box_max.x), c - between(&r, 0.05, 0.2) * H,
		                 clampd(z + L * sin(phi), st->box_min.z, st->box_max.z));
		break;
	case TYPE_INTRACLOUD:   /* in the cloud: from its base c up to c + 0.4 H */
		fl->seed_point = vec(x, c + between(&r, 0.1, 0.3) * H, z);
		fl->target = vec(clampd(x + L * cos(phi), st->box_min.x, st->box_max.x), c + between(&r, 0.1, 0.3) * H,
		                 clampd(z + L * sin(phi), st->box_min.z, st->box_max.z));
		break;
	default:
		fl->seed_point = vec(x, c, z);
		fl->target = vec(clampd(x + 0.5 * L * cos(phi), st->box_min.x, st->box_max.x), c - between(&r, 0.3, 0.6) * H,
		                 clampd(z + 0.5 * L * sin(phi), st->box_min.z, st->box_max.z));
	}
}

/* The flashes' times (listed, or a Poisson process: exponential gaps),
 * then each one placed and given its spec's length in frames. */
static int
draw_flashes(Storm *st)
{
	Rng r;
	double t = 0;
	int k, n = 0, listed = 0;

	st->flash = malloc(STORM_MAX_FLASHES * sizeof *st->flash);
	if (!st->flash) {
		warnf("out of memory for %d flashes", STORM_MAX_FLASHES);
		return ZAP_EIO;
	}
	rng_init(&r, (uint64_t)st->seed, STREAM_TIMES);
	for (;;) {
		if (st->nat) {
			if (listed == st->nat)
				break;
			t = st->at[listed++];
		} else {
			t += -log(1 - rng_uniform(&r)) / st->rate;
			if (t >= st->duration)
				break;
		}
		if (n == STORM_MAX_FLASHES)   /* twice the mean parse() allows: never */
			break;
		st->flash[n].t = t;
		st->flash[n].start = (int)floor(t * st->fps) + 1;
		/* a flash in the last part of a frame past the storm's last
		 * (duration x fps rounds down) is dropped */
		n += st->flash[n].start <= st->frames;
	}
	st->nflash = n;
	for (k = 0; k < n; k++) {
		Spec s;
		int rc;
		place(st, &st->flash[k], k);
		if ((rc = storm_flash_spec(st, k, &s)) != ZAP_OK)
			return rc;
		st->flash[k].frames = (int)s.frames;
		spec_free(&s);
	}
	return ZAP_OK;
}

/* The look spec, beside the storm (a relative name is the storm's
 * folder's), or LIGHTNING() without one. */
static int
read_look(Storm *st)
{
	int n;

	if (!st->spec_file[0]) {
		snprintf(st->look_path, sizeof st->look_path, "%.*s", (int)(sizeof st->look_path - 1), st->file);
		st->look = malloc(sizeof "LIGHTNING()");
		if (!st->look) {
			warnf("out of memory reading a storm");
			return ZAP_EIO;
		}
		strcpy(st->look, "LIGHTNING()");
		return ZAP_OK;
	}
	n = path_beside(st->look_path, sizeof st->look_path, st->file, st->spec_file);
	if (n < 0 || n >= (int)sizeof st->look_path) {   /* past any path the system opens */
		warnf("cannot open %s: %s", st->spec_file, strerror(ENAMETOOLONG));
		return ZAP_EIO;
	}
	return read_text(st->look_path, MAX_STORM_BYTES * 16, &st->look);
}

/* storm := 'STORM' '(' [NAME '=' value (',' NAME '=' value)* [',']] ')' EOF */
static int
parse(Storm *st, const char *file, const char *text)
{
	Lexer lx = {file, text, 1, 1, {0}};
	int line[NFIELDS] = {0}, col[NFIELDS] = {0}, i, k;
	double total = 0;
	Value v;

	defaults(st);
	st->file = file;
	lex_next(&lx);
	if (!lex_is_word(&lx.tok, "STORM")) {
		lex_error(&lx, lx.tok.line, lx.tok.col, "expected STORM(, found %s", lex_found(&lx.tok));
		return ZAP_EINPUT;
	}
	lex_next(&lx);
	if (lex_expect_punct(&lx, '(', "'(' after STORM") < 0)
		return ZAP_EINPUT;
	while (!lex_is_punct(&lx.tok, ')')) {
		Token at = lx.tok;
		Lexer ahead = lx;

		lex_next(&ahead);
		for (i = 0; i < NFIELDS && !lex_is_word(&at, fields[i].name); i++)
			;
		if (i == NFIELDS || !lex_is_punct(&ahead.tok, '=')) {
			lex_error(&lx, at.line, at.col, "expected a storm field (seed, duration, fps, rate, box_min, box_max, "
			          "cloud_to_ground, ground_to_cloud, cloud_to_cloud, cloud_to_air, intracloud, lights, "
			          "metres_per_unit, spec, flash = ...), found %s", lex_found(&at));
			return ZAP_EINPUT;
		}
		if (line[i] && i != F_FLASH) {
			lex_error(&lx, at.line, at.col, "expected each field once, found %s again (first at %d:%d)",
			          fields[i].name, line[i], col[i]);
			return ZAP_EINPUT;
		}
		line[i] = at.line, col[i] = at.col;
		lex_next(&lx);
		lex_next(&lx);
		if (i == F_FLASH) {
			Field f = fields[F_FLASH];
			if (st->nat == STORM_MAX_FLASHES) {
				lex_error(&lx, at.line, at.col, "expected at most %d listed flashes, found more", STORM_MAX_FLASHES);
				return ZAP_EINPUT;
			}
			f.off = offsetof(Storm, at) + (size_t)st->nat * sizeof st->at[0];
			if (lex_value(&lx, &f, &v) < 0 || lex_store(&lx, &f, &v, st) < 0)
				return ZAP_EINPUT;
			if (st->nat > 0 && !(st->at[st->nat] > st->at[st->nat - 1])) {
				lex_error(&lx, v.num[0].line, v.num[0].col,
				          "expected listed flashes in order of time, found %g after %g", st->at[st->nat],
				          st->at[st->nat - 1]);
				return ZAP_EINPUT;
			}
			st->nat++;
		} else if (lex_value(&lx, &fields[i], &v) < 0 || lex_store(&lx, &fields[i], &v, st) < 0) {
			return ZAP_EINPUT;
		}
		if (lex_item_end(&lx) < 0)
			return ZAP_EINPUT;
	}
	if (lex_close(&lx) < 0)
		return ZAP_EINPUT;
	for (k = 0; k < NTYPES; k++)
		total += st->weight[k];
	if (!(total > 0)) {
		for (k = 6; k < 6 + NTYPES - 1 && !line[k]; k++)
			;
		lex_error(&lx, line[k], col[k], "expected a kind of weight above 0 in the mix, found none");
		return ZAP_EINPUT;
	}
	if (!(st->box_max.y > st->box_min.y) || !(st->box_max.x >= st->box_min.x) || !(st->box_max.z >= st->box_min.z)) {
		k = line[5] ? 5 : 4;
		lex_error(&lx, line[k], col[k], "expected box_max above box_min in y and not below it in x and z, "
		          "found box_min <%g, %g, %g>, box_max <%g, %g, %g>", st->box_min.x, st->box_min.y, st->box_min.z,
		          st->box_max.x, st->box_max.y, st->box_max.z);
		return ZAP_EINPUT;
	}
	if (st->nat && !(st->at[st->nat - 1] < st->duration)) {
		lex_error(&lx, line[F_FLASH], col[F_FLASH], "expected listed flashes before duration (%g s), found %g",
		          st->duration, st->at[st->nat - 1]);
		return ZAP_EINPUT;
	}
	if (!st->nat && st->rate * st->duration > STORM_MAX_FLASHES / 2) {
		k = line[3] ? 3 : 1;
		lex_error(&lx, line[k], col[k], "expected at most %d flashes on average (rate x duration), found %g",
		          STORM_MAX_FLASHES / 2, st->rate * st->duration);
		return ZAP_EINPUT;
	}
	st->frames = (int)floor(st->duration * st->fps + 0.5);
	if (st->frames < 1) {
		k = line[1] ? 1 : line[2] ? 2 : 1;
		lex_error(&lx, line[k], col[k], "expected duration x fps of at least one frame, found %g",
		          st->duration * st->fps);
		return ZAP_EINPUT;
	}
	if ((k = read_look(st)) != ZAP_OK)
		return k;
	return draw_flashes(st);
}

int
storm_parse(Storm *st, const char *file, const char *text)
{
	int rc = parse(st, file, text);

	if (rc != ZAP_OK)
		storm_free(st);
	return rc;
}

int
storm_load(Storm *st, const char *path)
{
	char *text;
	int rc = read_text(path, MAX_STORM_BYTES, &text);

	if (rc != ZAP_OK)
		return rc;
	rc = storm_parse(st, path, text);
	free(text);
	return rc;
}

void
storm_free(Storm *st)
{
	free(st->flash);
	free(st->look);
	st->flash = NULL, st->look = NULL;
}

int
storm_flash_spec(const Storm *st, int k, Spec *s)
{
	const Flash *fl = &st->flash[k];
	SpecOverride o = {0};
	int rc;

	/* the flash's kind, points and ground in place of the look spec's,
	 * as if it said so: its photographic sizes follow them */
	o.has_target = o.has_seed_point = o.has_ground = o.has_type = o.has_up = 1;
	o.up = vec(0, 1, 0);   /* the box is y up */
	o.target = fl->target;
	o.seed_point = fl->seed_point;
	o.ground = st->box_min.y;
	o.type = fl->type;
	o.has_scale = st->metres_per_unit > 0;
	o.metres_per_unit = st->metres_per_unit;
	if (fl->type == TYPE_INTRACLOUD) {
		o.has_cloud = 1;
		o.cloud_base = st->box_max.y;
		o.cloud_top = st->box_max.y + 0.4 * (st->box_max.y - st->box_min.y);
	}
	/* among conductors and obstacles a cloud-to-ground flash finds its
	 * own strike point (README, "Strike points"): no target */
	o.has_target = fl->type != TYPE_CLOUD_TO_GROUND;
	rc = spec_parse_with(s, st->look_path, st->look, &o);
	if (rc == ZAP_OK && s->home) {
		/* each cloud-to-ground flash finds its own strike point */
		locf(st->look_path, s->target_line, s->target_col,
		     "expected no target in a storm's look spec with conductors or obstacles, found one");
		spec_free(s);
		rc = ZAP_EINPUT;
	} else if (rc == ZAP_OK && !o.has_target && s->nsolid == 0) {
		spec_free(s);
		o.has_target = 1;
		rc = spec_parse_with(s, st->look_path, st->look, &o);
	}
	if (rc != ZAP_OK) {
		locf(st->file, 0, 0, "flash %d (%s) of the storm cannot grow from %s", k + 1, spec_type_words[fl->type],
		     st->look_path);
		return rc;
	}
	s->seed = fl->seed;
	s->fps = st->fps;
	return ZAP_OK;
}

static int
alive(const Flash *fl, int f)
{
	return f >= fl->start && f < fl->start + fl->frames;
}

typedef struct {
	int k;
	double bright;
} Lit;

static int
brighter(const void *pa, const void *pb)
{
	const Lit *a = pa, *b = pb;

	if (a->bright != b->bright)
		return a->bright > b->bright ? -1 : 1;
	return a->k - b->k;
}

/* Flash k's bolt at storm frame f, grown, framed and turned to the
 * scene's up; its spec in *s. */
static int
flash_bolt(const Storm *st, int k, int f, Spec *s, Bolt *b)
{
	Bolt full;
	int rc = storm_flash_spec(st, k, s);

	if (rc != ZAP_OK)
		return rc;
	if ((rc = bolt_grow(&full, s)) != ZAP_OK) {
		spec_free(s);
		return rc;
	}
	rc = anim_frame(&full, s, f - st->flash[k].start + 1, b);
	bolt_free(&full);
	if (rc < 0) {
		spec_free(s);
		warnf("out of memory making a flash's frame");
		return ZAP_EIO;
	}
	up_turn_bolt(b, s);
	return ZAP_OK;
}

int
storm_write_frame(FILE *f, const Storm *st, int frame, const char *P, const Pixel *px)
{
	Lit *lit = malloc((size_t)(st->nflash ? st->nflash : 1) * sizeof *lit);
	int n = 0, i, left = (int)st->lights, segs = 0, nlights = 0, rc = ZAP_OK, best = -1;
	int *given = calloc((size_t)(st->nflash ? st->nflash : 1), sizeof *given);
	double top = 0;
	char name[64], buf[128];

	if (!lit || !given) {
		free(lit), free(given);
		warnf("out of memory for a storm's frame");
		return ZAP_EIO;
	}
	/* the lights go to the brightest flashes first, each its spec's
	 * count, until the storm's are spent */
	for (i = 0; i < st->nflash; i++)
		if (alive(&st->flash[i], frame)) {
			Spec s;
			if ((rc = storm_flash_spec(st, i, &s)) != ZAP_OK)
				break;
			lit[n].k = i;
			lit[n].bright = anim_main(&s, frame - st->flash[i].start + 1);
			spec_free(&s);
			n++;
		}
	if (rc == ZAP_OK)
		qsort(lit, (size_t)n, sizeof *lit, brighter);
	fprintf(f, "// File: generated by zap " ZAP_VERSION " from ");
	pov_write_text(f, st->file, 0);
	fprintf(f, ", frame %d of %d: %d flashes alive\n", frame, st->frames, n);
	for (i = 0; i < n && rc == ZAP_OK; i++) {
		Spec s;
		Bolt b;
		Light *L;
		int k = lit[i].k, want, got, j;
		if ((rc = flash_bolt(st, k, frame, &s, &b)) != ZAP_OK)
			break;
		want = s.lights == 0 || s.lights > b.nseg ? b.nseg : (int)s.lights;
		s.lights = want < left ? want : left > 0 ? left : 1;
		got = light_runs(&b, (int)s.lights, &L);
		if (got < 0) {
			rc = ZAP_EIO;
		} else {
			int written = 0;
			for (j = 0; j < got; j++)
				written += L[j].power > 0;
			free(L);
			if (left > 0 && written <= left) {
				given[k] = 1;
				left -= written;
				nlights += written;
			}
			snprintf(name, sizeof name, "%s_F%d", P, k + 1);
			if (pov_write_bolt(f, &b, &s, name, frame - st->flash[k].start + 1, px) < 0)
				rc = ZAP_EIO;
			segs += b.nseg;
			if (lit[i].bright > top || best < 0)
				top = lit[i].bright, best = k;
		}
		bolt_free(&b);
		spec_free(&s);
	}
	if (rc == ZAP_OK) {
		/* the storm's own names, as one bolt's are */
		zprintf(f, "\n// The storm at this frame (README, \"Storms\")\n");
		zprintf(f, "#declare %s_Flashes = %d;\n#declare %s_Count = %d;\n#declare %s_Light_Count = %d;\n", P, n, P,
		        segs, P, nlights);
		zprintf(f, "#declare %s_Ground = " NUM ";\n", P, st->box_min.y);
		zprintf(f, "#declare %s_Cloud = " NUM ";\n", P, st->box_max.y);
		zprintf(f, "#declare %s_Main_Intensity = " NUM ";\n", P, top);
		fmt_vec(buf, best >= 0 ? st->flash[best].seed_point
		                       : vec((st->box_min.x + st->box_max.x) / 2, st->box_max.y,
		                             (st->box_min.z + st->box_max.z) / 2));
		zprintf(f, "#declare %s_Flash_Point = %s;\n", P, buf);
		zprintf(f, "#declare %s_Prefiltered = %s;\n", P, px->on ? "true" : "false");
		if (px->on) {
			zprintf(f, "#declare %s_Camera =\n", P);
			ref_write_pov_camera(f, &px->cam);
		}
		if (n == 0)
			zprintf(f, "#declare %s_Bolt = sphere { 0, 1e-6 no_image no_shadow no_reflection no_radiosity }\n", P);
		else
			zprintf(f, "#declare %s_Bolt = %s {\n", P, n > 1 ? "union" : "object");
		for (i = 0; i < n; i++)
			zprintf(f, "  object { %s_F%d_Bolt }\n", P, lit[i].k + 1);
		if (n > 0)
			zprintf(f, "}\n");
		zprintf(f, "#macro %s_Lights()\n", P);
		for (i = 0; i < n; i++)
			if (given[lit[i].k])
				zprintf(f, "  %s_F%d_Lights()\n", P, lit[i].k + 1);
		zprintf(f, "#end\n");
	}
	free(lit);
	free(given);
	return rc;
}

/* zap timeline of a storm: per frame the brightest flash's main and
 * branch intensities, and all flashes' segments and light (the bolt's
 * columns); the header's contact frame and period are the middle frame and
 * an eighth of the storm, and a "# sheet" line names make anim's contact
 * sheet's frames. */
int
storm_timeline(FILE *f, const Storm *st)
{
	int nf = st->frames, k, fr, rc = ZAP_OK;
	double *main = calloc((size_t)nf + 1, sizeof *main), *branch = calloc((size_t)nf + 1, sizeof *branch);
	double *light = calloc((size_t)nf + 1, sizeof *light);
	int *segs = calloc((size_t)nf + 1, sizeof *segs);
	int *peak = calloc((size_t)(st->nflash ? st->nflash : 1), sizeof *peak), last = 0, i;

	if (!main || !branch || !light || !segs || !peak) {
		warnf("out of memory for the storm's timeline");
		rc = ZAP_EIO;
		goto done;
	}
	for (k = 0; k < st->nflash && rc == ZAP_OK; k++) {
		const Flash *fl = &st->flash[k];
		Spec s;
		Bolt full;
		if ((rc = storm_flash_spec(st, k, &s)) != ZAP_OK)
			break;
		if ((rc = bolt_grow(&full, &s)) != ZAP_OK) {
			spec_free(&s);
			break;
		}
		peak[k] = fl->start + (int)s.leader_frames - 1;   /* its first light of 1 */
		for (fr = fl->start; fr <= nf && alive(fl, fr); fr++) {
			Bolt b;
			int i;
			if (anim_frame(&full, &s, fr - fl->start + 1, &b) < 0) {
				warnf("out of memory for the storm's timeline");
				rc = ZAP_EIO;
				break;
			}
			main[fr] = fmax(main[fr], anim_main(&s, fr - fl->start + 1));
			branch[fr] = fmax(branch[fr], anim_branch(&s, fr - fl->start + 1));
			segs[fr] += b.nseg;
			for (i = 0; i < b.nseg; i++)
				light[fr] += b.seg[i].life * vec_len(vec_sub(b.seg[i].b, b.seg[i].a)) * b.seg[i].bright;
			bolt_free(&b);
		}
		bolt_free(&full);
		spec_free(&s);
	}
	if (rc == ZAP_OK) {
		fprintf(f, "# contact_frame %d stroke_period %d strokes %d fps %g\n", (nf + 1) / 2,
		        nf / 8 > 1 ? nf / 8 : 1, st->nflash, st->fps);
		/* make anim's contact sheet: the peaks of up to eight flashes
		 * spread over the storm */
		fprintf(f, "# sheet");
		for (i = 0; i < 8 && i < st->nflash; i++) {
			int p = peak[st->nflash <= 8 ? i : i * st->nflash / 8];
			if (p > last && p <= nf)
				fprintf(f, " %d", p), last = p;
		}
		fprintf(f, "\n# frame main branch segments light\n");
		for (fr = 1; fr <= nf; fr++)
			fprintf(f, "%d %.6f %.6f %d %.6f\n", fr, main[fr], branch[fr], segs[fr], light[fr]);
	}
done:
	free(main), free(branch), free(light), free(segs), free(peak);
	return rc;
}

/* zap storm without --frame: the flashes, a line each. */
void
storm_list(FILE *f, const Storm *st)
{
	int k;

	fprintf(f, "# frames %d fps %g flashes %d\n# flash start frames type seed seed_point target\n", st->frames,
	        st->fps, st->nflash);
	for (k = 0; k < st->nflash; k++) {
		const Flash *fl = &st->flash[k];
		fprintf(f, "%d %d %d %s %.0f %.10g,%.10g,%.10g %.10g,%.10g,%.10g\n", k + 1, fl->start, fl->frames,
		        spec_type_words[fl->type], fl->seed, fl->seed_point.x, fl->seed_point.y, fl->seed_point.z, fl->target.x,
		        fl->target.y, fl->target.z);
	}
}
