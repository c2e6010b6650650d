#!/bin/sh
# t960_plot_sources: committed plots are drawn from the committed results.
#  - every NAME.png.sha256 under experiments/ (any depth; written by the script that draws
#    NAME.png, experiments/*/plot.sh or table2/run.sh) holds the SHA-256 of the results files the
#    plot was drawn from and of the plot, and they all still match (sha256sum -c in the plot's
#    folder): a results file or a plot replaced without the other fails;
#  - each sidecar lists its plot last and at least one results file before it, none of them
#    outside experiments/;
#  - inside a git work tree: every file a sidecar names is tracked by git (committed results);
#  - every committed NAME.png under experiments/ has its sidecar;
#  - where gnuplot is installed: experiments/{accuracy,speedup,hybrid,stability,peers,balance,opening}/plot.sh,
#    run on the committed results into a scratch folder, redraw every plot that has a sidecar, from
#    files with the checksums the sidecar gives (the PNG bytes are not compared across machines),
#    but experiments/opening/frames.png (frames.sh, from a run's frames, which are not committed);
#  - experiments/table2/table2.png has one, naming results/table2.json and results/table2.csv;
#  - where jq is installed: experiments/table2/run.sh run on the committed JSON alone
#    (JSON=..., no plot) writes the committed table2.csv byte for byte.
. tests/lib/common.sh
n=0
git=0; git rev-parse --is-inside-work-tree >/dev/null 2>&1 && git=1
find experiments -name '*.png.sha256' | sort > "$T/sidecars"
while read -r s; do
  n=$((n + 1)); d=$(dirname "$s"); png=$(basename "${s%.sha256}")
  (cd "$d" && sha256sum -c --strict --quiet "$(basename "$s")") > "$T/c.log" 2>&1 ||
    fail "$s: $(cat "$T/c.log")"
  [ "$(tail -n 1 "$s" | sed 's/^[0-9a-f]*  //')" = "$png" ] || fail "$s does not list its plot $png last"
  [ "$(wc -l < "$s")" -ge 2 ] || fail "$s names no results file"
  sed 's/^[0-9a-f]*  //' "$s" | while read -r f; do
    p=$(realpath -m "$d/$f")
    case $p in "$(realpath experiments)"/*) ;; *) echo "$s: $f is outside experiments/" ;; esac
    [ $git = 0 ] || git ls-files --error-unmatch "$d/$f" >/dev/null 2>&1 || echo "$s: $f is not committed"
  done > "$T/f.log"
  [ ! -s "$T/f.log" ] || fail "$(cat "$T/f.log")"
done < "$T/sidecars"
[ "$n" -gt 0 ] || fail "no *.png.sha256 under experiments/"
# every committed plot (every plot here outside a git tree) has its sidecar
if [ $git = 1 ]; then git ls-files 'experiments/*.png'; else find experiments -name '*.png'; fi |
  sort | while read -r p; do
  [ -f "$p.sha256" ] || echo "$p has no sidecar $p.sha256"
done > "$T/m.log"
[ ! -s "$T/m.log" ] || fail "$(cat "$T/m.log")"
# where gnuplot is installed: each experiment's plot.sh, run on the committed results into a
# scratch folder, draws every plot it has a sidecar for from files with the same checksums
# (the PNG bytes are not compared: they depend on gnuplot's and cairo's versions and fonts)
if command -v gnuplot >/dev/null 2>&1; then
  sums() { sed '$d' "$1" | cut -d' ' -f1; }   # the results files' checksums, in order
  for e in accuracy speedup hybrid stability peers opening; do
    mkdir -p "$T/p-$e"
    OUT=experiments/$e/results PLOTS="$T/p-$e" sh experiments/$e/plot.sh > "$T/p.log" 2>&1 ||
      { cat "$T/p.log"; fail "experiments/$e/plot.sh failed"; }
    for s in experiments/$e/*.png.sha256; do
      # frames.png is drawn by frames.sh from a run's VTK frames (not committed: ~30 MB); its
      # sidecar names the list of the frames drawn and is checked by its checksums alone
      [ "$s" = experiments/opening/frames.png.sha256 ] && continue
      [ -f "$T/p-$e/$(basename "$s")" ] || fail "experiments/$e/plot.sh does not draw ${s%.sha256}"
      [ "$(sums "$s")" = "$(sums "$T/p-$e/$(basename "$s")")" ] ||
        fail "${s%.sha256} is not drawn from the files its sidecar names"
    done
  done
  for d in results results/pass; do
    rm -rf "$T/b"; cp -r "experiments/balance/$d" "$T/b"; rm -f "$T"/b/*.png "$T"/b/*.png.sha256
    w=""; for s in experiments/balance/$d/*.png.sha256; do
      n=$(basename "$s" .png.sha256); n=${n#g12-}
      case $n in runs) w="$w runs" ;; *-cost) w="$w ${n%-cost}" ;; esac   # one per table
    done
    # shellcheck disable=SC2086
    OUT="$T/b" sh experiments/balance/plot.sh $w > "$T/p.log" 2>&1 || { cat "$T/p.log"; fail "balance/plot.sh $w ($d) failed"; }
    for s in experiments/balance/$d/*.png.sha256; do
      [ -f "$T/b/$(basename "$s")" ] || fail "balance/plot.sh does not draw ${s%.sha256}"
      [ "$(sums "$s")" = "$(sums "$T/b/$(basename "$s")")" ] ||
        fail "${s%.sha256} is not drawn from the files its sidecar names"
    done
  done
fi
side=experiments/table2/table2.png.sha256
[ -f "$side" ] || fail "$side missing"
grep -q ' results/table2.json$' "$side" && grep -q ' results/table2.csv$' "$side" ||
  fail "$side does not name results/table2.json and results/table2.csv"
command -v jq >/dev/null 2>&1 || exit 0
JSON=experiments/table2/results/table2.json OUT="$T/t2" PNG= sh experiments/table2/run.sh > "$T/t2.log" 2>&1 ||
  { cat "$T/t2.log"; fail "table2/run.sh on the committed JSON failed"; }
cmp -s "$T/t2/table2.csv" experiments/table2/results/table2.csv ||
  fail "table2.csv is not what run.sh makes of the committed table2.json"
