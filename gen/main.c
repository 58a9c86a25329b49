/* zap: the command line. */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "anim.h"
#include "bolt.h"
#include "lex.h"
#include "model.h"
#include "msg.h"
#include "out.h"
#include "pov.h"
#include "ref.h"
#include "spec.h"
#include "starter.h"
#include "stats.h"
#include "storm.h"
#include "thunder.h"
#include "up.h"

static const char usage[] =
	"usage: zap bolt SPEC [-o FILE.inc] [--seed N] [--prefix NAME] [--frame N] [--split N]\n"
	"                [--target X,Y,Z] [--seed-point X,Y,Z] [--ground H] [--scene-up X,Y,Z]\n"
	"                [camera options | --frame-view W,H,MARGIN]\n"
	"       zap stats SPEC [--seed N] [--json] [--seeds A-B [--spread R]]\n"
	"       zap timeline SPEC [--seed N]\n"
	"       zap model MODEL.soft [-o FILE.inc] [--prefix NAME] [--bolt NAME]\n"
	"       zap render SPEC -o FILE.pfm [--seed N] [--split N] [camera options | --frame-view W,H,MARGIN]\n"
	"                  [--media] [--no-glow] [--no-channel] [--glow-colour R,G,B] [--fog DISTANCE]\n"
	"                  [--pov-camera FILE]\n"
	"       zap storm STORM [--frame N [-o FILE.inc] [--prefix NAME] [camera options]]\n"
	"       zap thunder SPEC|STORM --listener X,Y,Z [-o FILE.wav] [--seed N] [--look-at X,Y,Z]\n"
	"                   [--sample-rate N] [--peak P] [--or-silence]\n"
	"       zap new NAME [DIR]\n"
	"       zap --help | --version | --library\n";

static void
help(void)
{
	fputs(usage, stdout);
	fputs("\n"
	      "  bolt    grow the bolt SPEC describes and write a POV-Ray include\n"
	      "          (-o - or no -o: standard output; the file appears whole or not at all)\n"
	      "          --frame N: frame N of the animation (1 .. the spec's frames)\n"
	      "          --split N: cut every segment into N (the same bolt, N times the segments)\n"
	      "          camera options (as render's): prefilter the channels to that camera's\n"
	      "          pixels, to render without anti-aliasing; --frame-view W,H,MARGIN: to\n"
	      "          those of Zap_Frame_Camera(Zap_Min, Zap_Max, W/H, MARGIN) at W x H\n"
	      "  stats   print segment counts, angles and branch heights of the bolt\n"
	      "  timeline  per frame: main and branch intensity, segments reached, light\n"
	      "  model   read an implicit model (.soft) and write its blob and glow include\n"
	      "          (--prefix default Model; --bolt NAME: the bolt it follows, default Zap);\n"
	      "          zap render MODEL.soft renders its glow, eq. (5)-(6)\n"
	      "  render  the paper's algorithm (eq. 1 + eq. 3 summed per ray) as a linear\n"
	      "          float PFM image, through POV-Ray's camera:\n"
	      "          --width N --height N (320x240), --orthographic, --location X,Y,Z,\n"
	      "          --look-at X,Y,Z, --right X,Y,Z (default width/height,0,0), --up X,Y,Z,\n"
	      "          --sky X,Y,Z, --angle DEGREES; --pov-camera FILE writes the same\n"
	      "          camera for POV-Ray; --frame-view W,H,MARGIN: Zap_Frame_Camera's;\n"
	      "          --media: instead, the line integrals of the include's media\n"
	      "          densities (brighter than eq. 1-3 on oblique rays); --fog DISTANCE:\n"
	      "          seen through POV-Ray's black fog of that distance\n"
	      "  storm   a STORM(...) file's flashes, a line each; with --frame N, the\n"
	      "          include of frame N: every flash alive then (zap bolt and zap timeline\n"
	      "          take a storm file too)\n"
	      "  thunder the bolt's thunder at the listener as a 16-bit WAV (README, \"Thunder\"):\n"
	      "          each return stroke an N-wave from every segment it lights;\n"
	      "          --look-at X,Y,Z: stereo, the listener's right from there;\n"
	      "          --location X,Y,Z is --listener (a camera's options do);\n"
	      "          --sample-rate (48000), --peak: the loudest sample of full scale (0.9);\n"
	      "          a storm's is the sum of its flashes'; --or-silence: a spec without\n"
	      "          metres_per_unit gives the animation's length of silence, not an error\n"
	      "  new     a folder for a scene of one's own: NAME.zap, NAME.pov, NAME.ini\n"
	      "          and a Makefile (make, make anim, make golden, make check) in DIR\n"
	      "          (default .), none if any is there already\n"
	      "  --library  print the folder of zap.inc and zap.mk (POV-Ray's +L)\n"
	      "  --seed N       use seed N instead of the spec's (0 .. 2^53-1)\n"
	      "  --target X,Y,Z, --seed-point X,Y,Z, --ground H, --scene-up X,Y,Z\n"
	      "                 the spec's target, seed_point, ground and up instead\n"
	      "  --prefix NAME  name everything the include declares NAME_... (default Zap)\n"
	      "  --json         stats as JSON\n\n",
	      stdout);
	spec_fields_help();
	fputs("\nexit status: 0 success, 1 bad input (the message gives file:line:col),\n"
	      "2 usage error, 3 I/O or system failure\n",
	      stdout);
}

static int
usage_error(const char *fmt, const char *arg)
{
	fputs("zap: ", stderr);
	fprintf(stderr, fmt, arg);
	fputc('\n', stderr);
	fputs(usage, stderr);
	return ZAP_EUSAGE;
}

static int
parse_seed(const char *arg, double *seed)
{
	char *end;
	unsigned long long v;

	errno = 0;
	if (arg[0] < '0' || arg[0] > '9')
		return -1;
	v = strtoull(arg, &end, 10);
	if (errno || *end || v > 9007199254740991ULL)
		return -1;
	*seed = (double)v;
	return 0;
}

static int
parse_vec(const char *arg, Vec *v)
{
	char *end;
	double c[3];
	int i;

	for (i = 0; i < 3; i++) {
		errno = 0;
		c[i] = strtod(arg, &end);
		if (end == arg || errno || !(fabs(c[i]) <= LEX_BIG) || *end != (i < 2 ? ',' : '\0'))
			return -1;
		arg = end + 1;
	}
	*v = vec(c[0], c[1], c[2]);
	return 0;
}

static int
parse_size(const char *arg, int *n)
{
	char *end;
	long v;

	errno = 0;
	v = strtol(arg, &end, 10);
	if (errno || *end || end == arg || v < 1 || v > 16384)
		return -1;
	*n = (int)v;
	return 0;
}

typedef struct {
	const char *cmd, *spec, *out, *prefix, *pov_camera, *bolt_prefix;
	double seed, frame;
	double seeds[2], spread;  /* --seeds A-B (seeds[1] < 0: not given), --spread R */
	int json, split;
	Camera cam;
	int right_given;
	RefOptions ref;
	Pixel px;
	Vec frame_view;          /* --frame-view W,H,MARGIN; x 0: none */
	SpecOverride over;       /* --target, --seed-point, --ground, --scene-up */
	int cam_given;
	ThunderOptions th;       /* zap thunder: the listener, the rate */
	double peak;
	int listener_given, look_given, or_silence;
} Args;

/* Options that take a value; each command accepts its own. */
static int
parse_option(Args *a, const char *opt, const char *val)
{
	/* zap storm takes zap bolt's options */
	int bolt = !strcmp(a->cmd, "bolt") || !strcmp(a->cmd, "storm"), render = !strcmp(a->cmd, "render");
	int model = !strcmp(a->cmd, "model");
	Vec *v = NULL;

	if (!strcmp(opt, "--seed")) {
		if (parse_seed(val, &a->seed) < 0)
			return usage_error("expected --seed 0 .. 9007199254740991, found '%s'", val);
		return 0;
	}
	if (!strcmp(opt, "--seeds") && !strcmp(a->cmd, "stats")) {
		char lo[32], *dash = strchr(val, '-');
		if (!dash || dash - val >= (long)sizeof lo || parse_seed(dash + 1, &a->seeds[1]) < 0 ||
		    (memcpy(lo, val, (size_t)(dash - val)), lo[dash - val] = 0, parse_seed(lo, &a->seeds[0]) < 0) ||
		    a->seeds[0] > a->seeds[1])
			return usage_error("expected --seeds A-B, seeds A <= B, found '%s'", val);
		return 0;
	}
	if (!strcmp(opt, "--spread") && !strcmp(a->cmd, "stats")) {
		char *end;
		a->spread = strtod(val, &end);
		if (*end || end == val || !(a->spread >= 0 && a->spread <= 1e9))
			return usage_error("expected --spread as a radius from 0 to 1e9, found '%s'", val);
		return 0;
	}
	if (!strcmp(opt, "--frame") && bolt) {
		if (parse_seed(val, &a->frame) < 0 || a->frame < 1)
			return usage_error("expected --frame as a frame number from 1, found '%s'", val);
		return 0;
	}
	if (!strcmp(opt, "--split") && (bolt || render)) {
		if (parse_size(val, &a->split) < 0 || a->split > 1000)
			return usage_error("expected --split as a count from 1 to 1000, found '%s'", val);
		return 0;
	}
	if (!strcmp(opt, "--bolt") && model) {
		a->bolt_prefix = val;
		if (!pov_prefix_ok(val))
			return usage_error("expected --bolt as a capitalised POV-Ray name of at most 24 "
			                   "letters, digits and '_', found '%s'", val);
		return 0;
	}
	if (!strcmp(opt, "-o") && (bolt || render || model || !strcmp(a->cmd, "thunder"))) {
		a->out = val;
		return 0;
	}
	if (!strcmp(opt, "--prefix") && (bolt || model)) {
		a->prefix = val;
		if (!pov_prefix_ok(val))
			return usage_error("expected --prefix as a capitalised POV-Ray name of at most 24 "
			                   "letters, digits and '_', found '%s'", val);
		return 0;
	}
	if (!model && (!strcmp(opt, "--target") || !strcmp(opt, "--seed-point") || !strcmp(opt, "--scene-up"))) {
		SpecOverride *o = &a->over;
		int target = !strcmp(opt, "--target"), seed = !strcmp(opt, "--seed-point");

		if (parse_vec(val, target ? &o->target : seed ? &o->seed_point : &o->up) < 0) {
			char buf[200];
			snprintf(buf, sizeof buf, "expected %s X,Y,Z (three numbers of magnitude at most 1e9), found '%.80s'",
			         opt, val);
			return usage_error("%s", buf);
		}
		*(target ? &o->has_target : seed ? &o->has_seed_point : &o->has_up) = 1;
		return 0;
	}
	if (!model && !strcmp(opt, "--ground")) {
		char *end;

		errno = 0;
		a->over.ground = strtod(val, &end);
		if (*end || end == val || errno || !(fabs(a->over.ground) <= LEX_BIG))
			return usage_error("expected --ground as a number of magnitude at most 1e9, found '%s'", val);
		a->over.has_ground = 1;
		return 0;
	}
	if (!strcmp(opt, "--frame-view") && (bolt || render)) {
		Vec *f = &a->frame_view;
		if (parse_vec(val, f) < 0 || f->x < 1 || f->x > 16384 || f->x != floor(f->x) || f->y < 1 ||
		    f->y > 16384 || f->y != floor(f->y) || !(f->z >= 0 && f->z <= 10))
			return usage_error("expected --frame-view WIDTH,HEIGHT,MARGIN (sizes 1 to 16384, a margin 0 to 10), "
			                   "found '%s'", val);
		return 0;
	}
	if (!strcmp(a->cmd, "thunder")) {
		char *end;
		if (!strcmp(opt, "--sample-rate")) {
			a->th.rate = strtod(val, &end);
			if (*end || end == val || !(a->th.rate >= 8000 && a->th.rate <= 192000) || a->th.rate != floor(a->th.rate))
				return usage_error("expected --sample-rate as a whole number from 8000 to 192000, found '%s'", val);
			return 0;
		}
		if (!strcmp(opt, "--peak")) {
			a->peak = strtod(val, &end);
			if (*end || end == val || !(a->peak > 0 && a->peak <= 1))
				return usage_error("expected --peak above 0 and at most 1, found '%s'", val);
			return 0;
		}
		/* a camera's other options, as make anim passes them, say nothing
		 * of the sound */
		if (strcmp(opt, "--listener") && strcmp(opt, "--location") && strcmp(opt, "--look-at") &&
		    strcmp(opt, "--angle") && strcmp(opt, "--width") && strcmp(opt, "--height") && strcmp(opt, "--right") &&
		    strcmp(opt, "--up") && strcmp(opt, "--sky"))
			return usage_error("unknown option '%s'", opt);
		if (!strcmp(opt, "--listener") || !strcmp(opt, "--location")) {
			a->listener_given = 1;
			if (parse_vec(val, &a->th.listener) < 0)
				return usage_error("expected X,Y,Z (three numbers of magnitude at most 1e9), found '%s'", val);
			return 0;
		}
		a->look_given |= !strcmp(opt, "--look-at");
	} else if (!render && !bolt)
		return usage_error("unknown option '%s'", opt);
	if (strcmp(opt, "--pov-camera") && strcmp(opt, "--glow-colour") && strcmp(opt, "--fog"))
		a->cam_given = 1;
	if (!strcmp(opt, "--width") || !strcmp(opt, "--height")) {
		if (parse_size(val, opt[2] == 'w' ? &a->cam.width : &a->cam.height) < 0)
			return usage_error("expected a size from 1 to 16384, found '%s'", val);
		return 0;
	}
	if (!strcmp(opt, "--angle")) {
		char *end;
		a->cam.angle = strtod(val, &end);
		if (*end || end == val || !(a->cam.angle > 0 && a->cam.angle < 180))
			return usage_error("expected --angle between 0 and 180 degrees, found '%s'", val);
		return 0;
	}
	if (!strcmp(opt, "--pov-camera") && render) {
		a->pov_camera = val;
		return 0;
	}
	if (!strcmp(opt, "--fog") && render) {
		char *end;
		a->ref.fog = strtod(val, &end);
		if (*end || end == val || !(a->ref.fog > 0 && a->ref.fog <= LEX_BIG))
			return usage_error("expected --fog as a distance above 0 and at most 1e9, found '%s'", val);
		return 0;
	}
	if (!strcmp(opt, "--location")) v = &a->cam.location;
	else if (!strcmp(opt, "--look-at")) v = &a->cam.look_at;
	else if (!strcmp(opt, "--right")) v = &a->cam.right, a->right_given = 1;
	else if (!strcmp(opt, "--up")) v = &a->cam.up;
	else if (!strcmp(opt, "--sky")) v = &a->cam.sky;
	else if (!strcmp(opt, "--glow-colour") && render) v = &a->ref.glow_colour;
	else
		return usage_error("unknown option '%s'", opt);
	if (parse_vec(val, v) < 0)
		return usage_error("expected X,Y,Z (three numbers of magnitude at most 1e9), found '%s'", val);
	return 0;
}

/* zap render's image (freed here; NULL when rendering ran out of memory)
 * and, with --pov-camera, the camera. */
static int
write_image(const Args *a, float *img)
{
	Out out;
	int rc;

	if (!img) {
		warnf("out of memory rendering %dx%d", a->cam.width, a->cam.height);
		return ZAP_EIO;
	}
	rc = out_open(&out, a->out);
	if (rc == ZAP_OK) {
		ref_write_pfm(out.f, img, a->cam.width, a->cam.height);
		rc = out_close(&out);
	}
	free(img);
	if (rc == ZAP_OK && a->pov_camera) {
		rc = out_open(&out, a->pov_camera);
		if (rc == ZAP_OK) {
			ref_write_pov_camera(out.f, &a->cam);
			rc = out_close(&out);
		}
	}
	return rc;
}

static int
write_render(const Args *a, const Bolt *bolt, const Spec *spec)
{
	return write_image(a, ref_render(bolt, spec, &a->cam, &a->ref));
}

static int
is_soft(const char *path)
{
	size_t n = strlen(path);

	return n > 5 && !strcmp(path + n - 5, ".soft");
}

/* Whether the file holds a storm, from its first 64 KiB, quietly:
 * unreadable or not text, it is left to the spec's loader to say so. */
static int
is_storm(const char *path)
{
	static char head[65537];
	FILE *f = fopen(path, "rb");
	size_t n;

	if (!f)
		return 0;
	n = fread(head, 1, sizeof head - 1, f);
	fclose(f);
	head[n] = '\0';
	return strlen(head) == n && storm_is(head);
}

/* zap thunder: the listener and the bolt (b and s, or the storm st's
 * flashes) in the scene's space; stereo with the listener's right, up x
 * the way it looks (POV-Ray's left hand). */
static int
write_thunder(Args *a, const Bolt *b, const Spec *s, const Storm *st)
{
	Sound snd;
	Out out;
	double secs;
	int rc;

	if (a->look_given) {
		Vec r = vec_cross(st ? vec(0, 1, 0) : s->up, vec_sub(a->cam.look_at, a->th.listener));
		if (!(vec_len(r) > 0))
			return usage_error("%s", "expected --look-at off the listener's up line, found it on it");
		a->th.right = vec_unit(r);
	}
	rc = st ? thunder_storm(st, &a->th, &snd, &secs)
	        : s->metres_per_unit > 0 ? thunder_render(b, s, &a->th, &snd, &secs) : THUNDER_UNSCALED;
	if (rc == THUNDER_UNSCALED) {
		if (!a->or_silence) {
			warnf("%s: expected metres_per_unit in the %s for zap thunder (sound crosses 343 m a second), "
			      "found none", a->spec, st ? "storm or its look spec" : "spec");
			return ZAP_EINPUT;
		}
		secs = st ? st->frames / st->fps : s->frames / s->fps;
		warnf("note: %s gives no metres_per_unit, so its thunder is %.3g s of silence", a->spec, secs);
		rc = thunder_silence(&a->th, secs, &snd);
	}
	if (rc == THUNDER_INSIDE) {
		warnf("%s: expected the listener outside the channel (its relaxation radius, about %.2g m), found it inside",
		      a->spec, thunder_radius(THUNDER_E0));
		return ZAP_EINPUT;
	}
	if (rc == -2) {
		warnf("%s: expected thunder that ends within %.0f s, found %.3g s: the listener is too far from the bolt",
		      a->spec, THUNDER_LONGEST, secs);
		return ZAP_EINPUT;
	}
	if (rc == -1) {
		warnf("out of memory for the thunder's samples");
		return ZAP_EIO;
	}
	if (rc != 0)   /* a flash's own error, said */
		return rc;
	rc = out_open(&out, a->out);
	if (rc == ZAP_OK) {
		if (thunder_write_wav(out.f, &snd, a->th.rate, a->peak) < 0) {
			out_abandon(&out);
			rc = ZAP_EIO;
		} else {
			rc = out_close(&out);
		}
	}
	free(snd.s);
	return rc;
}

/* zap storm (the flashes, or with --frame that frame's include), and
 * zap bolt and zap timeline of a storm file */
static int
run_storm(Args *a)
{
	Storm st;
	Out out;
	Pixel px = {0};
	int rc, frame;

	if (a->seed >= 0 || a->over.has_target || a->over.has_seed_point || a->over.has_ground || a->over.has_up ||
	    a->split > 1 || a->frame_view.x > 0)
		return usage_error("%s", "expected a storm's seed, points and flashes in its file, found --seed, --target, "
		                         "--seed-point, --ground, --scene-up, --split or --frame-view");
	if (strlen(a->prefix) > 17)
		return usage_error("expected a storm's --prefix of at most 17 characters (each flash's is PREFIX_F<k>), "
		                   "found '%s'", a->prefix);
	if (!strcmp(a->cmd, "storm") && a->frame <= 0 && (strcmp(a->out, "-") || a->cam_given || strcmp(a->prefix, "Zap")))
		return usage_error("%s", "expected --frame N with -o, --prefix or camera options (zap storm alone lists the "
		                         "flashes)");
	if ((rc = storm_load(&st, a->spec)) != ZAP_OK)
		return rc;
	if (!strcmp(a->cmd, "thunder")) {
		rc = write_thunder(a, NULL, NULL, &st);
		storm_free(&st);
		return rc;
	}
	if (!strcmp(a->cmd, "timeline") || (!strcmp(a->cmd, "storm") && a->frame <= 0)) {
		if (!strcmp(a->cmd, "timeline"))
			rc = storm_timeline(stdout, &st);
		else
			storm_list(stdout, &st);
		storm_free(&st);
		if (rc == ZAP_OK && fflush(stdout) != 0) {
			warnf("cannot write standard output:");
			rc = ZAP_EIO;
		}
		return rc;
	}
	if (a->frame > st.frames) {
		char buf[160];
		snprintf(buf, sizeof buf, "expected --frame from 1 to %d (the frames of %.80s), found %.0f", st.frames, a->spec,
		         a->frame);
		storm_free(&st);
		return usage_error("%s", buf);
	}
	frame = a->frame > 0 ? (int)a->frame : 1;   /* zap bolt STORM alone: frame 1 */
	if (a->cam_given)
		px.on = 1, px.cam = a->cam;
	rc = out_open(&out, a->out);
	if (rc == ZAP_OK) {
		rc = storm_write_frame(out.f, &st, frame, a->prefix, &px);
		if (rc != ZAP_OK)
			out_abandon(&out);
		else
			rc = out_close(&out);
	}
	storm_free(&st);
	return rc;
}

/* zap model, and zap render of a .soft model */
static int
run_model(Args *a)
{
	Model m;
	Out out;
	int rc = model_load(&m, a->spec);

	if (rc != ZAP_OK)
		return rc;
	if (!strcmp(a->cmd, "render")) {
		rc = write_image(a, ref_render_model(&m, &a->cam));
		model_free(&m);
		return rc;
	}
	rc = out_open(&out, a->out);
	if (rc == ZAP_OK) {
		model_write(out.f, &m, a->prefix, a->bolt_prefix);
		rc = out_close(&out);
	}
	model_free(&m);
	return rc;
}

/* A bolt POV-Ray takes long to parse (about 0.3 s per 10,000 segments)
 * is written, but not silently: the warning names the fields that made it
 * so large. */
#define WARN_SEGMENTS 50000
static void
warn_size(const Bolt *b, const Spec *s)
{
	int main_count = b->nchan > 0 ? b->chan[0].count : 0;

	if (b->nseg <= WARN_SEGMENTS)
		return;
	warnf("warning: %s grows %d segments, %d of them in the main channel (segment_length %g to %g over a drop "
	      "of %g)%s; POV-Ray will take about %.0f s to parse them: longer segments or fewer branches make it smaller",
	      s->file, b->nseg, main_count, s->segment_length.lo, s->segment_length.hi, s->seed_point.y - s->ground,
	      b->nseg - main_count > main_count ? ", the rest in branches (branch_probability, branch_segments, max_depth)"
	                                        : "",
	      b->nseg * 0.3 / 10000);
}

int
main(int argc, char **argv)
{
	Args a = {0};
	int i, rc;
	Spec spec;
	Bolt bolt;
	Out out;

	a.out = "-";
	a.prefix = NULL;
	a.bolt_prefix = "Zap";
	a.seed = -1;
	a.seeds[1] = -1;
	a.ref.channel = a.ref.glow = 1;
	a.ref.glow_colour = vec(-1, -1, -1);
	ref_camera_default(&a.cam, 320, 240);
	a.cam.location = vec(0, 0, -10);
	a.cam.look_at = vec(0, 0, 0);
	a.th.rate = 48000;
	a.peak = 0.9;
	if (argc < 2)
		return usage_error("%s", "missing command");
	a.cmd = argv[1];
	if (!strcmp(a.cmd, "--help") || !strcmp(a.cmd, "-h")) {
		help();
		return ZAP_OK;
	}
	if (!strcmp(a.cmd, "--version")) {
		puts("zap " ZAP_VERSION);
		return ZAP_OK;
	}
	if (!strcmp(a.cmd, "--library")) {
		char lib[4096];

		if ((rc = starter_library(lib, sizeof lib)) == ZAP_OK)
			puts(lib);
		return rc;
	}
	if (!strcmp(a.cmd, "new")) {
		if (argc < 3 || argc > 4 || argv[2][0] == '-' || (argc == 4 && argv[3][0] == '-'))
			return usage_error("%s", "expected zap new NAME [DIR]");
		return starter_new(argv[2], argc == 4 ? argv[3] : ".");
	}
	if (strcmp(a.cmd, "bolt") && strcmp(a.cmd, "stats") && strcmp(a.cmd, "render") &&
	    strcmp(a.cmd, "timeline") && strcmp(a.cmd, "model") && strcmp(a.cmd, "storm") && strcmp(a.cmd, "thunder"))
		return usage_error("unknown command '%s'", a.cmd);
	for (i = 2; i < argc; i++) {
		const char *opt = argv[i];

		if (!strcmp(opt, "--json") && !strcmp(a.cmd, "stats"))
			a.json = 1;
		else if (!strcmp(opt, "--orthographic") && (!strcmp(a.cmd, "render") || !strcmp(a.cmd, "bolt") ||
		                                             !strcmp(a.cmd, "thunder")))
			a.cam.orthographic = a.cam_given = 1;
		else if (!strcmp(opt, "--no-glow") && !strcmp(a.cmd, "render"))
			a.ref.glow = 0;
		else if (!strcmp(opt, "--no-channel") && !strcmp(a.cmd, "render"))
			a.ref.channel = 0;
		else if (!strcmp(opt, "--media") && !strcmp(a.cmd, "render"))
			a.ref.media = 1;
		else if (!strcmp(opt, "--or-silence") && !strcmp(a.cmd, "thunder"))
			a.or_silence = 1;
		else if (opt[0] == '-' && opt[1]) {
			if (i + 1 >= argc)
				return usage_error("option %s needs a value", opt);
			if ((rc = parse_option(&a, opt, argv[++i])) != 0)
				return rc;
		} else if (a.spec)
			return usage_error("unexpected argument '%s'", opt);
		else
			a.spec = opt;
	}
	if (!a.spec)
		return usage_error("%s", "missing SPEC file");
	if (!strcmp(a.cmd, "thunder") && !a.listener_given)
		return usage_error("%s", "expected --listener X,Y,Z (or a camera's --location) for zap thunder, found none");
	if (a.frame_view.x > 0 && a.cam_given)
		return usage_error("%s", "expected --frame-view or camera options, not both");
	if (!a.right_given)
		a.cam.right = vec((double)a.cam.width / a.cam.height, 0, 0);
	ref_camera_handedness(&a.cam);
	if (!a.prefix)
		a.prefix = strcmp(a.cmd, "model") ? "Zap" : "Model";
	if (!strcmp(a.cmd, "model") || (!strcmp(a.cmd, "render") && is_soft(a.spec)))
		return run_model(&a);
	if (!strcmp(a.cmd, "storm") ||
	    ((!strcmp(a.cmd, "bolt") || !strcmp(a.cmd, "timeline") || !strcmp(a.cmd, "thunder")) && is_storm(a.spec)))
		return run_storm(&a);
	rc = spec_load(&spec, a.spec, &a.over);
	if (rc != ZAP_OK)
		return rc;
	if (a.seed >= 0)
		spec.seed = a.seed;
	if (a.ref.glow_colour.x < 0)
		a.ref.glow_colour = spec.glow_colour;
	if (a.frame > spec.frames) {
		char buf[160];
		snprintf(buf, sizeof buf, "expected --frame from 1 to %.0f (the frames of %.80s), found %.0f",
		         spec.frames, a.spec, a.frame);
		spec_free(&spec);
		return usage_error("%s", buf);
	}
	if (a.seeds[1] >= 0 || a.spread > 0) {
		if (a.seeds[1] < 0 || strcmp(a.cmd, "stats") || a.frame > 0) {
			spec_free(&spec);
			return usage_error("%s", "expected --spread with --seeds, and --seeds with zap stats alone");
		}
		rc = stats_strikes(stdout, &spec, a.seeds[0], a.seeds[1], a.spread, a.json);
		spec_free(&spec);
		return rc;
	}
	rc = bolt_grow(&bolt, &spec);
	spec_free(&spec);   /* the terrain: the bolt stands on it now */
	if (rc != ZAP_OK)
		return rc;
	if (!strcmp(a.cmd, "bolt"))
		warn_size(&bolt, &spec);
	if (a.split > 1 && (double)bolt.nseg * a.split > spec.max_segments) {
		char buf[160];
		snprintf(buf, sizeof buf, "expected --split to give at most max_segments = %.0f segments, found %d x %d",
		         spec.max_segments, bolt.nseg, a.split);
		bolt_free(&bolt);
		return usage_error("%s", buf);
	}
	if (a.split > 1 && bolt_split(&bolt, a.split) < 0) {
		warnf("out of memory splitting %d segments %d ways", bolt.nseg, a.split);
		bolt_free(&bolt);
		return ZAP_EIO;
	}
	if (!strcmp(a.cmd, "timeline")) {
		rc = anim_timeline(stdout, &bolt, &spec);
		bolt_free(&bolt);
		if (rc < 0) {
			warnf("out of memory for the timeline's %.0f frames", spec.frames);
			return ZAP_EIO;
		}
		if (fflush(stdout) != 0) {
			warnf("cannot write standard output:");
			return ZAP_EIO;
		}
		return ZAP_OK;
	}
	if (a.frame > 0) {
		Bolt full = bolt;
		rc = anim_frame(&full, &spec, (int)a.frame, &bolt);
		bolt_free(&full);
		if (rc < 0) {
			warnf("out of memory making frame %.0f", a.frame);
			return ZAP_EIO;
		}
	}
	if (!strcmp(a.cmd, "stats")) {
		stats_write(stdout, &bolt, &spec, a.json);
		bolt_free(&bolt);
		if (fflush(stdout) != 0) {
			warnf("cannot write standard output:");
			return ZAP_EIO;
		}
		return ZAP_OK;
	}
	up_turn_bolt(&bolt, &spec);
	if (!strcmp(a.cmd, "thunder")) {
		rc = write_thunder(&a, &bolt, &spec, NULL);
		bolt_free(&bolt);
		return rc;
	}
	if (a.frame_view.x > 0) {
		pixel_frame(&a.px, &bolt, (int)a.frame_view.x, (int)a.frame_view.y, a.frame_view.z, spec.up);
		a.cam = a.px.cam;
	}
	if (!strcmp(a.cmd, "render")) {
		rc = write_render(&a, &bolt, &spec);
		bolt_free(&bolt);
		return rc;
	}
	if (a.cam_given)
		a.px.on = 1, a.px.cam = a.cam;
	rc = out_open(&out, a.out);
	if (rc == ZAP_OK) {
		if (pov_write_bolt(out.f, &bolt, &spec, a.prefix, (int)a.frame, &a.px) < 0) {
			out_abandon(&out);
			rc = ZAP_EIO;
		} else {
			rc = out_close(&out);
		}
	}
	bolt_free(&bolt);
	return rc;
}
