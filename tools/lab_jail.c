/* lab-jail: the first step into labgrade run's sandbox, in one exec instead of setpriv + prlimit:
 * sets the limits a student's program runs under, drops root to nobody (so that the process
 * limit counts; as another user it stays that user), and execs bubblewrap with the rest of the
 * command line.
 *
 *   lab-jail CPU_SECONDS ADDRESS_BYTES FILE_BYTES PROCESSES -- bwrap ARGS...
 *
 * Exit 125 (and one line on stderr) when a limit or the user cannot be set or bwrap cannot start. */
#define _GNU_SOURCE
#include <errno.h>
#include <grp.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <unistd.h>

static int die(const char* what) {
  fprintf(stderr, "lab-jail: %s: %s\n", what, strerror(errno));
  return 125;
}

static int limit(int resource, const char* value) {
  char* end = NULL;
  const unsigned long long v = strtoull(value, &end, 10);
  struct rlimit r;
  if (!*value || *end) {
    errno = EINVAL;
    return -1;
  }
  r.rlim_cur = r.rlim_max = (rlim_t)v;
  return setrlimit(resource, &r);
}

int main(int argc, char** argv) {
  if (argc < 7 || strcmp(argv[5], "--") != 0) {
    fprintf(stderr, "usage: lab-jail CPU_SECONDS ADDRESS_BYTES FILE_BYTES PROCESSES -- COMMAND ARGS...\n");
    return 125;
  }
  if (limit(RLIMIT_CPU, argv[1]) || limit(RLIMIT_AS, argv[2]) || limit(RLIMIT_FSIZE, argv[3]) ||
      limit(RLIMIT_NPROC, argv[4]) || limit(RLIMIT_NOFILE, "256") || limit(RLIMIT_CORE, "0"))
    return die("cannot set a limit");
  if (geteuid() == 0) {
    const gid_t nobody = 65534;
    if (setgroups(0, NULL) || setresgid(nobody, nobody, nobody) || setresuid(nobody, nobody, nobody))
      return die("cannot become nobody");
  }
  execv(argv[6], argv + 6);
  return die(argv[6]);
}
