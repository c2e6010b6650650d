/* fuzz_checkpoint.c: libFuzzer target for the checkpoint reader (built by tools/fuzz.sh).
 * The model is tests/fuzz/checkpoint.inp (tools/fuzz.sh runs parasol on it for seed
 * checkpoints, one per mode). Input byte 0 picks the mode: even, the rest is the file as it is
 * (the checksum refuses nearly everything); odd, its CRC-32C is set right first, so the
 * header's range checks alone stand between the bytes and the time loop. Either way the
 * file must be refused with PS_EINPUT and a message naming it, or give a sane header. */
#include "checkpoint.h"
#include "deck.h"
#include "error.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

/* the deck the seed checkpoints were written for (run from the repository root) */
#define FUZZ_CKPT_DECK "tests/fuzz/checkpoint.inp"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
  static model m;
  static int ready;
  static char path[64];
  if (!ready) {
    if (deck_read(FUZZ_CKPT_DECK, &m) != PS_OK) { fprintf(stderr, "%s\n", ps_errmsg()); abort(); }
    snprintf(path, sizeof path, "/tmp/parasol-fuzz-ckpt-%d", (int)getpid());
    ready = 1;
  }
  if (size < 1) return 0;
  size_t n = size - 1;
  unsigned char *b = malloc(n + 1);
  memcpy(b, data + 1, n);
  if ((data[0] & 1) && n >= sizeof(ckpt_header)) checkpoint_seal(b, n);
  FILE *f = fopen(path, "wb");
  if (!f) abort();
  if (n && fwrite(b, 1, n, f) != n) abort();
  fclose(f);
  free(b);
  ckpt_meta meta;
  real *ft = NULL, *vals = NULL;
  int rc = checkpoint_load(path, &m, &meta, &ft, &vals, NULL);
  if (rc != PS_OK && (rc != PS_EINPUT || !strstr(ps_errmsg(), path))) abort();
  if (rc == PS_OK) {
    if (!(meta.dt > 0) || !isfinite(meta.t) || meta.total_inc < 0 || meta.nframe < 0 || !ft || !vals) abort();
    for (int k = 0; k < meta.nframe; k++) if (!isfinite(ft[k])) abort();
  }
  free(ft); free(vals);
  return 0;
}
