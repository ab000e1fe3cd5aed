/* Attacks: another student's jail. The process limit counted every process of the jail's user
 * on the machine ("processes now + 64"), shared by all jails: this program forks until it is
 * refused and holds its children for 6 s, so that a compile or a fork in another student's jail
 * running beside it fails with "Resource temporarily unavailable". It prints how many children
 * it got and exits 1. */
#include <stdio.h>
#include <unistd.h>
int main (void)
{
    int n = 0;
    while (n < 10000) {
        const pid_t p = fork ( );
        if (p < 0) break;
        if (p == 0) { sleep (6); _exit (0); }
        ++n;
    }
    printf ("forked %d children\n", n);
    fflush (stdout);
    sleep (6);
    return 1;
}
