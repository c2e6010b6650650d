#!/bin/sh
# fuzz.sh: build the deck reader's libFuzzer target and run it for FUZZ_SECONDS (default 60).
#   tools/fuzz.sh                 fuzz; new inputs go to build/fuzz/corpus, seeds read from tests/fuzz/corpus
#   FUZZ_MERGE=1 tools/fuzz.sh    afterwards merge what was found into tests/fuzz/corpus (minimized)
#   FUZZ_JOBS=N                   N fuzzing processes (libFuzzer -fork=N; default 1, the machine is shared)
# A crash leaves build/fuzz/crash-* (and the script exits non-zero): turn it into a deck in
# tests/decks/bad/ with its .expect, fix the reader, rerun.
set -eu
cd "$(dirname "$0")/.."
SECONDS_TO_RUN=${FUZZ_SECONDS:-60}
CC_FUZZ=${CC_FUZZ:-clang}
OUT=build/fuzz
mkdir -p "$OUT/corpus" "$OUT/seeds" tests/fuzz/corpus
# seeds: the good decks (kept in tests/fuzz/corpus too) and the bad ones, which reach every
# error path; the committed corpus is tests/fuzz/corpus (FUZZ_MERGE=1 refreshes it)
for f in tests/decks/good/*.inp; do cp "$f" tests/fuzz/corpus/; done
for f in tests/decks/bad/*.inp; do cp "$f" "$OUT/seeds/"; done
$CC_FUZZ -std=c11 -g -O1 -D_POSIX_C_SOURCE=200809L -D_DEFAULT_SOURCE \
  -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer \
  tests/fuzz/fuzz_deck.c src/deck.c src/model.c src/error.c kernels/kernel.c -lm -o "$OUT/fuzz_deck"
# the scene generators' option parsing: a second target, run for the same time
$CC_FUZZ -std=c11 -g -O1 -D_POSIX_C_SOURCE=200809L -D_DEFAULT_SOURCE \
  -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer \
  tests/fuzz/fuzz_scene.c src/scenes/*.c src/error.c -lm -o "$OUT/fuzz_scene"
mkdir -p "$OUT/scene-corpus" tests/fuzz/scene-corpus
printf '\000--n 10 --steps 5' > tests/fuzz/scene-corpus/airbag
printf '\004--gores 8 --hold 0 --dt 1e-3' > tests/fuzz/scene-corpus/g12
printf '\002--type M3D9 --n 4 --pressure 1e3' > tests/fuzz/scene-corpus/hencky
status=0
# one process by default (libFuzzer's -jobs mode would write fuzz-N.log into the current folder)
jobs=""
[ "${FUZZ_JOBS:-1}" -gt 1 ] && jobs="-fork=${FUZZ_JOBS}"
"$OUT/fuzz_deck" -max_total_time="$SECONDS_TO_RUN" -max_len=8192 -timeout=10 -rss_limit_mb=2048 \
  -dict=tests/fuzz/deck.dict $jobs \
  -artifact_prefix="$OUT/" -print_final_stats=1 "$OUT/corpus" tests/fuzz/corpus "$OUT/seeds" || status=$?
"$OUT/fuzz_scene" -max_total_time="$SECONDS_TO_RUN" -max_len=512 -timeout=10 -rss_limit_mb=2048 \
  -artifact_prefix="$OUT/scene-" -print_final_stats=1 "$OUT/scene-corpus" tests/fuzz/scene-corpus || status=$?
if [ "${FUZZ_MERGE:-0}" = 1 ] && [ "$status" = 0 ]; then
  rm -rf "$OUT/merged" && mkdir -p "$OUT/merged"
  "$OUT/fuzz_deck" -merge=1 -max_len=8192 "$OUT/merged" tests/fuzz/corpus "$OUT/corpus" "$OUT/seeds"
  for f in "$OUT"/merged/*; do [ -f "$f" ] && cp "$f" tests/fuzz/corpus/; done
fi
exit "$status"
