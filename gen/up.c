/* The scene's up; see up.h. */
#include "up.h"

/* up along +y: no turn at all, so that a y-up bolt's numbers stay exact */
static int
is_y(Vec u)
{
	return u.x == 0 && u.z == 0 && u.y > 0;
}

/* The shortest rotation taking y to the unit vector u, by Rodrigues'
 * formula I + K + K^2 / (1 + c) with K the cross matrix of y x u =
 * (u.z, 0, -u.x) and c = u.y: no trigonometry, so an up along an axis
 * turns exactly (z up: x stays, y goes to z, z to -y, POV-Ray's rotate
 * x * 90). Upside down, the half turn about x. */
Turn
up_turn(Vec u)
{
	double c = u.y, k;
	Turn t;

	if (is_y(u)) {
		t.x = vec(1, 0, 0), t.y = vec(0, 1, 0), t.z = vec(0, 0, 1);
		return t;
	}
	if (c <= -1) {
		t.x = vec(1, 0, 0), t.y = vec(0, -1, 0), t.z = vec(0, 0, -1);
		return t;
	}
	/* 1 / (1 + c) cancels near c = -1: there 1 + c = (x^2 + z^2) / (1 - c) */
	k = c >= 0 ? 1 / (1 + c) : (1 - c) / (u.x * u.x + u.z * u.z);
	/* + 0.0: no -0 to print */
	t.x = vec(1 - u.x * u.x * k, -u.x + 0.0, -u.x * u.z * k + 0.0);
	t.y = u;
	t.z = vec(-u.x * u.z * k + 0.0, -u.z + 0.0, 1 - u.z * u.z * k);
	return t;
}

Vec
up_apply(const Turn *t, Vec p)
{
	return vec_add(vec_add(vec_scale(t->x, p.x), vec_scale(t->y, p.y)), vec_scale(t->z, p.z));
}

Vec
up_undo(const Turn *t, Vec p)
{
	return vec(vec_dot(t->x, p), vec_dot(t->y, p), vec_dot(t->z, p));
}

void
up_turn_bolt(Bolt *b, Spec *s)
{
	Turn t = up_turn(s->up);
	int i;

	if (is_y(s->up))
		return;
	for (i = 0; i < b->nseg; i++) {
		b->seg[i].a = up_apply(&t, b->seg[i].a);
		b->seg[i].b = up_apply(&t, b->seg[i].b);
	}
	for (i = 0; i < b->nchan; i++)
		b->chan[i].dir = up_apply(&t, b->chan[i].dir);
	b->strike = up_apply(&t, b->strike);
	bolt_bounds(b);
	s->seed_point = up_apply(&t, s->seed_point);
	s->target = up_apply(&t, s->target);
}
