/* lab-jail: the first step into labgrade run's sandbox, in one exec instead of setpriv + prlimit:
 * sets the limits a student's program runs under, joins the jail's control groups, drops root to
 * the jail's own user (so that the process limit counts this jail's processes alone; as another
 * user it stays that user), and execs bubblewrap with the rest of the command line and a seccomp
 * filter (`--seccomp N`, the filter below on descriptor N) that bubblewrap installs just before
 * it starts the program.
 *
 *   lab-jail CPU_SECONDS ADDRESS_BYTES FILE_BYTES PROCESSES UID CGROUP_PROCS -- bwrap ARGS...
 *
 * UID: the user to become when run as root ("-": nobody, 65534). CGROUP_PROCS: the cgroup.procs
 * files of the jail's control groups, separated by ':' ("-": none), each written with our pid
 * before anything else, so that everything the jail starts is counted there (memory, processes).
 * Every other descriptor is closed before bwrap starts (close_others).
 * Exit 125 (and one line on stderr) when a limit, a group or the user cannot be set or bwrap cannot
 * start. */
#define _GNU_SOURCE
#include <errno.h>
#include <fcntl.h>
#include <grp.h>
#include <linux/audit.h>
#include <linux/filter.h>
#include <linux/seccomp.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>
#include <sys/resource.h>
#include <sys/syscall.h>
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

/* Joins each group of a ':'-separated list of cgroup.procs files. */
static int join_groups(char* list) {
  char pid[32];
  char* save = NULL;
  snprintf(pid, sizeof pid, "%d\n", (int)getpid());
  if (strcmp(list, "-") == 0) return 0;
  for (char* f = strtok_r(list, ":", &save); f; f = strtok_r(NULL, ":", &save)) {
    const int fd = open(f, O_WRONLY | O_CLOEXEC);
    if (fd < 0) return -1;
    const ssize_t w = write(fd, pid, strlen(pid));
    close(fd);
    if (w != (ssize_t)strlen(pid)) return -1;
  }
  return 0;
}

#if defined(__x86_64__)
#define JAIL_ARCH AUDIT_ARCH_X86_64
#elif defined(__aarch64__)
#define JAIL_ARCH AUDIT_ARCH_AARCH64
#endif

/* What a graphics program never needs, refused with EPERM: debugging other processes, mounting,
 * new namespaces, the kernel's keyrings, BPF, performance counters, other processes' memory,
 * modules, and io_uring (which would reach the same calls around this filter). */
static const int denied[] = {
    SYS_ptrace, SYS_mount, SYS_umount2, SYS_unshare, SYS_setns, SYS_pivot_root, SYS_chroot,
    SYS_keyctl, SYS_add_key, SYS_request_key, SYS_bpf, SYS_perf_event_open, SYS_process_vm_readv,
    SYS_process_vm_writev, SYS_kexec_load, SYS_init_module, SYS_finit_module, SYS_delete_module,
    SYS_swapon, SYS_swapoff, SYS_reboot, SYS_userfaultfd, SYS_open_by_handle_at, SYS_name_to_handle_at,
    SYS_io_uring_setup, SYS_io_uring_enter, SYS_io_uring_register, SYS_fsopen, SYS_fsmount,
    SYS_move_mount, SYS_open_tree, SYS_fspick, SYS_mount_setattr,
#ifdef SYS_acct
    SYS_acct,
#endif
};

/* The filter as a classic BPF program in a memory file, at descriptor `target`: 0 when done. */
static int seccomp_filter(int target) {
#ifdef JAIL_ARCH
  enum { N = sizeof denied / sizeof denied[0] };
  struct sock_filter prog[N + 8];
  int n = 0, i, fd;
  /* Another architecture's calls (a 32-bit int 0x80 on x86_64) are killed: their numbers differ. */
  prog[n++] = (struct sock_filter)BPF_STMT(BPF_LD | BPF_W | BPF_ABS, offsetof(struct seccomp_data, arch));
  prog[n++] = (struct sock_filter)BPF_JUMP(BPF_JMP | BPF_JEQ | BPF_K, JAIL_ARCH, 1, 0);
  prog[n++] = (struct sock_filter)BPF_STMT(BPF_RET | BPF_K, SECCOMP_RET_KILL_PROCESS);
  prog[n++] = (struct sock_filter)BPF_STMT(BPF_LD | BPF_W | BPF_ABS, offsetof(struct seccomp_data, nr));
#if defined(__x86_64__)
  /* the x32 numbers (bit 30) are x86_64's calls under other numbers */
  prog[n++] = (struct sock_filter)BPF_JUMP(BPF_JMP | BPF_JGE | BPF_K, 0x40000000u, N + 1, 0);
#endif
  for (i = 0; i < N; ++i)
    prog[n++] = (struct sock_filter)BPF_JUMP(BPF_JMP | BPF_JEQ | BPF_K, (unsigned)denied[i], (unsigned char)(N - i), 0);
  prog[n++] = (struct sock_filter)BPF_STMT(BPF_RET | BPF_K, SECCOMP_RET_ALLOW);
  prog[n++] = (struct sock_filter)BPF_STMT(BPF_RET | BPF_K, SECCOMP_RET_ERRNO | (EPERM & SECCOMP_RET_DATA));
  fd = memfd_create("lab-jail-seccomp", 0);
  if (fd < 0) return -1;
  if (write(fd, prog, sizeof prog[0] * (size_t)n) != (ssize_t)(sizeof prog[0] * (size_t)n) || lseek(fd, 0, SEEK_SET) != 0)
    return -1;
  if (fd != target) {
    if (dup2(fd, target) < 0) return -1;
    close(fd);
  }
  return 0;
#else
  (void)target;
  errno = ENOSYS;
  return -1;
#endif
}

/* Closes every descriptor but those the jail hands on (issue 44: a program read a file the
 * instructor's shell had open on fd 7, wrote into a log on fd 8, and with --jobs 2 got another
 * student's temporary file): 0-2 (its input and output), 3 and 4 (labglut's picture and report
 * pipes), 5 (the secret's pipe: labglut's nonce), the seccomp filter's and every descriptor bubblewrap's `--file FD DEST` copies. */
static int close_others(int seccomp_fd, int argc, char** argv) {
  unsigned char keep[1024] = {0};
  unsigned int fd, from = 0;
  int i;
  keep[0] = keep[1] = keep[2] = keep[3] = keep[4] = keep[5] = 1;
  keep[seccomp_fd] = 1;
  for (i = 9; i + 1 < argc; ++i)
    if (strcmp(argv[i], "--file") == 0) {
      const long f = strtol(argv[i + 1], NULL, 10);
      if (f >= 0 && f < 1024) keep[f] = 1;
    }
  for (fd = 0; fd <= 1024; ++fd) {
    if (fd < 1024 && !keep[fd]) continue;
    if (fd > from && syscall(SYS_close_range, from, fd - 1, 0) != 0) {
      unsigned int k;
      if (errno != ENOSYS) return -1;
      for (k = from; k < fd; ++k) close((int)k);  /* kernels before 5.9 */
    }
    from = fd + 1;
  }
  if (syscall(SYS_close_range, 1024u, ~0u, 0) != 0 && errno != ENOSYS) return -1;
  return 0;
}

int main(int argc, char** argv) {
  enum { kSeccompFd = 9 };
  char** args;
  int i;
  if (argc < 9 || strcmp(argv[7], "--") != 0) {
    fprintf(stderr, "usage: lab-jail CPU_SECONDS ADDRESS_BYTES FILE_BYTES PROCESSES UID CGROUP_PROCS -- COMMAND ARGS...\n");
    return 125;
  }
  if (geteuid() == 0 && join_groups(argv[6])) return die("cannot join the jail's control groups");
  if (limit(RLIMIT_CPU, argv[1]) || limit(RLIMIT_AS, argv[2]) || limit(RLIMIT_FSIZE, argv[3]) ||
      limit(RLIMIT_NPROC, argv[4]) || limit(RLIMIT_NOFILE, "256") || limit(RLIMIT_CORE, "0"))
    return die("cannot set a limit");
  if (geteuid() == 0) {
    char* end = NULL;
    const unsigned long uid = strcmp(argv[5], "-") == 0 ? 65534ul : strtoul(argv[5], &end, 10);
    if (end && (*end || !*argv[5] || uid == 0)) {
      errno = EINVAL;
      return die("the jail's user");
    }
    if (setgroups(0, NULL) || setresgid((gid_t)uid, (gid_t)uid, (gid_t)uid) || setresuid((uid_t)uid, (uid_t)uid, (uid_t)uid))
      return die("cannot become the jail's user");
  }
  if (seccomp_filter(kSeccompFd)) return die("cannot make the seccomp filter");
  if (close_others(kSeccompFd, argc, argv)) return die("cannot close the descriptors the jail does not hand on");
  /* bwrap --seccomp 9 ARGS...: bubblewrap reads the filter and applies it to the program alone. */
  args = calloc((size_t)argc, sizeof *args);
  if (!args) return die("out of memory");
  args[0] = argv[8];
  args[1] = "--seccomp";
  args[2] = "9";
  for (i = 9; i < argc; ++i) args[i - 6] = argv[i];
  args[argc - 6] = NULL;
  execv(argv[8], args);
  return die(argv[8]);
}
