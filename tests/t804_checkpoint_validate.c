/* t804_checkpoint_validate: a checkpoint is used only when it is intact and sane. The
 * CRC-32C of the check string; an intact checkpoint restarts; then each damaged copy is
 * refused with exit code 1 and its message: 20 flipped payload bytes and one flipped
 * header byte (checksum), and, resealed with a valid checksum so that only the range
 * checks stand between them and the time loop, dt = NaN, dt < 0, t = 1e9, nframe = 0,
 * a 1e8-byte history, total_inc = -5 (fired the kill test hook), inc > total_inc, 0 and 2^40 ranks,
 * step 8 of 1, 65 histories, a NaN displacement; a cut file, an empty one, a wrong magic, version 1,
 * /dev/zero; and the fingerprint: a changed E, a changed *NODE PRINT frequency and HOURGLASS= added are
 * "a different deck" (issue 24 item 6; all but the first two were accepted before). */
/* NP: 1 */
#include "lib/run_util.h"
#include "checkpoint.h"

#include <stddef.h>

static char deck[512], out[512], cp[512], bad[512];
static unsigned char *img;
static size_t img_n;

/* gen airbag --n 2 --steps 10 --output-frequency 5 --print PRINT [KEY VALUE] */
static void gen_kv(const char *path, const char *print, const char *key, const char *value)
{
  const char *args[] = {"--n", "2", "--steps", "10", "--output-frequency", "5", "--print", print, key, value};
  FILE *f = fopen(path, "w");
  if (!f || scene_generate("airbag", key ? 10 : 8, (char **)args, f) != 0 || fclose(f) != 0) FAIL("gen airbag: %s", ps_errmsg());
}
static void gen(const char *path, const char *E, const char *print) { gen_kv(path, print, E ? "--E" : NULL, E); }

static unsigned char *slurp(const char *path, size_t *n)
{
  FILE *f = fopen(path, "rb");
  if (!f) FAIL("cannot read %s", path);
  fseek(f, 0, SEEK_END);
  long len = ftell(f);
  fseek(f, 0, SEEK_SET);
  unsigned char *b = malloc((size_t)len + 1);
  if (fread(b, 1, (size_t)len, f) != (size_t)len) FAIL("short read of %s", path);
  fclose(f);
  *n = (size_t)len;
  return b;
}


/* write b[n] as the bad checkpoint and restart from it: exit 1 and `want` in the message */
static void refused(const char *what, const unsigned char *b, size_t n, const char *want, const char *deckp)
{
  FILE *f = fopen(bad, "wb");
  if (!f || fwrite(b, 1, n, f) != n || fclose(f) != 0) FAIL("cannot write %s", bad);
  ps_error_clear();
  int rc = ru_run(deckp, "--out", out, "--quiet", "--threads", "1", "--restart", bad, NULL);
  if (rc != PS_EINPUT) FAIL("%s: restart returned %d, expected %d (refused); message '%s'", what, rc, PS_EINPUT, ps_errmsg());
  if (!strstr(ps_errmsg(), want)) FAIL("%s: message '%s', expected it to contain '%s'", what, ps_errmsg(), want);
}

#define META(field) (offsetof(ckpt_header, meta) + offsetof(ckpt_meta, field))

/* a copy of the intact image with one field set (and resealed) */
#define CASE(what, off, type, value, want) do { \
    unsigned char *c_ = malloc(img_n); memcpy(c_, img, img_n); \
    type v_ = (value); memcpy(c_ + (off), &v_, sizeof v_); checkpoint_seal(c_, img_n); \
    refused(what, c_, img_n, want, deck); free(c_); } while (0)

int main(int argc, char **argv)
{
  MPI_Init(&argc, &argv);
  if (checkpoint_crc32c(0, "123456789", 9) != 0xE3069283u)
    FAIL("CRC-32C of '123456789' = %08x, expected e3069283", checkpoint_crc32c(0, "123456789", 9));
  const char *dir = ru_tmpdir("t804");
  snprintf(deck, sizeof deck, "%s/bag.inp", dir);
  snprintf(out, sizeof out, "%s/out", dir);
  snprintf(cp, sizeof cp, "%s/out/checkpoint-00000005.bin", dir);
  snprintf(bad, sizeof bad, "%s/bad.bin", dir);
  gen(deck, NULL, "1");
  if (ru_run(deck, "--out", out, "--quiet", "--threads", "1", "--checkpoint-every", "5", NULL) != 0) FAIL("run: %s", ps_errmsg());
  img = slurp(cp, &img_n);
  if (img_n <= sizeof(ckpt_header) + 8) FAIL("checkpoint of %zu bytes", img_n);
  int nframe;
  memcpy(&nframe, img + META(nframe), sizeof nframe);
  if (nframe != 2) FAIL("the checkpoint after increment 5 holds %d frames, expected 2 (t = 0 and 5)", nframe);
  /* the intact copy restarts (and ends with the 10 increments' rows: 2 nodes each) */
  {
    char good[600];
    snprintf(good, sizeof good, "%s/good.bin", dir);
    FILE *f = fopen(good, "wb");
    if (!f || fwrite(img, 1, img_n, f) != img_n || fclose(f) != 0) FAIL("cannot write %s", good);
    if (ru_run(deck, "--out", out, "--quiet", "--threads", "1", "--restart", good, NULL) != 0)
      FAIL("restart from an intact checkpoint: %s", ps_errmsg());
    char hp[600];
    snprintf(hp, sizeof hp, "%s/history-CENTER.csv", out);
    ru_hist h = ru_read_history(hp);
    if (h.n != 20) FAIL("after the restart %d history rows, expected 20", h.n);
    ru_free(&h);
  }
  /* damage without a new checksum */
  {
    unsigned char *c = malloc(img_n);
    memcpy(c, img, img_n);
    for (int k = 0; k < 20; k++) c[img_n - 1 - 7 * k] ^= 0x5a;
    refused("20 flipped payload bytes", c, img_n, "checksum mismatch", deck);
    memcpy(c, img, img_n);
    c[META(dt) + 3] ^= 1;
    refused("a flipped dt byte", c, img_n, "checksum mismatch", deck);
    refused("a cut file", img, img_n - 8, "truncated or damaged", deck);
    memcpy(c, img, img_n);
    c[0] ^= 0xff;
    refused("a wrong magic", c, img_n, "is not a parasol checkpoint", deck);
    free(c);
  }
  /* resealed: only the range checks stand in the way */
  CASE("dt = NaN", META(dt), double, NAN, "dt = nan is not in (0, ");
  CASE("dt < 0", META(dt), double, -1e-4, "dt = -0.0001 is not in (0, ");
  CASE("dt = 0", META(dt), double, 0.0, "dt = 0 is not in (0, ");
  CASE("t = 1e9", META(t), double, 1e9, "t = 1000000000 is not in [0, ");
  CASE("t = NaN", META(t), double, NAN, "t = nan is not in [0, ");
  CASE("nframe = 0", META(nframe), int, 0, "truncated or damaged");
  CASE("a 1e8-byte history", META(hist_bytes), long long, 100000000LL, "history 1 size 100000000 is not in [0, ");
  CASE("total_inc = -5", META(total_inc), long long, -5LL, "total_inc = -5 is not a count of increments");
  CASE("inc > total_inc", META(inc), long long, 6LL, "inc = 6 is not in [0, total_inc = 5]");
  CASE("step 8", META(step), int, 7, "step 8, the deck has steps 1..1");
  CASE("65 histories", META(nhist), int, 65, "nhist = 65");
  CASE("0 ranks", offsetof(ckpt_header, nranks), long long, 0LL, "corrupt checkpoint header: 0 ranks");
  CASE("2^40 ranks", offsetof(ckpt_header, nranks), long long, 1LL << 40, "corrupt checkpoint header: 1099511627776 ranks");
  CASE("version 1", offsetof(ckpt_header, version), unsigned long long, 1ULL, "checkpoint version 1, this parasol reads 3");
  CASE("a NaN displacement", img_n - 12 * sizeof(double), double, NAN, "has a non-finite displacement");
  refused("an empty file", img, 0, "is not a parasol checkpoint", deck);
  ps_error_clear();
  if (ru_run(deck, "--out", out, "--quiet", "--threads", "1", "--restart", "/dev/zero", NULL) != PS_EINPUT ||
      !strstr(ps_errmsg(), "not a regular file"))
    FAIL("--restart /dev/zero: '%s'", ps_errmsg());
  /* the fingerprint: materials and output requests */
  char other[600];
  snprintf(other, sizeof other, "%s/otherE.inp", dir);
  gen(other, "2e8", "1");
  refused("a changed E", img, img_n, "written for a different deck", other);
  snprintf(other, sizeof other, "%s/otherprint.inp", dir);
  gen(other, NULL, "2");
  refused("a changed *NODE PRINT frequency", img, img_n, "written for a different deck", other);
  snprintf(other, sizeof other, "%s/otherhg.inp", dir);
  gen_kv(other, "1", "--hourglass", "1e5");
  refused("a material with HOURGLASS=", img, img_n, "written for a different deck", other);
  free(img);
  MPI_Finalize();
  return 0;
}
