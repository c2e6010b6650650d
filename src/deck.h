/* deck.h: the Abaqus-style keyword deck reader (DESIGN §8, docs/INPUT.md). */
#ifndef PARASOL_DECK_H
#define PARASOL_DECK_H

#include <stddef.h>
#include "model.h"

/* Read a deck into m (model_init is done here). On error: m is left destroyed/empty,
 * ps_errmsg() holds "PATH:LINE: message" (or "PATH: message" when no line applies) and
 * PS_EINPUT is returned. Never crashes on any input. */
int deck_read(const char *path, model *m);
/* The same from memory; name stands in for the path in messages. */
int deck_read_buffer(const char *name, const char *buf, size_t len, model *m);

#endif
