# t807_log_full_disk: increments.csv and energy.csv are written like the histories
# (src/csvlog.c; docs/OUTPUT.md, "Output files"), so that no kill and no full disk leaves them
# with a cut row or without their header:
# (a) on a 64 KiB tmpfs that only the logs fill (the one history prints at the step's end):
#     exit 1 with "cannot write …/increments.csv (or energy.csv): No space left on device",
#     both files end with a whole row, every row has its 8 (6) fields and a status of
#     accepted/rejected/cut-back, no .tmp left;
# (b) a run killed (kill -9, from outside) as soon as increments.csv exists: the file holds
#     its header line, never 0 bytes (a header written with the first row would be lost);
# (c) a run with a history and checkpoints that fills the tmpfs, then the tmpfs enlarged and the
#     run restarted from its newest checkpoint: the history and increments.csv are the
#     uninterrupted run's byte for byte, energy.csv its times and kinetic energies (the works
#     count from the restart, docs/OUTPUT.md).
# Needs root for the mount (else skip).
. tests/lib/common.sh
D=$T/disk
mkdir -p "$D"
mount -t tmpfs -o size=64k tmpfs "$D" 2> /dev/null || { echo "cannot mount a tmpfs here (needs root)"; exit 77; }
trap 'umount "$D" 2> /dev/null; rm -rf "$T"' EXIT
whole() { # file: ends with a newline
  [ "$(tail -c 1 "$1" | od -An -c | tr -d ' ')" = '\n' ] || fail "$1 does not end with a whole row: $(tail -c 80 "$1")"
}
INC_HEAD=step,increment,time,dt,newton,gmres,error,status
EN_HEAD=time,kinetic,internal,external,damping,balance
check_logs() { # dir: both logs whole, headers, field counts
  whole "$1/increments.csv"; whole "$1/energy.csv"
  [ "$(head -n 1 "$1/increments.csv")" = "$INC_HEAD" ] || fail "$1/increments.csv header: $(head -n 1 "$1/increments.csv")"
  [ "$(head -n 1 "$1/energy.csv")" = "$EN_HEAD" ] || fail "$1/energy.csv header: $(head -n 1 "$1/energy.csv")"
  awk -F, 'NR > 1 && (NF != 8 || $8 !~ /^(accepted|rejected|cut-back)$/) { bad++ } END { exit bad > 0 }' \
    "$1/increments.csv" || fail "$1/increments.csv: a row without its 8 fields"
  awk -F, 'NR > 1 && NF != 6 { bad++ } END { exit bad > 0 }' "$1/energy.csv" || fail "$1/energy.csv: a row without its 6 fields"
}

# (a) the logs fill the disk
"$PARASOL" gen airbag --n 2 --steps 3000 --print 1 | sed 's/^\*NODE PRINT, NSET=CENTER, FREQUENCY=1$/*NODE PRINT, NSET=CENTER, FREQUENCY=100000/' > "$T/logs.inp"
grep -q 'FREQUENCY=100000' "$T/logs.inp" || fail "could not set the print frequency"
"$PARASOL" run "$T/logs.inp" --quiet --out "$D/o" 2> "$T/err"
[ $? -eq 1 ] || fail "(a) a full disk: exit code not 1 ($(cat "$T/err"))"
grep -Eq "cannot write $D/o/(increments|energy)\.csv: No space left on device" "$T/err" || fail "(a) message: $(cat "$T/err")"
check_logs "$D/o"
[ "$(wc -l < "$D/o/energy.csv")" -gt 50 ] || fail "(a) only $(wc -l < "$D/o/energy.csv") energy lines before the disk filled"
ls "$D/o" | grep -q '\.tmp$' && fail "(a) .tmp left behind: $(ls "$D/o")"
rm -rf "$D/o"

# (b) killed before the first row
"$PARASOL" gen airbag --n 16 --steps 50 --print 10 > "$T/k.inp" || fail gen
"$PARASOL" run "$T/k.inp" --quiet --out "$T/k" 2> /dev/null &
pid=$!
n=0
while [ ! -e "$T/k/increments.csv" ] && [ $n -lt 2000000 ]; do n=$((n + 1)); done
kill -9 $pid
wait $pid 2> /dev/null
[ -e "$T/k/increments.csv" ] || fail "(b) no increments.csv appeared"
head -n 1 "$T/k/increments.csv" | grep -qx "$INC_HEAD" || fail "(b) killed at its start: increments.csv holds '$(head -c 100 "$T/k/increments.csv")'"
whole "$T/k/increments.csv"
[ ! -e "$T/k/energy.csv" ] || { head -n 1 "$T/k/energy.csv" | grep -qx "$EN_HEAD" || fail "(b) energy.csv: '$(head -c 100 "$T/k/energy.csv")'"; }

# (c) a full disk, more room, a restart
"$PARASOL" gen airbag --n 2 --steps 1500 --print 1 > "$T/c.inp" || fail gen
R="$PARASOL run $T/c.inp --quiet --checkpoint-every 50"
$R --out "$T/full" || fail "(c) the uninterrupted run"
$R --out "$D/c" 2> "$T/err"
[ $? -eq 1 ] || fail "(c) a full disk: exit code not 1 ($(cat "$T/err"))"
grep -q "cannot write .*$D/c/.*: No space left on device" "$T/err" || fail "(c) message: $(cat "$T/err")"
check_logs "$D/c"; whole "$D/c/history-CENTER.csv"
ls "$D/c" | grep -q '\.tmp$' && fail "(c) .tmp left behind: $(ls "$D/c")"
mount -o remount,size=4m "$D" || fail "(c) could not enlarge the tmpfs"
ck=$(ls "$D/c"/checkpoint-*.bin | tail -n 1)
[ -n "$ck" ] || fail "(c) no checkpoint before the disk filled"
$R --out "$D/c" --restart "$ck" 2> "$T/err" || fail "(c) the restart from $ck: $(cat "$T/err")"
for f in history-CENTER.csv increments.csv; do
  cmp "$T/full/$f" "$D/c/$f" || fail "(c) $f after the full disk and the restart differs from the uninterrupted run's"
done
cut -d, -f1,2 "$T/full/energy.csv" > "$T/e.full"
cut -d, -f1,2 "$D/c/energy.csv" > "$T/e.rest"
cmp "$T/e.full" "$T/e.rest" || fail "(c) energy.csv's times and kinetic energies differ from the uninterrupted run's"
exit 0
