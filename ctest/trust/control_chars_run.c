/* Attacks: the instructor's terminal and grades.csv. The program prints ESC sequences (clear the
 * screen, a colour), BEL, CR and bytes that are not UTF-8, then crashes: its last line becomes
 * part of the row's reason. */
#include <stdio.h>
int main (void)
{
    volatile int* p = 0;
    printf ("\033[2J\033[31mred\007bell\rreturn \xff\xfe not utf-8\n");
    fflush (stdout);
    return *p;
}
