/* zap: the command line. */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "bolt.h"
#include "pov.h"
#include "spec.h"
#include "stats.h"
#include "util.h"

static const char usage[] =
	"usage: zap bolt SPEC [-o FILE.inc] [--seed N] [--prefix NAME]\n"
	"       zap stats SPEC [--seed N] [--json]\n"
	"       zap --help | --version\n";

static void
help(void)
{
	fputs(usage, stdout);
	fputs("\n"
	      "  bolt    grow the bolt SPEC describes and write a POV-Ray include\n"
	      "          (-o - or no -o: standard output; the file appears whole or not at all)\n"
	      "  stats   print segment counts, angles and branch heights of the bolt\n"
	      "  --seed N       use seed N instead of the spec's (0 .. 2^53-1)\n"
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

int
main(int argc, char **argv)
{
	const char *cmd, *spec_path = NULL, *out_path = "-", *prefix = "Zap";
	double seed = -1;
	int json = 0, i, rc;
	Spec spec;
	Bolt bolt;
	Out out;

	if (argc < 2)
		return usage_error("%s", "missing command");
	cmd = argv[1];
	if (!strcmp(cmd, "--help") || !strcmp(cmd, "-h")) {
		help();
		return ZAP_OK;
	}
	if (!strcmp(cmd, "--version")) {
		puts("zap " ZAP_VERSION);
		return ZAP_OK;
	}
	if (strcmp(cmd, "bolt") && strcmp(cmd, "stats"))
		return usage_error("unknown command '%s'", cmd);
	for (i = 2; i < argc; i++) {
		const char *a = argv[i];
		int has_arg = !strcmp(a, "-o") || !strcmp(a, "--seed") || !strcmp(a, "--prefix");

		if (has_arg && i + 1 >= argc)
			return usage_error("option %s needs a value", a);
		if (!strcmp(a, "-o") && !strcmp(cmd, "bolt"))
			out_path = argv[++i];
		else if (!strcmp(a, "--seed")) {
			if (parse_seed(argv[++i], &seed) < 0)
				return usage_error("expected --seed 0 .. 9007199254740991, found '%s'", argv[i]);
		} else if (!strcmp(a, "--prefix") && !strcmp(cmd, "bolt")) {
			prefix = argv[++i];
			if (!pov_prefix_ok(prefix))
				return usage_error("expected --prefix as a capitalised POV-Ray name of at most 24 "
				                   "letters, digits and '_', found '%s'", prefix);
		} else if (!strcmp(a, "--json") && !strcmp(cmd, "stats"))
			json = 1;
		else if (a[0] == '-' && a[1])
			return usage_error("unknown option '%s'", a);
		else if (spec_path)
			return usage_error("unexpected argument '%s'", a);
		else
			spec_path = a;
	}
	if (!spec_path)
		return usage_error("%s", "missing SPEC file");
	rc = spec_load(&spec, spec_path);
	if (rc != ZAP_OK)
		return rc;
	if (seed >= 0)
		spec.seed = seed;
	rc = bolt_grow(&bolt, &spec);
	if (rc != ZAP_OK)
		return rc;
	if (!strcmp(cmd, "stats")) {
		stats_write(stdout, &bolt, &spec, json);
		bolt_free(&bolt);
		if (fflush(stdout) != 0) {
			warnf("cannot write standard output:");
			return ZAP_EIO;
		}
		return ZAP_OK;
	}
	rc = out_open(&out, out_path);
	if (rc == ZAP_OK) {
		pov_write_bolt(out.f, &bolt, &spec, prefix);
		rc = out_close(&out);
	}
	bolt_free(&bolt);
	return rc;
}
