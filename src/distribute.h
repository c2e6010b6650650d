/* distribute.h: ship the global model from rank 0 to every rank. */
#ifndef PARASOL_DISTRIBUTE_H
#define PARASOL_DISTRIBUTE_H

#include <mpi.h>
#include "model.h"

/* Collective. On rank 0, m is the model the reader built; elsewhere m is filled.
 * The model travels as one packed buffer (MPI_Bcast in chunks under 2 GiB). */
void distribute_model(MPI_Comm comm, model *m);

#endif
