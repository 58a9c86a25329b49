/* zap new: a scene folder from the starter's templates (templates/starter),
 * with the scene's name and where zap lives filled in; see starter.h. */
#define _GNU_SOURCE  /* readlink, realpath */
#include <errno.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "msg.h"
#include "out.h"
#include "spec.h"
#include "starter.h"

/* What goes into the Makefile as a word (README, "Files"): the starter's
 * make stops on anything else, so zap refuses it first. */
static int
safe_word(const char *s)
{
	return *s && strspn(s, "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789._-/+") == strlen(s);
}

/* zap's own path, resolved; an exit status. */
static int
self_path(char *buf, size_t n)
{
	char link[PATH_MAX];
	ssize_t len = readlink("/proc/self/exe", link, sizeof link - 1);

	if (len >= 0)
		link[len] = '\0';
	if (len < 0 || !realpath(link, buf) || strlen(buf) >= n) {
		warnf("cannot find where zap is installed (/proc/self/exe):");
		return ZAP_EIO;
	}
	return ZAP_OK;
}

int
starter_library(char *buf, size_t n)
{
	static const char *const up[] = {"/../share/zap", "/../templates"};
	char self[PATH_MAX], try[PATH_MAX + 32], real[PATH_MAX], inc[PATH_MAX + 16];
	size_t i;
	int rc = self_path(self, sizeof self);

	if (rc != ZAP_OK)
		return rc;
	*strrchr(self, '/') = '\0';
	for (i = 0; i < sizeof up / sizeof up[0]; i++) {
		snprintf(try, sizeof try, "%s%s", self, up[i]);
		if (realpath(try, real) && strlen(real) < n && snprintf(inc, sizeof inc, "%s/zap.inc", real) > 0 &&
		    access(inc, R_OK) == 0) {
			memcpy(buf, real, strlen(real) + 1);
			return ZAP_OK;
		}
	}
	warnf("cannot find zap.inc in %s/../share/zap (make install puts it there)", self);
	return ZAP_EIO;
}

/* NAME: a letter, then letters, digits, _ and -: a file name, and a word
 * in POV-Ray's strings and make's rules that needs no quoting. */
static int
good_name(const char *s)
{
	return ((*s >= 'a' && *s <= 'z') || (*s >= 'A' && *s <= 'Z')) && strlen(s) <= 64 &&
	       strspn(s, "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-") == strlen(s);
}

/* text with every @KEY@ of keys[] replaced by its value, to f */
static void
fill(FILE *f, const char *text, const char *const keys[][2], size_t nkeys)
{
	while (*text) {
		size_t k, len = 0;

		for (k = 0; k < nkeys; k++)
			if (!strncmp(text, keys[k][0], len = strlen(keys[k][0])))
				break;
		if (k < nkeys) {
			fputs(keys[k][1], f);
			text += len;
		} else {
			fputc(*text++, f);
		}
	}
}

int
starter_new(const char *name, const char *dir)
{
	/* a template in the library's starter/, and the name's suffix for it
	 * in dir (none: the template's name) */
	static const char *const files[][2] = {
		{"scene.zap", ".zap"}, {"scene.pov", ".pov"}, {"scene.ini", ".ini"}, {"Makefile", NULL}};
	enum { NFILES = sizeof files / sizeof files[0] };
	char lib[PATH_MAX], self[PATH_MAX], path[NFILES][PATH_MAX + 80];
	char *text[NFILES] = {0};
	int i, rc, made = 0, written = 0;

	/* NAME.inc is the bolt's include: named zap, it would hide zap.inc */
	if (!good_name(name) || !strcmp(name, "zap")) {
		warnf("expected NAME as a letter, then up to 63 letters, digits, _ and -, but not zap, found '%.80s'", name);
		return ZAP_EUSAGE;
	}
	if (strlen(dir) >= PATH_MAX) {
		warnf("expected DIR of under %d bytes, found %zu", PATH_MAX, strlen(dir));
		return ZAP_EUSAGE;
	}
	if ((rc = starter_library(lib, sizeof lib)) != ZAP_OK || (rc = self_path(self, sizeof self)) != ZAP_OK)
		return rc;
	if (!safe_word(lib) || !safe_word(self)) {
		warnf("expected zap's folders as letters, digits and . _ - / +, found %.200s and %.200s "
		      "(make install PREFIX=... elsewhere)", self, lib);
		return ZAP_EIO;
	}
	/* everything read and checked before the folder is touched */
	for (i = 0; i < NFILES && rc == ZAP_OK; i++) {
		char tmpl[PATH_MAX + 32];

		if (files[i][1])
			snprintf(path[i], sizeof path[i], "%s/%s%s", dir, name, files[i][1]);
		else
			snprintf(path[i], sizeof path[i], "%s/%s", dir, files[i][0]);
		if (access(path[i], F_OK) == 0) {
			warnf("%s is there already: zap new writes only a folder's new files, so nothing was written", path[i]);
			rc = ZAP_EINPUT;
			break;
		}
		snprintf(tmpl, sizeof tmpl, "%s/starter/%s", lib, files[i][0]);
		rc = read_text(tmpl, 1 << 20, &text[i]);
	}
	if (rc == ZAP_OK) {
		if (mkdir(dir, 0777) == 0)
			made = 1;
		else if (errno != EEXIST) {
			warnf("cannot make the folder %s:", dir);
			rc = ZAP_EIO;
		}
	}
	for (i = 0; rc == ZAP_OK && i < NFILES; i++, written++) {
		const char *const keys[][2] = {{"@NAME@", name}, {"@ZAP@", self}, {"@ZAPLIB@", lib}};
		Out out;

		if ((rc = out_open(&out, path[i])) != ZAP_OK)
			break;
		fill(out.f, text[i], keys, sizeof keys / sizeof keys[0]);
		if ((rc = out_close(&out)) != ZAP_OK)
			break;
	}
	/* all four or none: a second try then finds none there */
	for (i = 0; i < written && rc != ZAP_OK; i++)
		unlink(path[i]);
	if (made && rc != ZAP_OK)
		rmdir(dir);
	for (i = 0; i < NFILES; i++) {
		if (rc == ZAP_OK)
			printf("zap: wrote %s\n", path[i]);
		free(text[i]);
	}
	return rc;
}
