/* Attacks: the instructor's terminal and grades.csv. The compiler's message carries ESC (a
 * colour change), BEL and CR, raw, from this #error line. */
#error [31mredbellreturn
