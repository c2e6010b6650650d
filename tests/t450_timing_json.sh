#!/bin/sh
# t450_timing_json: `run --timing-json F` on small runs writes what issue 3 lists:
#   - top-level keys "ranks", "threads", "strategy", "model" (nodes, elements, equations as in
#     the deck), "phases" (each with name, calls, cpu_min/avg/max, wall_min/avg/max), "counts"
#     (steps, newton_iterations, gmres_iterations, messages, bytes); "Total" is the last phase;
#   - ranks and threads are what was asked; counts.steps is the number of steps run and
#     newton_iterations equals the run's verification line;
#   - the top-level phases (no parent) add up to Total within 5 %, in wall and in CPU time;
#   - a membranes-only deck (airbag) spends nothing on cables: "cable kernels" absent or 0 calls,
#     while the membrane kernels have calls; a cables-only deck (catenary, 200 steps) the other
#     way round; the mixed deck tests/t420_mixed.inp has calls in both;
#   - serial: messages = bytes = 0; 2 ranks: messages > 0 and bytes > 0.
PARASOL=${PARASOL:-build/parasol}
dir=$(mktemp -d) || exit 1
trap 'rm -rf "$dir"' EXIT
export OMP_WAIT_POLICY=PASSIVE
fail=0
err() { echo "t450_timing_json: $*"; fail=1; }

# the airbag 12 x 12, 30 steps (~3 ms increments), the catenary of 80 elements and the mixed
# deck on 2 ranks (~0.5 ms increments): the rows cover 98-99 % of Total on this project's VM
# (src/timing.c now_phase: one CPU-clock read per row call, none left between the rows); the
# 5 % bound leaves room for a slower machine's system calls
"$PARASOL" gen airbag --n 12 --steps 30 > "$dir/a.inp" || exit 1
"$PARASOL" gen catenary --steps 200 --n 80 > "$dir/c.inp" || exit 1
# the mixed deck (29 elements), 40 steps
sed '106s/^1e-3, 0.01$/1e-3, 0.04/' "$(dirname "$0")/t420_mixed.inp" > "$dir/m.inp" || exit 1
grep -q '^1e-3, 0.04$' "$dir/m.inp" || { echo "t450: the mixed deck's step line moved"; exit 1; }

# check JSON NP THREADS STEPS NODES ELEMENTS VERIFY_LOG MEMBRANE(0/1) CABLE(0/1); SUM=0: no phase-sum bound
check() {
  j=$1
  [ -s "$j" ] || { err "$j: not written"; return; }
  tr '\n' ' ' < "$j" | awk -v np="$2" -v th="$3" -v steps="$4" -v nodes="$5" -v elems="$6" \
      -v newton="$(sed -n 's/^verification: .* \([0-9][0-9]*\) Newton iterations.*/\1/p' "$7")" \
      -v mem="$8" -v cab="$9" -v sum="${SUM:-1}" -v name="$(basename "$j")" '
    function bad(s) { printf "%s: %s\n", name, s; nbad++ }
    function num(s, key,   m) {   # value of "key": number in s, or "" if absent
      if (!match(s, "\"" key "\": *-?[0-9.eE+-]+")) return ""
      m = substr(s, RSTART, RLENGTH); sub(/^[^:]*: */, "", m); return m + 0 }
    function has(s, key) { return index(s, "\"" key "\":") > 0 }
    {
      s = $0
      if (s !~ /^ *\{/ || s !~ /\} *$/) bad("not a JSON object")
      split("ranks threads strategy model phases counts", k, " ")
      for (i = 1; i <= 6; i++) if (!has(s, k[i])) bad("no \"" k[i] "\"")
      if (num(s, "ranks") != np) bad("ranks " num(s, "ranks") ", want " np)
      if (num(s, "threads") != th) bad("threads " num(s, "threads") ", want " th)
      if (!match(s, /"strategy": *"[^"]+"/)) bad("strategy is not a string")
      if (!match(s, /"model": *\{[^}]*\}/)) bad("model is not an object"); else {
        mo = substr(s, RSTART, RLENGTH)
        if (num(mo, "nodes") != nodes) bad("model nodes " num(mo, "nodes") ", want " nodes)
        if (num(mo, "elements") != elems) bad("model elements " num(mo, "elements") ", want " elems)
        if (num(mo, "equations") == "") bad("model has no equations")
      }
      if (!match(s, /"counts": *\{[^}]*\}/)) bad("counts is not an object"); else {
        co = substr(s, RSTART, RLENGTH)
        split("steps newton_iterations gmres_iterations messages bytes", c, " ")
        for (i = 1; i <= 5; i++) if (num(co, c[i]) == "") bad("counts has no " c[i])
        if (num(co, "steps") != steps) bad("counts.steps " num(co, "steps") ", want " steps)
        if (newton == "" || num(co, "newton_iterations") != newton) bad("newton_iterations " num(co, "newton_iterations") ", verification line says " newton)
        if (!(num(co, "gmres_iterations") >= num(co, "newton_iterations"))) bad("fewer GMRES than Newton iterations")
        if (np == 1 && (num(co, "messages") != 0 || num(co, "bytes") != 0)) bad("serial run counts messages/bytes")
        if (np > 1 && !(num(co, "messages") > 0 && num(co, "bytes") > 0)) bad("parallel run counts no messages/bytes")
      }
      if (!match(s, /"phases": *\[[^]]*\]/)) { bad("phases is not an array"); exit 1 }
      ph = substr(s, RSTART, RLENGTH); n = 0; last = ""
      while (match(ph, /\{[^}]*\}/)) {
        p = substr(ph, RSTART, RLENGTH); ph = substr(ph, RSTART + RLENGTH); n++
        if (!match(p, /"name": *"[^"]*"/)) { bad("a phase without name"); continue }
        nm = substr(p, RSTART, RLENGTH); sub(/^"name": *"/, "", nm); sub(/"$/, "", nm); last = nm
        split("calls cpu_min cpu_avg cpu_max wall_min wall_avg wall_max", f, " ")
        for (i = 1; i <= 7; i++) if (num(p, f[i]) == "") bad("phase " nm " has no " f[i])
        calls[nm] = num(p, "calls")
        if (nm == "Total") { Tw = num(p, "wall_avg"); Tc = num(p, "cpu_avg") }
        else if (p ~ /"parent": *null/ || p !~ /"parent"/) { sw += num(p, "wall_avg"); sc += num(p, "cpu_avg") }
      }
      if (n < 5) bad("only " n " phases")
      if (last != "Total") bad("last phase is \"" last "\", not Total")
      if (!(Tw > 0 && Tc > 0)) bad("Total has no time")
      else if (sum) {
        if (sw < 0.95 * Tw || sw > 1.05 * Tw) bad(sprintf("top-level phases sum to %.4g s wall, Total %.4g s", sw, Tw))
        if (sc < 0.95 * Tc || sc > 1.05 * Tc) bad(sprintf("top-level phases sum to %.4g s CPU, Total %.4g s", sc, Tc))
      }
      if (mem && !(calls["membrane kernels"] > 0)) bad("membrane kernels have no calls")
      if (!mem && calls["membrane kernels"] > 0) bad("a deck without membranes calls the membrane kernels " calls["membrane kernels"] " times")
      if (cab && !(calls["cable kernels"] > 0)) bad("cable kernels have no calls")
      if (!cab && calls["cable kernels"] > 0) bad("a deck without cables calls the cable kernels " calls["cable kernels"] " times")
    }
    END { exit nbad > 0 }' > "$dir/check.txt" || err "$(cat "$dir/check.txt")"
}

run() { # label np threads deck
  timeout 60 mpirun --oversubscribe -np "$2" "$PARASOL" run "$4" --out "$dir/$1" --threads "$3" \
    --timing-json "$dir/$1.json" > "$dir/$1.log" 2>&1 || { err "$1: run failed"; tail -5 "$dir/$1.log"; }
}

run a1 1 1 "$dir/a.inp";  check "$dir/a1.json" 1 1 30 290 288 "$dir/a1.log" 1 0
run a2 2 1 "$dir/a.inp";  check "$dir/a2.json" 2 1 30 290 288 "$dir/a2.log" 1 0
run a12 1 2 "$dir/a.inp"; check "$dir/a12.json" 1 2 30 290 288 "$dir/a12.log" 1 0
run c1 1 1 "$dir/c.inp";  check "$dir/c1.json" 1 1 200 81 80 "$dir/c1.log" 0 1
run m2 2 1 "$dir/m.inp";  check "$dir/m2.json" 2 1 40 34 29 "$dir/m2.log" 1 1
exit $fail
