/* t600_scene_options.c: scene_generate's option parsing: unknown scene or key, bad values,
 * the exact messages, and that every scene generates with its defaults. */
#include "t600_scenetest.h"

#define ARGS(...) (sizeof((char *[]){__VA_ARGS__}) / sizeof(char *)), (char *[]){__VA_ARGS__}

int main(void)
{
  td_expect_error("bogus", 0, NULL, "gen: unknown scene 'bogus' (scenes: airbag airbag-classic hencky catenary g12)");
  td_expect_error("airbag", ARGS("--nx", "4"),
                  "gen airbag: unknown key '--nx' (keys: --n --side --steps --dt --alpha --pressure --ramp "
                  "--thickness --E --nu --density --damping --wrinkle --prestress --output-frequency --print --auto --error-tol --dt-max --hourglass)");
  td_expect_error("airbag", ARGS("--n", "abc"), "gen airbag: --n must be an even integer in [2, 4000], got 'abc'");
  td_expect_error("airbag", ARGS("--n", "7"), "gen airbag: --n must be an even integer in [2, 4000], got '7'");
  td_expect_error("airbag", ARGS("--n", "4x"), "gen airbag: --n must be an even integer in [2, 4000], got '4x'");
  td_expect_error("airbag", ARGS("--n", "0"), "gen airbag: --n must be an even integer in [2, 4000], got '0'");
  td_expect_error("airbag", ARGS("--n"), "gen airbag: --n needs a value");
  td_expect_error("airbag", ARGS("n", "4"), "gen airbag: expected --key value, got 'n'");
  td_expect_error("airbag", ARGS("--dt", "nan"), "gen airbag: --dt must be a finite number > 0, got 'nan'");
  td_expect_error("airbag", ARGS("--dt", "inf"), "gen airbag: --dt must be a finite number > 0, got 'inf'");
  td_expect_error("airbag", ARGS("--dt", "0"), "gen airbag: --dt must be a finite number > 0, got '0'");
  td_expect_error("airbag", ARGS("--dt", "1e999"), "gen airbag: --dt must be a finite number > 0, got '1e999'");
  td_expect_error("airbag", ARGS("--nu", "0.6"), "gen airbag: --nu must be a finite number in (-1, 0.5], got '0.6'");
  td_expect_error("airbag", ARGS("--alpha", "0.1"),
                  "gen airbag: --alpha must be a finite number in [-0.3333333333333333, 0], got '0.1'");
  td_expect_error("airbag", ARGS("--wrinkle", "2"), "gen airbag: --wrinkle must be an integer in [0, 1], got '2'");
  td_expect_error("airbag", ARGS("--damping", "-1"), "gen airbag: --damping must be a finite number >= 0, got '-1'");
  td_expect_error("catenary", ARGS("--length", "9"),
                  "gen catenary: --length must be > --span, got length 9 and span 10");
  td_expect_error("catenary", ARGS("--n", "1"), "gen catenary: --n must be an integer in [2, 10000000], got '1'");
  td_expect_error("hencky", ARGS("--type", "M3D5"), "gen hencky: --type must be one of M3D3|M3D4|M3D9|M3D6|M3D8, got 'M3D5'");
  td_expect_error("hencky", ARGS("--n", "5"), "gen hencky: --n must be an even integer in [2, 20000], got '5'");
  td_expect_error("airbag-classic", ARGS("--quarter", "yes"),
                  "gen airbag-classic: --quarter must be an integer in [0, 1], got 'yes'");
  td_expect_error("g12", ARGS("--vent", "20"), "gen g12: --vent must be < --radius, got vent 20 and radius 9.7536");
  td_expect_error("g12", ARGS("--gores", "2"), "gen g12: --gores must be an integer in [3, 100000], got '2'");

  /* later values win, keys are case-sensitive, choices are not */
  td_deck d;
  T_CHECK(td_gen(&d, "hencky", ARGS("--type", "m3d9", "--n", "4", "--n", "2")) == 0, "%s", ps_errmsg());
  T_CHECK(td_count_type(&d, "M3D9") == 2 * 2 + 4 * 2 * 1, "M3D9 count %d", td_count_type(&d, "M3D9"));
  td_free(&d);
  td_expect_error("hencky", ARGS("--N", "4"),
                  "gen hencky: unknown key '--N' (keys: --n --rings --core --type --radius --thickness --E --nu "
                  "--pressure --prestress --inc --output-frequency --print)");

  /* every scene generates with its defaults, and the help lists it */
  const char *names[] = {"airbag", "airbag-classic", "hencky", "catenary", "g12"};
  char *help = NULL;
  size_t hlen = 0;
  FILE *f = open_memstream(&help, &hlen);
  scene_list(f);
  fclose(f);
  for (int s = 0; s < 5; s++) {
    int rc = td_gen(&d, names[s], 0, NULL);
    T_CHECK(rc == 0, "gen %s: %s", names[s], ps_errmsg());
    T_CHECK(d.nel > 0 && d.nnode > 0, "gen %s: empty deck", names[s]);
    T_CHECK(td_keyword(&d, "HEADING", 0) && d.kws[0].kw[0] && !strcmp(d.kws[0].kw, "HEADING"),
            "gen %s: deck must open with *HEADING", names[s]);
    T_CHECK(td_keyword(&d, "STEP", 0) && td_keyword(&d, "END STEP", 0), "gen %s: no step", names[s]);
    char pat[64];
    snprintf(pat, sizeof pat, "  %s ", names[s]);
    T_CHECK(strstr(help, pat) != NULL, "scene_list lacks %s", names[s]);
    td_free(&d);
  }
  free(help);
  return t_fail ? 1 : 0;
}
