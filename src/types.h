/* types.h: the index and real types every parasol file shares. */
#ifndef PARASOL_TYPES_H
#define PARASOL_TYPES_H

#include <stdint.h>
#include <stddef.h>

typedef double real;    /* every floating-point value */
typedef int32_t lidx;   /* rank-local index (nodes, elements, dofs on one rank) */
typedef int64_t gidx;   /* global index or deck id (64-bit: decks may use huge ids) */

#define PARASOL_VERSION "0.1.0"

#endif
