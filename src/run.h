/* run.h: the `parasol run` command as a library call (argv after "run"). Collective over
 * MPI_COMM_WORLD. Returns PS_OK, PS_EINPUT or PS_ENUMERIC; the message is ps_errmsg(). */
#ifndef PARASOL_RUN_H
#define PARASOL_RUN_H

int run_command(int argc, char **argv);

#endif
