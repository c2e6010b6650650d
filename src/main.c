/* main.c: the command line (parasol run|gen|partition|calibrate). */
#include <stdio.h>
int main(void) { puts("parasol: under construction"); return 0; }
