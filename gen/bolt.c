/* The stepped leader's particle system; see bolt.h. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "bolt.h"
#include "msg.h"
#include "out.h"
#include "rng.h"
#include "solid.h"
#include "up.h"

/* Stream ids: the main channel's path and its branching each have their own,
 * so branch settings never move the main channel; branch k draws its shape
 * from stream 2k+3 and its own branching from 2k+4. */
enum { STREAM_CONNECT = 0, STREAM_MAIN_PATH = 1, STREAM_MAIN_BRANCH = 2 };

typedef struct {
	int parent;        /* segment index */
	int level;
} Pending;

typedef struct {
	Bolt *b;
	const Spec *s;
	Pending *q;
	int nq, capq, headq;
	int failed;        /* 0, or the exit code */
	Vec miss;          /* aim()'s shear: where the main channel's end moves */
	double drop;
	/* keep planes: no segment ends where dot(keep_n[j], p) < keep_h[j],
	 * below the real ground, or out of an intracloud flash's cloud; once
	 * aim()'s shear is known, keep_n is the normal before it, so that the
	 * sheared point stays in */
	int keep;
	Vec keep_n[2];
	double keep_h[2];
	int fade;          /* 1: the main channel thins and dims to its tip */
	int connected;     /* the main channel's segments from here on joined a
	                      conductor (connect) and do not branch; else nseg */
} Grow;

/* p where aim() will put it, and back: the terrain is met where the
 * sheared bolt will stand (the shear moves x and z only) */
static Vec
aimed(const Grow *g, Vec p)
{
	return vec_add(p, vec_scale(g->miss, (g->s->seed_point.y - p.y) / g->drop));
}

static Vec
unaimed(const Grow *g, Vec q)
{
	return vec_sub(q, vec_scale(g->miss, (g->s->seed_point.y - q.y) / g->drop));
}

/* The ground's height under p: the plane, or the terrain above it. */
static double
ground_under(const Grow *g, Vec p)
{
	Vec q = aimed(g, p);
	double y;

	if (g->s->has_terrain && terrain_below(&g->s->terrain, q.x, q.z, &y) && y > g->s->ground)
		return y;
	return g->s->ground;
}

/* Room for need items, doubling, but never past most (> 0). */
static int
grow_array(void **p, int *cap, int need, int most, size_t size)
{
	void *np;
	int nc;

	if (need <= *cap)
		return 0;
	nc = *cap ? *cap : 256;
	while (nc < need)
		nc = nc > most / 2 ? most : nc * 2;
	nc = nc < need ? need : nc;
	/* not realloc: the hint must come before the copy faults pages in */
	np = malloc((size_t)nc * size);
	if (!np)
		return -1;
	mem_huge(np, (size_t)nc * size);
	if (*cap)
		memcpy(np, *p, (size_t)*cap * size);
	free(*p);
	*p = np;
	*cap = nc;
	return 0;
}

/* An orthonormal pair perpendicular to unit d, the same for the same d. */
void
bolt_frame(Vec d, Vec *u, Vec *v)
{
	Vec helper = fabs(d.x) < 0.6 ? vec(1, 0, 0) : vec(0, 0, 1);

	*u = vec_unit(vec_cross(d, helper));
	*v = vec_cross(d, *u);
}

/* Section 3: branching is more frequent near the ground.
 * p(t) = p0 (1 + growth t), t the fraction of the drop from the seed point
 * to ground zero already made at height y, clamped to [0, 1]. */
double
bolt_branch_p(const Spec *s, double y)
{
	double t = (s->seed_point.y - y) / (s->seed_point.y - s->target.y), p;

	t = t < 0 ? 0 : t > 1 ? 1 : t;
	p = s->branch_probability * (1 + s->branch_growth * t);
	return p > 1 ? 1 : p;
}

/* A branch may leave a point no lower than landing above the ground. */
static int
may_branch(const Grow *g, Vec p)
{
	return p.y - ground_under(g, p) >= g->s->landing;
}

/* A flat bolt turns only in the plane z = const: its one perpendicular. */
static void
flat_frame(Vec d, Vec *u, Vec *v)
{
	*u = vec_unit(vec_cross(vec(0, 0, 1), d));
	*v = vec(0, 0, 0);
}

/* Section 3: a non-seed segment is the channel's seed direction rotated by
 * +-alpha in two orthogonal planes, alpha ~ NORMAL{mean, sd} each time (a
 * flat bolt draws both and uses the first). */
static Vec
twist(Rng *r, const Spec *s, Vec dir)
{
	double a1 = rng_sign(r) * rng_normal(r, s->twist_mean, s->twist_sd);
	double a2 = rng_sign(r) * rng_normal(r, s->twist_mean, s->twist_sd);
	Vec u, v, d1;

	if (s->flat) {
		flat_frame(dir, &u, &v);
		a2 = 0;
	} else {
		bolt_frame(dir, &u, &v);
	}
	d1 = vec_add(vec_scale(dir, cos(a1)), vec_scale(u, sin(a1)));
	return vec_add(vec_scale(d1, cos(a2)), vec_scale(v, sin(a2)));
}

/* The twist rule at several scales (twist_scales, an extension): the
 * direction a segment is twisted from is itself twisted from a coarser one,
 * renewed every 4 segments or so, that one from one renewed every 16, and
 * so on up to the channel's seed direction; a renewal renews every finer
 * scale. With no scales this is the paper's rule, draw for draw. */
#define MAX_SCALES 12

typedef struct {
	Vec dir[MAX_SCALES + 2];   /* dir[j] held about 4^j segments; dir[scales + 1] the seed's */
	long left[MAX_SCALES + 1];
	int scales;
} Walk;

static void
walk_init(Walk *w, const Spec *s, Vec seed_dir)
{
	memset(w, 0, sizeof *w);
	w->scales = (int)s->twist_scales;
	w->dir[w->scales + 1] = seed_dir;
}

static Vec
walk_step(Walk *w, Rng *r, const Spec *s)
{
	int j, k;

	for (j = w->scales; j >= 1; j--)
		if (w->left[j] == 0) {
			for (k = j; k >= 1; k--) {
				long hold = 1L << (2 * k);
				w->dir[k] = twist(r, s, w->dir[k + 1]);
				w->left[k] = rng_int(r, hold / 2, hold + hold / 2);
			}
			break;
		}
	for (j = 1; j <= w->scales; j++)
		w->left[j]--;
	return twist(r, s, w->dir[1]);
}

/* level: the branch level growing, 0 for the main channel; more: the
 * segments about to be added */
static int
limit_reached(Grow *g, int level, int more)
{
	const Spec *s = g->s;

	if (g->b->nseg + more <= s->max_segments)
		return 0;
	if (level == 0)
		locf(s->file, s->limit_line, s->limit_col,
		     "expected a main channel within max_segments = %.0f, found it longer: "
		     "raise segment_length or max_segments, or lower twist", s->max_segments);
	else
		locf(s->file, s->limit_line, s->limit_col,
		     "expected at most max_segments = %.0f segments, found more at branch level %d: "
		     "lower branch_probability, branch_growth or max_depth, or raise max_segments",
		     s->max_segments, level);
	g->failed = ZAP_EINPUT;
	return 1;
}

/* Append a segment from a along dir; clip it to the plane y = floor, or
 * with on_terrain to the terrain, and return 1 if it reaches either. A
 * bolt grown turned keeps off the real ground (and an intracloud one in
 * its cloud): a step of its main channel or a branch's first that would
 * cross a keep plane is mirrored in it, as a leader turns off a surface; a
 * later step of a branch ends the branch there instead (2, nothing
 * appended), rather than crawl along it. */
static int
add_segment(Grow *g, Segment *proto, Vec a, Vec dir, double len, double floor_y, int on_terrain)
{
	Bolt *b = g->b;
	Segment *sg;
	int hit = 0, j;
	double u;

	for (j = 0; j < g->keep; j++) {
		Vec n = g->keep_n[j];
		if (vec_dot(n, vec_add(a, vec_scale(dir, len))) < g->keep_h[j] && vec_dot(dir, n) < 0) {
			if (proto->level > 0 && proto->pos > 0)
				return 2;
			dir = vec_sub(dir, vec_scale(n, 2 * vec_dot(dir, n) / vec_dot(n, n)));
		}
	}
	if (grow_array((void **)&b->seg, &b->capseg, b->nseg + 1, (int)g->s->max_segments, sizeof *b->seg) < 0) {
		warnf("out of memory at %d segments", b->nseg);
		g->failed = ZAP_EIO;
		return -1;
	}
	sg = &b->seg[b->nseg++];
	*sg = *proto;
	sg->a = a;
	sg->b = vec_add(a, vec_scale(dir, len));
	if (on_terrain && g->s->has_terrain &&
	    terrain_hit(&g->s->terrain, aimed(g, a), aimed(g, sg->b), &u) &&
	    (sg->b.y > floor_y || u < (a.y - floor_y) / (a.y - sg->b.y))) {
		sg->b = vec_add(a, vec_scale(vec_sub(sg->b, a), u));
		hit = 1;
	} else if (sg->b.y <= floor_y) {
		double t = (a.y - floor_y) / (a.y - sg->b.y);
		sg->b = vec_add(a, vec_scale(vec_sub(sg->b, a), t));
		sg->b.y = floor_y;
		hit = 1;
	}
	return hit;
}

/* Conductors and obstacles (solid.h). A step from a along d that would
 * meet a solid turns to slide past it: its part into the solid's
 * supporting plane at the point nearest a is taken out, what is left made
 * a unit again and a tenth outward put in, so that for a convex solid the
 * step stays on a's side of the plane, clear of it (a flat bolt slides in
 * its plane). Returns -1 if d met none, -2 if turned clear of them, or
 * a solid still met if no turn clears them all in eight rounds. */
static int
go_round(const Spec *s, Vec a, Vec *d, double len)
{
	int round, k;

	for (round = 0; round <= 8; round++) {
		int met = -1;
		for (k = 0; k < s->nsolid; k++) {
			Vec n, t, u, v;
			if (!solid_hits(&s->solid[k], a, vec_add(a, vec_scale(*d, len))))
				continue;
			met = k;
			n = vec_sub(a, solid_nearest(&s->solid[k], a));
			if (s->flat)
				n.z = 0;
			if (round == 8 || !(vec_len(n) > 0))
				return k;
			/* along the plane at full length, so that a step that
			 * meets a roof head on slides rather than bounces */
			n = vec_unit(n);
			t = vec_sub(*d, vec_scale(n, fmin(vec_dot(*d, n), 0)));
			if (vec_len(t) < 1e-6) {
				bolt_frame(n, &u, &v);
				t = s->flat ? vec(-n.y, n.x, 0) : u;
			}
			*d = vec_unit(vec_add(vec_unit(t), vec_scale(n, 0.1)));
		}
		if (met < 0)
			return round > 0 ? -2 : -1;
	}
	return -1;
}

/* How far a tip may go before a solid can matter: the distance of the
 * nearest from where it was measured (less r for a conductor), less the
 * tip's distance from there since; each distance is 1-Lipschitz. A step
 * of len from a that stays inside needs no test of any solid, as most
 * steps away from them do. Returns the room left at a (at least
 * the distance to the nearest), measured afresh where len does not fit. */
typedef struct {
	Vec at;
	double room;
	int set;
} Room;

static double
room_at(const Spec *s, Room *m, Vec a, double len, double r)
{
	int k;

	if (m->set && vec_len(vec_sub(a, m->at)) + len < m->room)
		return m->room - vec_len(vec_sub(a, m->at));
	m->at = a, m->set = 1, m->room = INFINITY;
	for (k = 0; k < s->nsolid; k++)
		m->room = fmin(m->room, solid_dist(&s->solid[k], a) - (s->solid[k].conductor ? r : 0));
	return m->room;
}

/* A channel's step from a along *d of len past the solids (go_round),
 * keeping the way it slides past one (*slide) until it is clear of them
 * all, so that a leader that meets a roof head on runs off one side of it
 * rather than wander over it; r is the room kept from conductors (the
 * striking distance). *clear: no solid is near. Returns go_round's -2 or
 * a solid it could not clear, else -1. */
static int
steer(const Spec *s, Room *room, Vec *slide, Vec a, Vec *d, double len, double r, int *clear)
{
	double left = room_at(s, room, a, len, r);
	int k;

	*clear = len < left;
	if (left > 4 * len)
		*slide = vec(0, 0, 0);
	if (*clear)
		return -1;
	if (vec_len(*slide) > 0)
		*d = vec_unit(vec_add(*d, vec_scale(*slide, 2)));
	k = go_round(s, a, d, len);
	if (k == -2)
		*slide = *d;
	return k;
}

/* The first point of a-b within r of the ground or of a conductor. The
 * distances are 1-Lipschitz, so a step of the nearest one less r cannot
 * pass one (sphere tracing). Sets *t, its fraction of the way; returns
 * the solid's index, -2 for the ground, -1 for neither. */
static int
first_within(const Grow *g, Vec a, Vec b, double r, double *t)
{
	const Spec *s = g->s;
	double L = vec_len(vec_sub(b, a)), u = 0;
	int it, k;

	for (it = 0; it < 100000; it++) {
		Vec p = vec_add(a, vec_scale(vec_sub(b, a), u));
		double m = p.y - ground_under(g, p);
		int who = -2;
		for (k = 0; k < s->nsolid; k++)
			if (s->solid[k].conductor && solid_dist(&s->solid[k], p) < m)
				m = solid_dist(&s->solid[k], p), who = k;
		if (m - r <= 1e-9 * fmax(r, 1)) {
			*t = u;
			return who;
		}
		if (!(L > 0))
			return -1;
		u += (m - r) / L;
		if (u > 1)
			return -1;
	}
	return -1;
}

/* The strike point on conductor c for a tip at T: its point nearest T;
 * for a flat bolt a point of it in the bolt's plane, by alternating
 * projections onto the solid and the plane (both convex). 0 where the
 * solid does not reach the plane. */
static int
strike_at(const Spec *s, const Solid *c, Vec T, Vec *S)
{
	Vec p = solid_nearest(c, T);
	int i;

	for (i = 0; s->flat && i < 200 && fabs(p.z - T.z) > 1e-12 * fmax(1, fabs(T.z)); i++)
		p = solid_nearest(c, vec(p.x, p.y, T.z));
	if (s->flat) {
		p.z = T.z;
		if (solid_dist(c, p) > 1e-9 * fmax(1, vec_len(p)))
			return 0;
	}
	*S = p;
	return 1;
}

/* n steps from p[0] to to: the spec's twist about the way, of equal
 * lengths, bent in proportion along the walk to end on it. */
static void
walk_to(const Spec *s, Rng *r, Vec *p, Vec to, int n)
{
	Vec way = vec_unit(vec_sub(to, p[0])), miss;
	double len = vec_len(vec_sub(to, p[0])) / n;
	int i;

	for (i = 1; i <= n; i++)
		p[i] = vec_add(p[i - 1], vec_scale(twist(r, s, way), len));
	miss = vec_sub(to, p[n]);
	for (i = 1; i <= n; i++)
		p[i] = vec_add(p[i], vec_scale(miss, (double)i / n));
}

/* The leader's tip T within the striking distance of conductor k, S its
 * point nearest T: an upward connecting leader grows from S, and the two
 * meet at J, as many steps of the spec's mean length from each (walk_to).
 * The main channel goes on from T to J, then down the upward leader to
 * S, its ages growing along it as the animation needs. Returns 0; 1 if a
 * step would meet a solid (the capture waits: the leader goes on); -1
 * out of memory or past max_segments. */
static int
connect(Grow *g, Segment *proto, Vec T, Vec S, int k)
{
	const Spec *s = g->s;
	double mean = (s->segment_length.lo + s->segment_length.hi) / 2;
	int n = (int)ceil(vec_len(vec_sub(S, T)) / mean), n1, n2, i, j, clear = 1;
	Vec *p, *q, J;
	Rng r;

	n = n < 2 ? 2 : n;
	if (limit_reached(g, 0, n))
		return -1;
	n1 = (n + 1) / 2, n2 = n - n1;
	J = vec_add(T, vec_scale(vec_sub(S, T), (double)n1 / n));
	p = malloc((size_t)(n + 2) * sizeof *p);
	if (!p || grow_array((void **)&g->b->seg, &g->b->capseg, g->b->nseg + n, (int)s->max_segments,
	                     sizeof *g->b->seg) < 0) {
		free(p);
		warnf("out of memory joining a conductor");
		g->failed = ZAP_EIO;
		return -1;
	}
	q = p + n1 + 1;
	rng_init(&r, (uint64_t)s->seed, STREAM_CONNECT);
	p[0] = T, q[0] = S;
	walk_to(s, &r, p, J, n1);
	walk_to(s, &r, q, J, n2);
	/* a walk low over the ground (to a target on it) keeps above it */
	for (i = 1; i < n1; i++)
		p[i].y = fmax(p[i].y, ground_under(g, p[i]));
	for (i = 1; i < n2; i++)
		q[i].y = fmax(q[i].y, ground_under(g, q[i]));
	for (i = 0; i < n1 && clear; i++)
		for (j = 0; j < s->nsolid; j++)
			clear &= !solid_hits(&s->solid[j], p[i], p[i + 1]);
	for (i = 0; i < n2 && clear; i++)
		for (j = 0; j < s->nsolid; j++)
			clear &= (i == 0 && j == k) || !solid_hits(&s->solid[j], q[i], q[i + 1]);
	if (clear) {
		g->connected = g->b->nseg;
		for (i = 0; i < n; i++) {
			Segment *sg = &g->b->seg[g->b->nseg++];
			*sg = *proto;
			sg->a = i < n1 ? p[i] : q[n - i];
			sg->b = i < n1 ? p[i + 1] : q[n - i - 1];
			proto->parent = g->b->nseg - 1;
			proto->pos++;
			proto->age++;
		}
	}
	free(p);
	return !clear;
}

static int
new_channel(Grow *g, Vec dir, int parent, double angle)
{
	Bolt *b = g->b;
	Channel *c;

	if (grow_array((void **)&b->chan, &b->capchan, b->nchan + 1, (int)g->s->max_segments, sizeof *b->chan) < 0) {
		warnf("out of memory at %d channels", b->nchan);
		g->failed = ZAP_EIO;
		return -1;
	}
	c = &b->chan[b->nchan];
	c->dir = dir;
	c->first = b->nseg;
	c->count = 0;
	c->parent = parent;
	c->angle = angle;
	return b->nchan++;
}

static void
queue_branch(Grow *g, int parent, int level)
{
	if (grow_array((void **)&g->q, &g->capq, g->nq + 1, (int)g->s->max_segments, sizeof *g->q) < 0) {
		warnf("out of memory queueing branches");
		g->failed = ZAP_EIO;
		return;
	}
	g->q[g->nq].parent = parent;
	g->q[g->nq].level = level;
	g->nq++;
}

/* d turned as the turn that takes unit u to unit v turns u (Rodrigues',
 * about u x v; half a turn about a normal of u when v is -u). */
static Vec
turn_as(Vec d, Vec u, Vec v)
{
	Vec k = vec_cross(u, v), p, q;
	double sn = vec_len(k), c = vec_dot(u, v);

	if (!(sn > 1e-12)) {
		if (c > 0)
			return d;
		bolt_frame(u, &p, &q);
		return vec_sub(vec_scale(p, 2 * vec_dot(p, d)), d);
	}
	k = vec_scale(k, 1 / sn);
	return vec_add(vec_add(vec_scale(d, c), vec_scale(vec_cross(k, d), sn)), vec_scale(k, vec_dot(k, d) * (1 - c)));
}

/* A target among solids (Strike points): the conductor it stands on
 * (counted as P_Struck counts) and that solid's index, or -1 and -1. */
static int
target_on(const Spec *s, int *solid)
{
	int k, c = -1;

	*solid = -1;
	for (k = 0; k < s->nsolid; k++) {
		c += s->solid[k].conductor && !s->solid[k].more;
		if (s->solid[k].conductor && fabs(solid_dist(&s->solid[k], s->target)) <= SOLID_ON * solid_size(&s->solid[k])) {
			*solid = k;
			return c;
		}
	}
	return -1;
}

/* The leader's tip a joins the target (connect): 0 joined, 1 not (a
 * solid is in the way: it goes on), -1 failed (said). */
static int
home_join(Grow *g, Segment *proto, Vec a)
{
	int held, c = target_on(g->s, &held), rc = connect(g, proto, a, g->s->target, held);

	if (rc == 0)
		g->b->struck = c;
	return rc;
}

static void
grow_main(Grow *g)
{
	const Spec *s = g->s;
	Vec dir = vec_unit(vec_sub(s->target, s->seed_point)), a = s->seed_point, d = dir;
	Segment proto = {0};
	Walk wk;
	Rng r;
	int ch, hit = 0, ground = 0, k, n, clear = 1, rc;
	double reach = 0, t, mean = (s->segment_length.lo + s->segment_length.hi) / 2;
	Room room = {{0, 0, 0}, 0, 0};
	Vec slide = {0, 0, 0};

	/* among solids: the striking distance of the conductors, unless a
	 * target wins */
	for (k = 0; k < s->nsolid && reach == 0 && !s->home; k++)
		reach = s->solid[k].conductor ? solid_striking_distance(s->peak_current, s->metres_per_unit) : 0;
	rng_init(&r, (uint64_t)s->seed, STREAM_MAIN_PATH);
	walk_init(&wk, s, dir);
	ch = new_channel(g, dir, -1, 0);
	if (ch < 0)
		return;
	proto.w = s->w;
	proto.life = 1;
	proto.bright = 1;
	proto.parent = -1;
	proto.channel = ch;
	while (!hit) {
		double len = rng_range(&r, s->segment_length.lo, s->segment_length.hi);

		if (limit_reached(g, 0, 1))
			return;
		if (proto.pos > 0)
			d = walk_step(&wk, &r, s);
		if (s->home) {
			/* within three mean steps the target joins it as a
			 * conductor would (connect); farther, the walk is turned
			 * from the seed's way to the way to the target */
			Vec to = vec_sub(s->target, a);
			double D = vec_len(to);
			if (D <= 3 * mean && (rc = home_join(g, &proto, a)) <= 0) {
				if (rc < 0)
					return;
				break;
			}
			if (D > 0)
				d = turn_as(d, dir, vec_scale(to, 1 / D));
		}
		if (s->nsolid > 0 && (k = steer(s, &room, &slide, a, &d, len, reach, &clear)) >= 0) {
			locf(s->file, s->solid[k].line, s->solid[k].col,
			     "expected the leader to find its way round this %s, found it trapped at <%g, %g, %g>: "
			     "move the conductors and obstacles apart, or try another seed",
			     s->solid[k].conductor ? "conductor" : "obstacle", a.x, a.y, a.z);
			g->failed = ZAP_EINPUT;
			return;
		}
		if (g->fade) {
			/* cloud-to-air: w and l fall linearly to a tenth at the
			 * tip, the fraction t of the way made */
			double t = fmin(fmax((s->seed_point.y - a.y) / (s->seed_point.y - s->target.y), 0), 1);
			proto.w = vec_scale(s->w, 1 - 0.9 * t);
			proto.life = 1 - 0.9 * t;
		}
		/* homing, a step that would reach the ground short of the
		 * target joins it from here instead, if it can */
		if (s->home && a.y + d.y * len <= ground_under(g, vec_add(a, vec_scale(d, len))) &&
		    (rc = home_join(g, &proto, a)) <= 0) {
			if (rc < 0)
				return;
			break;
		}
		/* aimed, the main channel ends where its shear puts it on the
		 * target; otherwise (homing too, short of it) on the terrain, or
		 * the plane beyond it */
		hit = add_segment(g, &proto, a, d, len,
		                  s->home ? fmin(s->ground, s->target.y) : s->has_terrain && !s->aim ? s->ground : s->target.y,
		                  !s->aim);
		if (hit < 0)
			return;
		n = g->b->nseg;
		/* the striking distance: the ground or a conductor, whichever
		 * the tip comes within first (the electrogeometric model) */
		if (reach > 0 && !ground && (!clear || a.y - ground_under(g, a) <= reach + len) &&
		    (k = first_within(g, a, g->b->seg[n - 1].b, reach, &t)) != -1) {
			Segment *sg = &g->b->seg[n - 1];
			Vec T = vec_add(a, vec_scale(vec_sub(sg->b, a), t)), end = sg->b, S;
			double L = vec_len(vec_sub(end, a));
			int rc;
			ground = k == -2;
			if (!ground && strike_at(s, &s->solid[k], T, &S)) {
				/* the segment cut at T, or dropped where T is its start */
				if (t * L < 1e-9 * fmax(L, 1))
					g->b->nseg--, T = a;
				else
					sg->b = T;
				proto.parent = g->b->nseg - 1;
				rc = connect(g, &proto, T, S, k);
				if (rc < 0)
					return;
				if (rc == 0) {
					/* the conductor's item: a model's primitives are one */
					int c;
					for (c = 0, g->b->struck = -1; c <= k; c++)
						g->b->struck += s->solid[c].conductor && !s->solid[c].more;
					break;
				}
				g->b->nseg = n, g->b->seg[n - 1].b = end;
			}
		}
		a = g->b->seg[g->b->nseg - 1].b;
		proto.parent = g->b->nseg - 1;
		proto.pos++;
		proto.age++;
		if (hit && s->home) {
			locf(s->file, s->target_line, s->target_col,
			     "expected the leader to reach the target past the conductors and obstacles, found it at the "
			     "ground at <%g, %g, %g>: move the target or the solids, or try another seed", a.x, a.y, a.z);
			g->failed = ZAP_EINPUT;
			return;
		}
	}
	g->b->chan[ch].count = g->b->nseg - g->b->chan[ch].first;
}

typedef struct {
	double key;
	int seg;
} Pick;

/* largest key first; ties (all but impossible) by position */
static int
pick_key_cmp(const void *pa, const void *pb)
{
	const Pick *x = pa, *y = pb;

	if (x->key != y->key)
		return x->key > y->key ? -1 : 1;
	return x->seg - y->seg;
}

static int
pick_seg_cmp(const void *pa, const void *pb)
{
	return ((const Pick *)pa)->seg - ((const Pick *)pb)->seg;
}

/* Which main-channel segments branch. The paper's way is a coin per segment
 * with p(t); "controlled" fixes the count to round(E) + {-1, 0, 1}, E the
 * expected count, and places the branches by weighted sampling without
 * replacement (Efraimidis-Spirakis keys log(u)/p) from the same p(t). */
static void
branch_main(Grow *g)
{
	const Spec *s = g->s;
	const Channel *c = &g->b->chan[0];
	int eligible = g->connected >= 0 ? g->connected - c->first : c->count - 1, i, n, npos = 0;
	Pick *pk;
	Rng r;

	rng_init(&r, (uint64_t)s->seed, STREAM_MAIN_BRANCH);
	g->b->expected_branches = 0;
	for (i = 0; i < eligible; i++)
		g->b->expected_branches += bolt_branch_p(s, g->b->seg[c->first + i].b.y);
	if (s->max_depth < 1)
		return;
	if (s->branching == BRANCH_RANDOM) {
		for (i = 0; i < eligible; i++)
			if (rng_uniform(&r) < bolt_branch_p(s, g->b->seg[c->first + i].b.y) &&
			    may_branch(g, g->b->seg[c->first + i].b))
				queue_branch(g, c->first + i, 1);
		return;
	}
	pk = malloc((size_t)(eligible > 0 ? eligible : 1) * sizeof *pk);
	if (!pk) {
		warnf("out of memory placing branches");
		g->failed = ZAP_EIO;
		return;
	}
	for (i = 0; i < eligible; i++) {
		double p = bolt_branch_p(s, g->b->seg[c->first + i].b.y);
		double u = 1.0 - rng_uniform(&r);
		if (p > 0 && may_branch(g, g->b->seg[c->first + i].b)) {
			pk[npos].key = log(u) / p;
			pk[npos].seg = c->first + i;
			npos++;
		}
	}
	n = (int)floor(g->b->expected_branches + 0.5) + (int)rng_int(&r, -1, 1);
	n = n < 0 ? 0 : n > npos ? npos : n;
	qsort(pk, (size_t)npos, sizeof *pk, pick_key_cmp);
	/* queue in order along the channel, as the coin would */
	qsort(pk, (size_t)n, sizeof *pk, pick_seg_cmp);
	for (i = 0; i < n; i++)
		queue_branch(g, pk[i].seg, 1);
	free(pk);
}

/* Section 4's rules: a primary branch seed takes w = c w_parent, deeper
 * seeds w = w_parent; every seed l = c^2 l_parent; later segments 0.95 of
 * their predecessor's w and l. */
static void
grow_branch(Grow *g, const Pending *pd)
{
	const Spec *s = g->s;
	Segment parent = g->b->seg[pd->parent], proto = {0};
	Vec pdir = vec_unit(vec_sub(parent.b, parent.a)), u, v, dir, a = parent.b, d;
	int k = g->b->nchan, ch, count, j, hit = 0, o;
	double beta, phi, c;
	Walk wk;
	Rng r, rb;
	Room room = {{0, 0, 0}, 0, 0};
	Vec slide = {0, 0, 0};

	rng_init(&r, (uint64_t)s->seed, 2 * (uint64_t)k + 3);
	rng_init(&rb, (uint64_t)s->seed, 2 * (uint64_t)k + 4);
	count = (int)rng_int(&r, (long)s->branch_segments.lo, (long)s->branch_segments.hi);
	beta = rng_range(&r, s->branch_angle.lo, s->branch_angle.hi);
	phi = rng_range(&r, 0, 6.283185307179586);
	c = rng_range(&r, s->branch_width.lo, s->branch_width.hi);
	if (s->flat) {
		flat_frame(pdir, &u, &v);
		phi = phi < 3.141592653589793 ? 0 : 3.141592653589793;
	} else {
		bolt_frame(pdir, &u, &v);
	}
	dir = vec_add(vec_scale(pdir, cos(beta)),
	              vec_scale(vec_add(vec_scale(u, cos(phi)), vec_scale(v, sin(phi))), sin(beta)));
	ch = new_channel(g, dir, pd->parent, beta);
	if (ch < 0)
		return;
	walk_init(&wk, s, dir);
	proto.w = pd->level == 1 ? vec_scale(parent.w, c) : parent.w;
	proto.life = c * c * parent.life;
	proto.bright = 1;
	proto.level = pd->level;
	proto.parent = pd->parent;
	proto.age = parent.age + 1;
	proto.channel = ch;
	for (j = 0; j < count && !hit; j++) {
		double len = rng_range(&r, s->segment_length.lo, s->segment_length.hi);

		if (limit_reached(g, pd->level, 1))
			return;
		d = j == 0 ? dir : walk_step(&wk, &r, s);
		if (s->nsolid > 0 && steer(s, &room, &slide, a, &d, len, 0, &o) >= 0)
			break;   /* no way round: the branch ends */
		if (j > 0) {
			proto.w = vec_scale(proto.w, 0.95);
			proto.life *= 0.95;
		}
		hit = add_segment(g, &proto, a, d, len, s->ground, 1);
		if (hit < 0)
			return;
		if (hit == 2)
			break;
		if (!hit && !may_branch(g, g->b->seg[g->b->nseg - 1].b)) {
			/* landing: a branch this near the ground reaches it here;
			 * on a terrain, straight down where the bolt will stand */
			Segment *sg = &g->b->seg[g->b->nseg - 1];
			Vec was = sg->b;
			if (s->has_terrain) {
				Vec q = aimed(g, sg->b);
				q.y = ground_under(g, sg->b);
				sg->b = unaimed(g, q);
			} else {
				sg->b.y = s->ground;
			}
			hit = 1;
			/* not through a solid: the branch ends above it */
			for (o = 0; o < s->nsolid; o++)
				if (solid_hits(&s->solid[o], sg->a, sg->b)) {
					sg->b = was;
					break;
				}
		}
		a = g->b->seg[g->b->nseg - 1].b;
		proto.parent = g->b->nseg - 1;
		proto.pos++;
		proto.age++;
	}
	g->b->chan[ch].count = g->b->nseg - g->b->chan[ch].first;
	if (g->b->chan[ch].count == 0) {
		g->b->nchan--;   /* no way round from its first step: no branch */
		return;
	}
	if (pd->level >= s->max_depth)
		return;
	/* a channel's last segment does not branch: it is a tip */
	for (j = g->b->chan[ch].first; j < g->b->nseg - 1; j++)
		if (rng_uniform(&rb) < bolt_branch_p(s, g->b->seg[j].b.y) && may_branch(g, g->b->seg[j].b))
			queue_branch(g, j, pd->level + 1);
}

void
bolt_bounds(Bolt *b)
{
	int i;

	b->lo = b->hi = b->seg[0].a;
	for (i = 0; i < b->nseg; i++) {
		b->lo = vec_min(b->lo, vec_min(b->seg[i].a, b->seg[i].b));
		b->hi = vec_max(b->hi, vec_max(b->seg[i].a, b->seg[i].b));
	}
}

/* A given target is hit: the whole bolt is sheared sideways, in proportion
 * to the height fallen from the seed point, until the main channel's end
 * lies on the target. The branches move with the points they leave from. */
static void
aim(Bolt *b, const Grow *g)
{
	int i;

	for (i = 0; i < b->nseg; i++) {
		b->seg[i].a = aimed(g, b->seg[i].a);
		b->seg[i].b = aimed(g, b->seg[i].b);
	}
}

/* Aimed at a target on a terrain, the main channel ends where it first
 * meets the terrain, sheared: short of the target when a slope or a ridge
 * stands in its way. */
static void
stop_main(Grow *g)
{
	Bolt *b = g->b;
	int i, n = b->chan[0].count;
	double u;

	for (i = 0; i < n; i++) {
		Segment *sg = &b->seg[i];
		if (terrain_hit(&g->s->terrain, aimed(g, sg->a), aimed(g, sg->b), &u) && !(i == n - 1 && u > 1 - 1e-9)) {
			sg->b = vec_add(sg->a, vec_scale(vec_sub(sg->b, sg->a), u));
			b->nseg = b->chan[0].count = i + 1;
			return;
		}
	}
}

static int grow(Bolt *b, const Spec *s, const Grow *how);

/* y mirrored into [lo, hi] (hi may be infinite), as often as it takes. The
 * main channel's steps keep off the planes before aim()'s shear, which
 * can move its points across them by as much as its miss: every point is
 * mirrored back, a continuous map, so joints stay joined. */
static double
fold(double y, double lo, double hi)
{
	double span = 2 * (hi - lo), u;

	if (y >= lo && y <= hi)
		return y;
	if (!isfinite(hi))
		return 2 * lo - y;
	u = fmod(y - lo, span);
	u = u < 0 ? u + span : u;
	return lo + (u <= span / 2 ? u : span - u);
}

/* A kind that is not cloud-to-ground grows as one in a frame whose down
 * is the way from seed_point to target (the seed at the origin, the target
 * on the plane the main channel stops at), kept off the real ground, and
 * is turned back: the paper's rules hold along the flash's own way. */
static int
grow_turned(Bolt *b, const Spec *s)
{
	Vec way = vec_sub(s->target, s->seed_point);
	double L = vec_len(way);
	Turn t = up_turn(vec_scale(way, -1 / L));
	Spec gs = *s;
	Grow how = {0};
	int rc, i, cloud = s->type == TYPE_INTRACLOUD;
	double lo = cloud ? s->cloud_base : s->ground, hi = cloud ? s->cloud_top : INFINITY;

	gs.seed_point = vec(0, 0, 0);
	gs.target = vec(0, -L, 0);
	gs.ground = -L;
	gs.landing = 0;
	gs.has_terrain = 0;
	gs.aim = 1;
	how.keep = 1;
	how.keep_n[0] = up_undo(&t, vec(0, 1, 0));
	how.keep_h[0] = (s->type == TYPE_INTRACLOUD ? s->cloud_base : s->ground) - s->seed_point.y;
	if (s->type == TYPE_INTRACLOUD) {
		how.keep = 2;
		how.keep_n[1] = vec_scale(how.keep_n[0], -1);
		how.keep_h[1] = s->seed_point.y - s->cloud_top;
	}
	how.fade = s->type == TYPE_CLOUD_TO_AIR;
	rc = grow(b, &gs, &how);
	if (rc != ZAP_OK)
		return rc;
	for (i = 0; i < b->nseg; i++) {
		Segment *sg = &b->seg[i];
		sg->a = vec_add(s->seed_point, up_apply(&t, sg->a));
		sg->b = vec_add(s->seed_point, up_apply(&t, sg->b));
		sg->a.y = fold(sg->a.y, lo, hi);
		sg->b.y = fold(sg->b.y, lo, hi);
	}
	for (i = 0; i < b->nchan; i++)
		b->chan[i].dir = up_apply(&t, b->chan[i].dir);
	b->seg[b->chan[0].count - 1].b = b->strike = s->target;
	bolt_bounds(b);
	return ZAP_OK;
}

int
bolt_grow(Bolt *b, const Spec *s)
{
	Grow how = {0};

	if (s->type != TYPE_CLOUD_TO_GROUND)
		return grow_turned(b, s);
	return grow(b, s, &how);
}

static int
grow(Bolt *b, const Spec *s, const Grow *how)
{
	Grow g = *how;
	int j;

	g.b = b, g.s = s, g.drop = 1, g.connected = -1;
	memset(b, 0, sizeof *b);
	b->struck = -1;
	grow_main(&g);
	if (!g.failed && s->aim) {
		g.miss = vec_sub(s->target, b->seg[b->chan[0].count - 1].b);
		g.miss.y = 0;
		g.drop = s->seed_point.y - s->target.y;
		/* dot(n, aimed(p)) = dot(n', p) for the seed at the origin */
		for (j = 0; j < g.keep; j++)
			g.keep_n[j] = vec_sub(g.keep_n[j], vec(0, vec_dot(g.keep_n[j], g.miss) / g.drop, 0));
		if (s->has_terrain)
			stop_main(&g);
	}
	if (!g.failed)
		branch_main(&g);
	while (!g.failed && g.headq < g.nq) {
		Pending pd = g.q[g.headq++];
		grow_branch(&g, &pd);
	}
	free(g.q);
	if (g.failed) {
		bolt_free(b);
		return g.failed;
	}
	if (s->aim)
		aim(b, &g);
	b->strike = b->seg[b->chan[0].count - 1].b;
	bolt_bounds(b);
	return ZAP_OK;
}

/* The channel's brightness over m (branch_fade, an extension): branches
 * dim as their life does, l^fade; 1 for every segment in the paper. */
double
bolt_gain(const Segment *g, const Spec *s)
{
	return s->branch_fade > 0 ? pow(g->life, s->branch_fade) : 1;
}

/* glow_sum = channel: the point of channel c at arc s from its start. */
static Vec
point_at(const Bolt *b, const Channel *c, const double *arc0, double s)
{
	int lo = c->first, hi = c->first + c->count - 1;

	while (lo < hi) {   /* the last segment starting at or before s */
		int mid = (lo + hi + 1) / 2;
		if (arc0[mid] <= s)
			lo = mid;
		else
			hi = mid - 1;
	}
	{
		const Segment *g = &b->seg[lo];
		double len = vec_len(vec_sub(g->b, g->a)), u = len > 0 ? (s - arc0[lo]) / len : 0;
		u = u < 0 ? 0 : u > 1 ? 1 : u;
		return vec_add(g->a, vec_scale(vec_sub(g->b, g->a), u));
	}
}

/* The integral of the hat max(0, 1 - |s| / h) from -h to t. */
static double
hat_below(double t, double h)
{
	if (t <= -h)
		return 0;
	if (t >= h)
		return h;
	return t <= 0 ? (t + h) * (t + h) / (2 * h) : h - (h - t) * (h - t) / (2 * h);
}

/* The balls stand at arcs fixed by the channel's length alone, on the
 * channel itself, so that cutting its segments moves none of them; the
 * hats sum to 1 along it, so the masses sum to the integral of life x
 * brightness over its arc. */
int
bolt_glow_balls(const Bolt *b, double W, GlowBalls *gb)
{
	int c, i, k, n = 0;

	memset(gb, 0, sizeof *gb);
	gb->arc0 = malloc((size_t)b->nseg * sizeof *gb->arc0);
	gb->first = malloc((size_t)b->nchan * sizeof *gb->first);
	gb->count = malloc((size_t)b->nchan * sizeof *gb->count);
	gb->length = malloc((size_t)b->nchan * sizeof *gb->length);
	if (!gb->arc0 || !gb->first || !gb->count || !gb->length)
		return -1;
	for (c = 0; c < b->nchan; c++) {
		const Channel *ch = &b->chan[c];
		double L = 0;
		for (i = ch->first; i < ch->first + ch->count; i++) {
			gb->arc0[i] = L;
			L += vec_len(vec_sub(b->seg[i].b, b->seg[i].a));
		}
		gb->length[c] = L;
		gb->first[c] = n;
		gb->count[c] = 1 + (L > W ? (int)ceil(L / W - 1e-9) : 1);
		n += gb->count[c];
	}
	gb->arc = malloc((size_t)n * sizeof *gb->arc);
	gb->at = malloc((size_t)n * sizeof *gb->at);
	gb->mass = calloc((size_t)n, sizeof *gb->mass);
	if (!gb->arc || !gb->at || !gb->mass)
		return -1;
	for (c = 0; c < b->nchan; c++) {
		const Channel *ch = &b->chan[c];
		int m = gb->count[c] - 1, x = gb->first[c];
		double L = gb->length[c], h = L / m;
		for (k = 0; k <= m; k++) {
			gb->arc[x + k] = k < m ? k * h : L;
			gb->at[x + k] = point_at(b, ch, gb->arc0, gb->arc[x + k]);
		}
		for (i = ch->first; i < ch->first + ch->count && h > 0; i++) {
			const Segment *g = &b->seg[i];
			double s0 = gb->arc0[i], s1 = s0 + vec_len(vec_sub(g->b, g->a));
			int k0 = (int)fmax(floor(s0 / h) - 1, 0), k1 = (int)fmin(ceil(s1 / h) + 1, m);
			for (k = k0; k <= k1; k++)
				gb->mass[x + k] += g->life * g->bright *
				                   (hat_below(s1 - gb->arc[x + k], h) - hat_below(s0 - gb->arc[x + k], h));
		}
	}
	return 0;
}

/* The balls of channel c at arcs from s0 to s1, k0 .. k1 - 1: s0 <= arc <
 * s1, or arc <= s1 where s1 is the channel's end, so that the segments of
 * a channel (or its runs) share its balls out, each to exactly one. */
void
bolt_balls_in(const GlowBalls *gb, int c, double s0, double s1, int *k0, int *k1)
{
	int x = gb->first[c], n = gb->count[c], lo = 0, hi = n;

	while (lo < hi) {   /* the first ball at s0 or beyond */
		int mid = (lo + hi) / 2;
		if (gb->arc[x + mid] < s0)
			lo = mid + 1;
		else
			hi = mid;
	}
	*k0 = x + lo;
	if (s1 >= gb->length[c]) {
		*k1 = x + n;
		return;
	}
	for (hi = n; lo < hi;) {   /* the first at s1 or beyond */
		int mid = (lo + hi) / 2;
		if (gb->arc[x + mid] < s1)
			lo = mid + 1;
		else
			hi = mid;
	}
	*k1 = x + lo;
}

void
bolt_glow_balls_free(GlowBalls *gb)
{
	free(gb->arc0), free(gb->first), free(gb->count), free(gb->length);
	free(gb->arc), free(gb->at), free(gb->mass);
	memset(gb, 0, sizeof *gb);
}

/* Cut every segment into n equal pieces: the same bolt, n times the
 * segments, for make bench's scaling. Piece k of segment i is i n + k; it
 * keeps i's width, life and level, and ages and positions count pieces. */
int
bolt_split(Bolt *b, int n)
{
	Segment *seg;
	int i, k;

	if (n <= 1)
		return 0;
	seg = malloc((size_t)b->nseg * (size_t)n * sizeof *seg);
	if (!seg)
		return -1;
	for (i = 0; i < b->nseg; i++) {
		const Segment *g = &b->seg[i];
		for (k = 0; k < n; k++) {
			Segment *p = &seg[i * n + k];
			*p = *g;
			p->a = vec_add(g->a, vec_scale(vec_sub(g->b, g->a), (double)k / n));
			p->b = k == n - 1 ? g->b : vec_add(g->a, vec_scale(vec_sub(g->b, g->a), (double)(k + 1) / n));
			p->parent = k > 0 ? i * n + k - 1 : g->parent >= 0 ? g->parent * n + n - 1 : -1;
			p->pos = g->pos * n + k;
			p->age = g->age * n + k;
		}
	}
	for (i = 0; i < b->nchan; i++) {
		Channel *c = &b->chan[i];
		c->first *= n;
		c->count *= n;
		c->parent = c->parent >= 0 ? c->parent * n + n - 1 : -1;
	}
	free(b->seg);
	b->seg = seg;
	b->nseg *= n;
	b->capseg = b->nseg;
	return 0;
}

void
bolt_free(Bolt *b)
{
	free(b->seg);
	free(b->chan);
	memset(b, 0, sizeof *b);
}
