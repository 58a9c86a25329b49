/*
** Compare two images given as `oiiotool --dumpdata` text (a PFM from
** zap render or an EXR from POV-Ray), for the shading tests:
**   imgcmp match REF TEST REL ABS MINFRAC   pixels within max(REL |ref|, ABS)
**   imgcmp profile REF TEST ROW TOL SUMTOL  one row: max |diff| / peak, sums
**   imgcmp mean REF TEST TOL                 mean |diff| / mean |ref|
**   imgcmp verify REF TEST REL PEAK MINFRAC SUMTOL
**                         pixels within max(REL |ref|, PEAK x the channel's
**                         peak), and the ratio of the summed light
** Prints what it measured; exits 0 when within the limits, 1 when not.
*/
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct {
	int w, h;
	float *px;
} Image;

static int
load(const char *path, Image *im)
{
	FILE *f = fopen(path, "r");
	char line[256];
	int x, y, cap = 0, n = 0;
	float r, g, b;

	if (!f) {
		perror(path);
		return -1;
	}
	im->w = im->h = 0;
	im->px = NULL;
	while (fgets(line, sizeof line, f)) {
		if (sscanf(line, " Pixel (%d, %d): %f %f %f", &x, &y, &r, &g, &b) != 5)
			continue;
		if (n + 5 > cap) {
			cap = cap ? 2 * cap : 1 << 16;
			im->px = realloc(im->px, (size_t)cap * sizeof *im->px);
		}
		im->px[n++] = (float)x, im->px[n++] = (float)y;
		im->px[n++] = r, im->px[n++] = g, im->px[n++] = b;
		im->w = x + 1 > im->w ? x + 1 : im->w;
		im->h = y + 1 > im->h ? y + 1 : im->h;
	}
	fclose(f);
	return n / 5 == im->w * im->h && n > 0 ? 0 : -1;
}

static float
at(const Image *im, int x, int y, int c)
{
	return im->px[((size_t)y * im->w + x) * 5 + 2 + c];
}

int
main(int argc, char **argv)
{
	Image a, b;
	int x, y, c;

	if (argc < 2 || argc != (!strcmp(argv[1], "mean") ? 5 : !strcmp(argv[1], "verify") ? 8 : 7) ||
	    (strcmp(argv[1], "match") && strcmp(argv[1], "profile") && strcmp(argv[1], "mean") &&
	     strcmp(argv[1], "verify"))) {
		fprintf(stderr, "usage: imgcmp match REF TEST REL ABS MINFRAC\n"
		                "       imgcmp verify REF TEST REL PEAK MINFRAC SUMTOL\n"
		                "       imgcmp profile REF TEST ROW TOL SUMTOL\n"
		                "       imgcmp mean REF TEST TOL\n");
		return 2;
	}
	if (load(argv[2], &a) < 0 || load(argv[3], &b) < 0 || a.w != b.w || a.h != b.h) {
		fprintf(stderr, "imgcmp: cannot read both images at one size\n");
		return 2;
	}
	if (!strcmp(argv[1], "match")) {
		double rel = atof(argv[4]), abs_ = atof(argv[5]), minfrac = atof(argv[6]), worst = 0;
		long good = 0, total = (long)a.w * a.h;
		for (y = 0; y < a.h; y++)
			for (x = 0; x < a.w; x++) {
				int ok = 1;
				for (c = 0; c < 3; c++) {
					double r = at(&a, x, y, c), t = at(&b, x, y, c), d = fabs(r - t);
					double tol = fmax(rel * fabs(r), abs_);
					ok &= d <= tol;
					worst = fmax(worst, d / tol);
				}
				good += ok;
			}
		printf("%ld of %ld pixels (%.2f%%) within max(%g |ref|, %g); worst %.2f x tolerance\n", good,
		       total, 100.0 * good / total, rel, abs_, worst);
		return (double)good / total >= minfrac ? 0 : 1;
	}
	if (!strcmp(argv[1], "verify")) {
		double rel = atof(argv[4]), pf = atof(argv[5]), minfrac = atof(argv[6]), sumtol = atof(argv[7]);
		double peak[3] = {0, 0, 0}, sa = 0, sb = 0, worst = 0, share;
		long good = 0, total = (long)a.w * a.h;
		int wx = 0, wy = 0;
		for (y = 0; y < a.h; y++)
			for (x = 0; x < a.w; x++)
				for (c = 0; c < 3; c++)
					peak[c] = fmax(peak[c], fabs(at(&a, x, y, c)));
		for (y = 0; y < a.h; y++)
			for (x = 0; x < a.w; x++) {
				int ok = 1;
				for (c = 0; c < 3; c++) {
					double r = at(&a, x, y, c), t = at(&b, x, y, c), d = fabs(r - t);
					double tol = fmax(fmax(rel * fabs(r), pf * peak[c]), 1e-30);
					ok &= d <= tol;
					if (d / tol > worst)
						worst = d / tol, wx = x, wy = y;
					sa += r, sb += t;
				}
				good += ok;
			}
		share = (double)good / total;
		printf("%.2f%% of pixels within tolerance, light %.4f of the reference, worst %.2f x tolerance at (%d, %d)\n",
		       100 * share, sa > 0 ? sb / sa : 0, worst, wx, wy);
		return sa > 0 && share >= minfrac && fabs(sb / sa - 1) <= sumtol ? 0 : 1;
	}
	if (!strcmp(argv[1], "mean")) {
		double tol = atof(argv[4]), sd = 0, sr = 0, worst = 0;
		for (y = 0; y < a.h; y++)
			for (x = 0; x < a.w; x++)
				for (c = 0; c < 3; c++) {
					double r = at(&a, x, y, c), d = fabs(r - at(&b, x, y, c));
					sd += d;
					sr += fabs(r);
					worst = fmax(worst, d / fmax(fabs(r), 1e-30));
				}
		printf("mean |diff| %.4f of the mean; worst pixel %.4f of its value\n", sd / sr, worst);
		return sr > 0 && sd <= tol * sr ? 0 : 1;
	}
	{
		int row = atoi(argv[4]), bad = 0;
		double tol = atof(argv[5]), sumtol = atof(argv[6]);
		for (c = 0; c < 3; c++) {
			double peak = 0, maxd = 0, sa = 0, sb = 0;
			for (x = 0; x < a.w; x++) {
				double r = at(&a, x, row, c), t = at(&b, x, row, c);
				peak = fmax(peak, fabs(r));
				maxd = fmax(maxd, fabs(r - t));
				sa += r;
				sb += t;
			}
			printf("channel %d: max |diff| %.5f = %.4f of peak %.4f; sums %.4f %.4f (%+.3f%%)\n", c,
			       maxd, peak > 0 ? maxd / peak : 0, peak, sa, sb, sa > 0 ? 100 * (sb - sa) / sa : 0);
			bad |= peak <= 0 || maxd > tol * peak || fabs(sb - sa) > sumtol * fabs(sa);
		}
		return bad;
	}
}
