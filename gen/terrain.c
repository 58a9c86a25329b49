/* Terrain as ground; see terrain.h. */
#include <png.h>
#include <setjmp.h>
#include <stdio.h>
#include <stdlib.h>

#include "terrain.h"

/* libpng's errors end in a longjmp, its warnings in nothing: zap says
 * what was wrong, in its own words */
static void
png_failed(png_structp png, png_const_charp msg)
{
	(void)msg;
	png_longjmp(png, 1);
}

static void
png_warned(png_structp png, png_const_charp msg)
{
	(void)png, (void)msg;
}

/* POV-Ray's height of one pixel (image_height_at, imageutil.cpp): a grey
 * value v of max m is (unsigned short)(v / m * 65535.0f) in float, a
 * palette index i is i * 256. */
static unsigned short
grey_height(unsigned v, float max)
{
	return (unsigned short)((float)v / max * 65535.0f);
}

int
terrain_load(Terrain *t, const char *path, const Affine *place, const char **why)
{
	FILE *f = fopen(path, "rb");
	png_structp png = NULL;
	png_infop info = NULL;
	/* volatile: set after setjmp, freed after a longjmp */
	png_bytep *volatile rows = NULL;
	volatile png_bytep data = NULL;
	png_uint_32 w, h, x, z;
	int depth, type, i;
	const char *err = NULL;
	Affine unit;

	t->map = NULL;
	if (!f) {
		*why = "cannot be opened";
		return -1;
	}
	png = png_create_read_struct(PNG_LIBPNG_VER_STRING, NULL, png_failed, png_warned);
	info = png ? png_create_info_struct(png) : NULL;
	if (!info || setjmp(png_jmpbuf(png))) {
		err = "is not a PNG that libpng can read";
		goto out;
	}
	png_init_io(png, f);
	png_read_info(png, info);
	png_get_IHDR(png, info, &w, &h, &depth, &type, NULL, NULL, NULL);
	if (type == PNG_COLOR_TYPE_PALETTE && depth < 8)
		png_set_packing(png);
	if (type != PNG_COLOR_TYPE_PALETTE && (type != PNG_COLOR_TYPE_GRAY || depth < 8)) {
		err = "is not a grey PNG of 8 or 16 bits or a palette PNG";
		goto out;
	}
	if (w < 2 || h < 2 || w > 16384 || h > 16384) {
		err = "is not 2 to 16384 pixels wide and high";
		goto out;
	}
	png_read_update_info(png, info);
	data = malloc((size_t)h * png_get_rowbytes(png, info));
	rows = malloc(h * sizeof *rows);
	t->map = malloc((size_t)w * h * sizeof *t->map);
	if (!data || !rows || !t->map) {
		err = "is too large for this machine's memory";
		goto out;
	}
	for (z = 0; z < h; z++)
		rows[z] = data + z * png_get_rowbytes(png, info);
	png_read_image(png, rows);
	t->w = (int)w, t->h = (int)h;
	/* POV-Ray's Map[z][x] is the image's row h - 1 - z: the top row at
	 * local z = 1 */
	for (z = 0; z < h; z++)
		for (x = 0; x < w; x++) {
			png_bytep r = rows[h - 1 - z];
			unsigned short v;
			if (type == PNG_COLOR_TYPE_PALETTE)
				v = (unsigned short)(r[x] * 256);
			else if (depth == 16)
				v = grey_height((unsigned)r[2 * x] << 8 | r[2 * x + 1], 65535.0f);
			else
				v = grey_height(r[x], 255.0f);
			t->map[z * w + x] = v;
		}
out:
	png_destroy_read_struct(&png, &info, NULL);
	fclose(f);
	free(data), free(rows);
	if (err) {
		free(t->map);
		t->map = NULL;
		*why = err;
		return -1;
	}
	/* POV-Ray's unit field: x in [0, 1] over w - 1 cells, y = value / 65536;
	 * to_scene takes cells and values, as the map holds them */
	unit.x = vec(1.0 / (w - 1), 0, 0), unit.y = vec(0, 1.0 / 65536, 0), unit.z = vec(0, 0, 1.0 / (h - 1));
	unit.o = vec(0, 0, 0);
	t->to_scene = affine_then(&unit, place);
	if (affine_invert(&t->to_scene, &t->to_local) < 0) {
		*why = "is placed by a transform that flattens it (a scale of 0)";
		free(t->map);
		t->map = NULL;
		return -1;
	}
	t->lo = HUGE_VAL, t->hi = -HUGE_VAL;
	for (i = 0; i < t->w * t->h; i++) {
		Vec p = affine_apply(&t->to_scene, vec(i % t->w, t->map[i], i / t->w));
		t->lo = fmin(t->lo, p.y), t->hi = fmax(t->hi, p.y);
	}
	return 0;
}

void
terrain_free(Terrain *t)
{
	free(t->map);
	t->map = NULL;
}

/* The surface over (X, Z) in cell units, X in [0, w - 1]: two triangles a
 * cell, split along X + Z = px + pz + 1 (hfield.cpp's lower and upper). */
static double
surface(const Terrain *t, double X, double Z)
{
	int px = (int)floor(X), pz = (int)floor(Z);
	double fx, fz;
	const unsigned short *m = t->map;

	px = px < 0 ? 0 : px > t->w - 2 ? t->w - 2 : px;
	pz = pz < 0 ? 0 : pz > t->h - 2 ? t->h - 2 : pz;
	fx = X - px, fz = Z - pz;
	if (fx + fz <= 1) {
		double y1 = m[pz * t->w + px], y2 = m[pz * t->w + px + 1], y3 = m[(pz + 1) * t->w + px];
		return y1 + (y2 - y1) * fx + (y3 - y1) * fz;
	} else {
		double y1 = m[(pz + 1) * t->w + px + 1], y2 = m[(pz + 1) * t->w + px], y3 = m[pz * t->w + px + 1];
		return y1 + (y2 - y1) * (1 - fx) + (y3 - y1) * (1 - fz);
	}
}

/* [lo, hi] of u in [0, 1] where p + u d lies in [0, n]; 0 if none */
static int
clip(double p, double d, double n, double *lo, double *hi)
{
	if (d == 0)
		return p >= 0 && p <= n;
	double u0 = (0 - p) / d, u1 = (n - p) / d;
	if (u0 > u1) {
		double s = u0;
		u0 = u1, u1 = s;
	}
	*lo = fmax(*lo, u0), *hi = fmin(*hi, u1);
	return *lo <= *hi;
}

/* the next u after u where p + u d crosses an integer, HUGE_VAL if none */
static double
next_line(double p, double d, double u)
{
	double at = p + u * d, k;

	if (d == 0)
		return HUGE_VAL;
	k = d > 0 ? floor(at) + 1 : ceil(at) - 1;
	return (k - p) / d;
}

int
terrain_hit(const Terrain *t, Vec a, Vec b, double *u)
{
	Vec la = affine_apply(&t->to_local, a), lb = affine_apply(&t->to_local, b);
	/* to_local's units: cells across, the map's values up */
	double X = la.x, Z = la.z, Y = la.y, dX = lb.x - X, dZ = lb.z - Z, dY = lb.y - Y;
	double lo = 0, hi = 1, at, f0;

	if (!clip(X, dX, t->w - 1, &lo, &hi) || !clip(Z, dZ, t->h - 1, &lo, &hi))
		return 0;
	at = lo;
	f0 = Y + at * dY - surface(t, X + at * dX, Z + at * dZ);
	if (f0 <= 0) {
		*u = at;
		return 1;
	}
	/* the height above the surface is linear between the cells' edges
	 * and diagonals */
	while (at < hi) {
		double next = fmin(hi, fmin(next_line(X, dX, at), fmin(next_line(Z, dZ, at), next_line(X + Z, dX + dZ, at))));
		double f1;

		if (!(next > at))
			next = fmin(hi, nextafter(at, HUGE_VAL));
		f1 = Y + next * dY - surface(t, X + next * dX, Z + next * dZ);
		if (f1 <= 0) {
			*u = at + (next - at) * f0 / (f0 - f1);
			return 1;
		}
		at = next, f0 = f1;
	}
	return 0;
}

int
terrain_below(const Terrain *t, double x, double z, double *y)
{
	Vec a = vec(x, t->hi + 1, z), b = vec(x, t->lo - 1, z);
	double u;

	if (!terrain_hit(t, a, b, &u))
		return 0;
	*y = a.y + u * (b.y - a.y);
	return 1;
}
