/*
** make bench's timer: run a command and print its wall-clock seconds and
** peak resident memory in KiB ("peak SECONDS KIB"), from wait4's rusage,
** so that the benchmark needs no package beyond the compiler.
*/
#define _DEFAULT_SOURCE
#include <stdio.h>
#include <sys/resource.h>
#include <sys/time.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

int
main(int argc, char **argv)
{
	struct timespec t0, t1;
	struct rusage ru;
	pid_t pid;
	int status;

	if (argc < 2) {
		fputs("usage: peak COMMAND [ARG...]\n", stderr);
		return 2;
	}
	clock_gettime(CLOCK_MONOTONIC, &t0);
	pid = fork();
	if (pid < 0) {
		perror("peak: fork");
		return 3;
	}
	if (pid == 0) {
		execvp(argv[1], argv + 1);
		perror("peak: exec");
		_exit(127);
	}
	if (wait4(pid, &status, 0, &ru) < 0) {
		perror("peak: wait4");
		return 3;
	}
	clock_gettime(CLOCK_MONOTONIC, &t1);
	fprintf(stderr, "peak %.3f %ld\n", (double)(t1.tv_sec - t0.tv_sec) + (t1.tv_nsec - t0.tv_nsec) / 1e9,
	        ru.ru_maxrss);
	return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}
