/* The paper's algorithm as a renderer; see ref.h. */
#include <math.h>
#include <pthread.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "media.h"
#include "profile.h"
#include "ref.h"

#define FAR 1e7                  /* a ray is the segment [0, FAR] */

typedef struct {
	Vec lo, hi;
	int left, right;         /* children; leaves have left < 0 */
	int first, count;        /* leaf range in the order array */
} Node;

typedef struct {
	const Bolt *b;
	const Spec *s;
	const RefOptions *o;
	double reach[3], wc[3], nc[3], glow_reach;
	Node *node;
	int nnode;
	int *order;
	Vec *lo, *hi, *mid;
	MediaProfile prof[3];    /* --media: the channel's radial densities */
	int once;                /* glow_sum = channel: balls holds bolt_glow_balls' */
	GlowBalls balls;
} Scene;

void
ref_camera_default(Camera *c, int width, int height)
{
	memset(c, 0, sizeof *c);
	c->location = vec(0, 0, 0);
	c->look_at = vec(0, 0, 1);
	c->right = vec((double)width / height, 0, 0);
	c->up = vec(0, 1, 0);
	c->sky = vec(0, 1, 0);
	c->width = width;
	c->height = height;
}

/* POV-Ray's look_at: direction toward the point, right perpendicular to
 * sky and direction, up perpendicular to both; lengths are kept. */
void
ref_camera_vectors(const Camera *c, Vec *dir, Vec *right, Vec *up)
{
	double rl = vec_len(c->right), ul = vec_len(c->up), dl = 1;

	if (!c->orthographic && c->angle > 0)
		dl = 0.5 * rl / tan(c->angle * 3.14159265358979323846 / 360);
	*dir = vec_scale(vec_unit(vec_sub(c->look_at, c->location)), dl);
	*right = vec_scale(vec_unit(vec_cross(c->sky, *dir)), rl);
	*up = vec_scale(vec_unit(vec_cross(*dir, *right)), ul);
	if (c->mirrored)
		*right = vec_scale(*right, -1);
}

void
ref_camera_handedness(Camera *c)
{
	c->mirrored = !(vec_dot(vec_cross(c->up, vec(0, 0, 1)), c->right) > 0);
}

void
ref_write_pov_camera(FILE *f, const Camera *c)
{
	Vec d, r, u;

	ref_camera_vectors(c, &d, &r, &u);
	/* 17 digits, not the includes' 10 (zprintf): the camera's doubles
	 * exactly, so that POV-Ray's rays are zap render's to the last bit */
	fprintf(f, "camera { %s\n  location <%.17g, %.17g, %.17g>\n", c->orthographic ? "orthographic" : "perspective",
	        c->location.x, c->location.y, c->location.z);
	fprintf(f, "  direction <%.17g, %.17g, %.17g>\n  right <%.17g, %.17g, %.17g>\n  up <%.17g, %.17g, %.17g>\n}\n",
	        d.x, d.y, d.z, r.x, r.y, r.z, u.x, u.y, u.z);
	/* what a scene in fog declares for zap.inc (README, "A bolt in fog") */
	fprintf(f, "#declare Zap_Camera_Location = <%.17g, %.17g, %.17g>;\n", c->location.x, c->location.y,
	        c->location.z);
	if (c->orthographic)
		fprintf(f, "#declare Zap_Camera_Direction = <%.17g, %.17g, %.17g>;\n", d.x, d.y, d.z);
}

/* Closest distance between segment a-b and the ray o + t d, t in [0, FAR]
 * (Ericson, Real-Time Collision Detection, 5.1.9). */
/* POV-Ray's pixel centres: screen x from -1/2 at the left edge, y from
 * +1/2 at the top. */
static void
pixel_ray(const Camera *cam, Vec dir, Vec right, Vec up, int x, int y, Vec *org, Vec *d)
{
	double sx = (x + 0.5) / cam->width - 0.5, sy = 0.5 - (y + 0.5) / cam->height;

	if (cam->orthographic) {
		*org = vec_add(cam->location, vec_add(vec_scale(right, sx), vec_scale(up, sy)));
		*d = vec_unit(dir);
	} else {
		*org = cam->location;
		*d = vec_unit(vec_add(dir, vec_add(vec_scale(right, sx), vec_scale(up, sy))));
	}
}

static double
seg_ray_dist(Vec a, Vec b, Vec o, Vec d, double *at)
{
	Vec d1 = vec_sub(b, a), d2 = vec_scale(d, FAR), r = vec_sub(a, o);
	double A = vec_dot(d1, d1), E = vec_dot(d2, d2), F = vec_dot(d2, r);
	double s, t, C, B, den;

	if (A <= 1e-300) {
		s = 0;
		t = F / E;
		t = t < 0 ? 0 : t > 1 ? 1 : t;
	} else {
		C = vec_dot(d1, r);
		B = vec_dot(d1, d2);
		den = A * E - B * B;
		s = den > 0 ? (B * F - C * E) / den : 0;
		s = s < 0 ? 0 : s > 1 ? 1 : s;
		t = (B * s + F) / E;
		if (t < 0) {
			t = 0;
			s = -C / A;
			s = s < 0 ? 0 : s > 1 ? 1 : s;
		} else if (t > 1) {
			t = 1;
			s = (B - C) / A;
			s = s < 0 ? 0 : s > 1 ? 1 : s;
		}
	}
	*at = t * FAR;
	return vec_len(vec_sub(vec_add(a, vec_scale(d1, s)), vec_add(o, vec_scale(d2, t))));
}

/* The fog's transmittance to distance t along the ray. */
static double
fogged(const Scene *sc, double t)
{
	return sc->o->fog > 0 ? exp(-t / sc->o->fog) : 1;
}

static double
width_scale(const Scene *sc, int i)
{
	return sc->b->seg[i].w.x / sc->s->w.x;
}

/* The farthest a segment's light reaches: the containers' extent. */
static double
reach(const Scene *sc, int i)
{
	double r = 0;
	int c;

	if (sc->o->channel)
		for (c = 0; c < 3; c++)
			r = fmax(r, sc->reach[c] * width_scale(sc, i));
	if (sc->o->glow)
		r = fmax(r, sc->glow_reach);
	return r;
}

static const Vec *sort_mid;
static int sort_axis;

static int
by_mid(const void *pa, const void *pb)
{
	int a = *(const int *)pa, b = *(const int *)pb;
	double x = vec_comp(sort_mid[a], sort_axis), y = vec_comp(sort_mid[b], sort_axis);

	return x < y ? -1 : x > y ? 1 : a - b;
}

static int
build(Scene *sc, int first, int count)
{
	Node *n = &sc->node[sc->nnode];
	int id = sc->nnode++, i, axis, mid;
	Vec lo = sc->lo[sc->order[first]], hi = sc->hi[sc->order[first]];
	double ext[3];

	for (i = first; i < first + count; i++) {
		Vec l = sc->lo[sc->order[i]], h = sc->hi[sc->order[i]];
		lo = vec(fmin(lo.x, l.x), fmin(lo.y, l.y), fmin(lo.z, l.z));
		hi = vec(fmax(hi.x, h.x), fmax(hi.y, h.y), fmax(hi.z, h.z));
	}
	n->lo = lo;
	n->hi = hi;
	n->left = -1;
	n->first = first;
	n->count = count;
	if (count <= 4)
		return id;
	ext[0] = hi.x - lo.x, ext[1] = hi.y - lo.y, ext[2] = hi.z - lo.z;
	axis = ext[0] >= ext[1] && ext[0] >= ext[2] ? 0 : ext[1] >= ext[2] ? 1 : 2;
	/* split at the median, so the tree is log2(n) deep */
	sort_mid = sc->mid;
	sort_axis = axis;
	qsort(sc->order + first, (size_t)count, sizeof *sc->order, by_mid);
	mid = first + count / 2;
	sc->node[id].left = build(sc, first, mid - first);
	sc->node[id].right = build(sc, mid, first + count - mid);
	return id;
}

static int
hits_box(const Node *n, Vec o, Vec inv)
{
	double t0 = 0, t1 = FAR, a, b, tmp;
	int c;

	for (c = 0; c < 3; c++) {
		a = (vec_comp(n->lo, c) - vec_comp(o, c)) * vec_comp(inv, c);
		b = (vec_comp(n->hi, c) - vec_comp(o, c)) * vec_comp(inv, c);
		if (a > b)
			tmp = a, a = b, b = tmp;
		if (isnan(a) || isnan(b)) {
			/* parallel to the slab: inside it or not */
			if (vec_comp(o, c) < vec_comp(n->lo, c) || vec_comp(o, c) > vec_comp(n->hi, c))
				return 0;
			continue;
		}
		t0 = fmax(t0, a);
		t1 = fmin(t1, b);
		if (t0 > t1)
			return 0;
	}
	return 1;
}

/* glow_sum = channel: the glow of the balls (bolt_glow_balls) on segment
 * i: each mass / (W sqrt(pi)) exp(-(d/W)^2) at distance d from the ray,
 * the line integral of its density mass exp(-(r/W)^2) / (pi W^2); with
 * --media, that integral cut at the glow's reach, as the include cuts it. */
static void
ball_glow(const Scene *sc, int i, Vec o, Vec dir, double *px)
{
	const GlowBalls *gb = &sc->balls;
	double W = sc->s->glow_width, glow = 0, d, t, s0 = gb->arc0[i];
	double s1 = s0 + vec_len(vec_sub(sc->b->seg[i].b, sc->b->seg[i].a));
	int k, k0, k1, c;

	bolt_balls_in(gb, sc->b->seg[i].channel, s0, s1, &k0, &k1);
	for (k = k0; k < k1; k++) {
		if (sc->o->media) {
			glow += gb->mass[k] / (W * sqrt(PI)) * media_ball(gb->at[k], W, sc->glow_reach, sc->o->fog, o, dir);
			continue;
		}
		d = seg_ray_dist(gb->at[k], gb->at[k], o, dir, &t);
		glow += d < sc->glow_reach ? gb->mass[k] / (W * sqrt(PI)) * exp(-(d / W) * (d / W)) * fogged(sc, t) : 0;
	}
	for (c = 0; c < 3; c++)
		px[c] += vec_comp(sc->o->glow_colour, c) * glow;
}

/* Eq. (1) + eq. (3) for segment i at distance d from the ray, its
 * closest point t along it; with --media, the line integrals of the
 * densities that stand for them. In fog, each is weighted by the
 * transmittance to where it is emitted. */
static void
shade_segment(const Scene *sc, int i, double d, double t, Vec o, Vec dir, double *px)
{
	const Segment *g = &sc->b->seg[i];
	double W = sc->s->glow_width, glow = -1, fog = sc->o->fog;
	int c;

	for (c = 0; c < 3; c++) {
		double wi = vec_comp(g->w, c);
		if (sc->o->channel && d < sc->reach[c] * width_scale(sc, i))
			px[c] += vec_comp(sc->s->m, c) * bolt_gain(g, sc->s) *
			         (sc->o->media ? media_channel(&sc->prof[c], g->a, g->b, wi, fog, o, dir)
			                       : exp(-pow(d / wi, sc->nc[c])) * fogged(sc, t));
		if (sc->o->glow && !sc->once && d < sc->glow_reach) {
			if (glow < 0)
				glow = sc->o->media ? media_glow(g->a, g->b, W, sc->glow_reach, fog, o, dir)
				                    : exp(-(d / W) * (d / W)) * fogged(sc, t);
			px[c] += vec_comp(sc->o->glow_colour, c) * g->life * glow;
		}
	}
	if (sc->o->glow && sc->once)
		ball_glow(sc, i, o, dir, px);
}

static void
trace(const Scene *sc, Vec o, Vec dir, double *px)
{
	Vec inv = vec(1 / dir.x, 1 / dir.y, 1 / dir.z);
	int stack[128], top = 0, k;

	stack[top++] = 0;
	while (top > 0) {
		const Node *n = &sc->node[stack[--top]];
		if (!hits_box(n, o, inv))
			continue;
		if (n->left >= 0) {
			stack[top++] = n->left;
			stack[top++] = n->right;
			continue;
		}
		for (k = n->first; k < n->first + n->count; k++) {
			int i = sc->order[k];
			double t, dist = seg_ray_dist(sc->b->seg[i].a, sc->b->seg[i].b, o, dir, &t);
			shade_segment(sc, i, dist, t, o, dir, px);
		}
	}
}

/* The rows, taken one at a time by every core: each pixel is its own
 * ray, so the image is the same whatever the cores. */
typedef struct {
	const Scene *sc;
	const Camera *cam;
	Vec dir, right, up;
	float *img;
	int next;
	pthread_mutex_t mu;
} Rows;

static void *
rows_work(void *arg)
{
	Rows *r = arg;
	int x, y, c;

	for (;;) {
		pthread_mutex_lock(&r->mu);
		y = r->next++;
		pthread_mutex_unlock(&r->mu);
		if (y >= r->cam->height)
			return NULL;
		for (x = 0; x < r->cam->width; x++) {
			double px[3] = {0, 0, 0};
			Vec org, d;
			pixel_ray(r->cam, r->dir, r->right, r->up, x, y, &org, &d);
			trace(r->sc, org, d, px);
			for (c = 0; c < 3; c++)
				r->img[((size_t)y * r->cam->width + x) * 3 + c] = (float)px[c];
		}
	}
}

static void
render_rows(const Scene *sc, const Camera *cam, float *img)
{
	pthread_t th[16];
	long cores = sysconf(_SC_NPROCESSORS_ONLN);
	int n = (int)fmin(fmin(cores > 0 ? cores : 1, 16), cam->height), i, made = 0;
	Rows r = {sc, cam, {0, 0, 0}, {0, 0, 0}, {0, 0, 0}, img, 0, PTHREAD_MUTEX_INITIALIZER};

	ref_camera_vectors(cam, &r.dir, &r.right, &r.up);
	for (i = 1; i < n; i++)
		made += pthread_create(&th[made], NULL, rows_work, &r) == 0;
	rows_work(&r);
	for (i = 0; i < made; i++)
		pthread_join(th[i], NULL);
	pthread_mutex_destroy(&r.mu);
}

float *
ref_render(const Bolt *b, const Spec *s, const Camera *cam, const RefOptions *o)
{
	Scene sc;
	float *img;
	int i, c, fail = 0;

	memset(&sc, 0, sizeof sc);
	sc.b = b, sc.s = s, sc.o = o;

	for (c = 0; c < 3; c++) {
		/* the same extent as the media containers' */
		sc.nc[c] = vec_comp(s->n, c);
		sc.wc[c] = vec_comp(s->w, c);
		sc.reach[c] = profile_extent(sc.nc[c]) * sc.wc[c];
	}
	sc.glow_reach = sqrt(log(1 / PROFILE_EPS)) * s->glow_width;
	sc.node = malloc((size_t)(2 * b->nseg) * sizeof *sc.node);
	sc.order = malloc((size_t)b->nseg * sizeof *sc.order);
	sc.lo = malloc((size_t)b->nseg * sizeof(Vec));
	sc.hi = malloc((size_t)b->nseg * sizeof(Vec));
	sc.mid = malloc((size_t)b->nseg * sizeof(Vec));
	img = malloc((size_t)cam->width * cam->height * 3 * sizeof *img);
	sc.once = s->glow_sum == GLOW_CHANNEL;
	fail |= sc.once && bolt_glow_balls(b, s->glow_width, &sc.balls) < 0;
	for (c = 0; c < 3 && o->media; c++)
		fail |= media_profile(&sc.prof[c], sc.nc[c], profile_extent(sc.nc[c])) < 0;
	if (fail || !sc.node || !sc.order || !sc.lo || !sc.hi || !sc.mid || !img) {
		free(img);
		img = NULL;
		goto done;
	}
	for (i = 0; i < b->nseg; i++) {
		Vec a = b->seg[i].a, e = b->seg[i].b;
		double r = reach(&sc, i);
		sc.order[i] = i;
		sc.lo[i] = vec(fmin(a.x, e.x) - r, fmin(a.y, e.y) - r, fmin(a.z, e.z) - r);
		sc.hi[i] = vec(fmax(a.x, e.x) + r, fmax(a.y, e.y) + r, fmax(a.z, e.z) + r);
		sc.mid[i] = vec_scale(vec_add(a, e), 0.5);
	}
	build(&sc, 0, b->nseg);
	render_rows(&sc, cam, img);
done:
	free(sc.node);
	free(sc.order);
	free(sc.lo);
	free(sc.hi);
	free(sc.mid);
	if (sc.once)
		bolt_glow_balls_free(&sc.balls);
	for (c = 0; c < 3; c++)
		media_profile_free(&sc.prof[c]);
	return img;
}

/* Eq. (5)-(6): for each pixel's ray, v_i = c_i F_i at the ray's point
 * closest to primitive i, G = m clamp(max v_i, 0, k). */
float *
ref_render_model(const Model *m, const Camera *cam)
{
	float *img = malloc((size_t)cam->width * cam->height * 3 * sizeof *img);
	Vec dir, right, up;
	int x, y, i;

	if (!img)
		return NULL;
	ref_camera_vectors(cam, &dir, &right, &up);
	for (y = 0; y < cam->height; y++)
		for (x = 0; x < cam->width; x++) {
			double v = -HUGE_VAL;
			float *px = &img[((size_t)y * cam->width + x) * 3];
			Vec org, d;
			pixel_ray(cam, dir, right, up, x, y, &org, &d);
			for (i = 0; i < m->n; i++)
				v = fmax(v, prim_ray_max(&m->prim[i], org, d));
			v = fmin(fmax(v, 0), m->threshold);
			px[0] = (float)(m->glow.x * v);
			px[1] = (float)(m->glow.y * v);
			px[2] = (float)(m->glow.z * v);
		}
	return img;
}

/* PFM: "PF", size, -1 for little-endian, then rows bottom to top. */
void
ref_write_pfm(FILE *f, const float *img, int width, int height)
{
	int y, x, c;

	fprintf(f, "PF\n%d %d\n-1.0\n", width, height);
	for (y = height - 1; y >= 0; y--)
		for (x = 0; x < width; x++)
			for (c = 0; c < 3; c++) {
				float v = img[((size_t)y * width + x) * 3 + c];
				uint32_t u;
				unsigned char le[4];
				memcpy(&u, &v, 4);
				le[0] = (unsigned char)u, le[1] = (unsigned char)(u >> 8);
				le[2] = (unsigned char)(u >> 16), le[3] = (unsigned char)(u >> 24);
				fwrite(le, 1, 4, f);
			}
}
