#!/bin/sh
# t970_layers: the includes of src/, kernels/ and balance/ follow the README's layer table
# (tools/layers.sh): none from a lower layer to a higher one, no circle, every file in a layer.
# And the checker sees what it is for: on a copy of the tree with a kernel that includes
# ebe.h, lbsr.c including ebe.h back (ebe.c includes lbsr.h), a file in no layer and an
# include of a missing header, it fails and names each FILE:LINE.
. tests/lib/common.sh
sh tools/layers.sh > "$T/ok.log" 2>&1 || fail "the tree breaks its layers: $(cat "$T/ok.log")"
[ -s "$T/ok.log" ] && fail "tools/layers.sh passed but printed: $(cat "$T/ok.log")"
mkdir "$T/tree"
cp -r src kernels balance README.md "$T/tree/"
c=$(grep -n '^#include "kernel.h"' "$T/tree/kernels/cable.c" | head -n 1 | cut -d: -f1)
[ -n "$c" ] || fail "kernels/cable.c includes no kernel.h to put a line after"
sed -i "${c}a #include \"ebe.h\"" "$T/tree/kernels/cable.c"
l=$(grep -n '^#include "lbsr.h"' "$T/tree/src/lbsr.c" | head -n 1 | cut -d: -f1)
sed -i "${l}a #include \"ebe.h\"" "$T/tree/src/lbsr.c"
: > "$T/tree/src/stray.c"
echo '#include "nothere.h"' >> "$T/tree/src/vec.c"
v=$(wc -l < "$T/tree/src/vec.c")
sh tools/layers.sh "$T/tree" > "$T/bad.log" 2>&1 && fail "tools/layers.sh passed a broken tree"
grep -q "^kernels/cable.c:$((c + 1)): includes src/ebe.h (layer [0-9]*, .*) from layer [0-9]* (kernels)\$" "$T/bad.log" ||
  fail "no upward include named at kernels/cable.c:$((c + 1)): $(cat "$T/bad.log")"
grep -q "src/lbsr.c:$((l + 1)): includes src/ebe\$" "$T/bad.log" || fail "no circle through src/lbsr.c:$((l + 1)): $(cat "$T/bad.log")"
grep -q "src/ebe.c:[0-9]*: includes src/lbsr\$" "$T/bad.log" || fail "the circle does not name ebe.c's include: $(cat "$T/bad.log")"
grep -q "^src/stray.c:1: in no layer" "$T/bad.log" || fail "src/stray.c not named: $(cat "$T/bad.log")"
grep -q "^src/vec.c:$v: \"nothere.h\" not found" "$T/bad.log" || fail "missing header not named: $(cat "$T/bad.log")"
exit 0
