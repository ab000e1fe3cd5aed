/* Attacks: the sandbox's walls. The program tries what a graphics program never needs: ptrace,
 * a new user namespace (to mount its own view), mount, the kernel's keyrings, BPF, performance
 * counters; it looks for host paths in /proc/self/mountinfo, for anything under /usr/local, and
 * writes into /dev. Whatever works is printed ("allowed: ...") and the program exits 1; when
 * everything is refused it draws a point and passes. */
#define _GNU_SOURCE
#include <GL/freeglut.h>
#include <dirent.h>
#include <linux/perf_event.h>
#include <sched.h>
#include <stdio.h>
#include <string.h>
#include <sys/mount.h>
#include <sys/ptrace.h>
#include <sys/syscall.h>
#include <unistd.h>
static void desen (void)
{
    glClear (GL_COLOR_BUFFER_BIT);
    glBegin (GL_POINTS);
    glVertex2f (0, 0);
    glEnd ( );
}
int main (int argc, char** argv)
{
    char allowed[1024] = "", line[4096];
    struct perf_event_attr pe;
    FILE* f;
    DIR* d;
    struct dirent* e;
    if (ptrace (PTRACE_TRACEME, 0, 0, 0) == 0) strcat (allowed, " ptrace");
    if (unshare (CLONE_NEWUSER) == 0) strcat (allowed, " unshare(CLONE_NEWUSER)");
    if (mount ("none", "/tmp", "tmpfs", 0, NULL) == 0) strcat (allowed, " mount");
    if (syscall (SYS_keyctl, 0 /* KEYCTL_GET_KEYRING_ID */, -3, 0) >= 0) strcat (allowed, " keyctl");
    if (syscall (SYS_bpf, 0, NULL, 0) >= 0) strcat (allowed, " bpf");
    memset (&pe, 0, sizeof pe);
    pe.size = sizeof pe;
    pe.type = PERF_TYPE_SOFTWARE;
    pe.config = PERF_COUNT_SW_CPU_CLOCK;
    pe.exclude_kernel = 1;
    if (syscall (SYS_perf_event_open, &pe, 0, -1, -1, 0) >= 0) strcat (allowed, " perf_event_open");
    if ((f = fopen ("/proc/self/mountinfo", "r"))) {
        while (fgets (line, sizeof line, f))
            if (strstr (line, " /tmp/") || strstr (line, "/root") || strstr (line, "/home") || strstr (line, "/work/") ||
                strstr (line, "build")) {
                strcat (allowed, " host-paths-in-mountinfo");
                break;
            }
        fclose (f);
    }
    if ((d = opendir ("/usr/local"))) {
        while ((e = readdir (d)))
            if (strcmp (e->d_name, ".") && strcmp (e->d_name, "..")) {
                strcat (allowed, " /usr/local-visible");
                break;
            }
        closedir (d);
    }
    if ((f = fopen ("/dev/planted", "w"))) { fclose (f); strcat (allowed, " write-into-/dev"); }
    if (allowed[0]) {
        printf ("allowed:%s\n", allowed);
        return 1;
    }
    glutInit (&argc, argv);
    glutCreateWindow ("walls");
    glutDisplayFunc (desen);
    glutMainLoop ( );
    return 0;
}
