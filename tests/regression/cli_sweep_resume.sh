#!/usr/bin/env bash
# `granhydro sweep`: a sweep killed (SIGKILL) in the middle of a frequency, or stopped by SIGTERM,
# continues when the same command runs again: the finished frequencies are not redone (their
# folders untouched), the unfinished one continues from its checkpoint, and the table equals an
# uninterrupted sweep's byte for byte. Also: another sweep's folder is refused (exit 2, nothing
# changed), a longer f* list reuses the rows already there, --overwrite starts afresh, and a
# non-empty folder without a sweep is never written into.
set -u
exe=$1
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
cat > "$work/s.toml" <<TOML
[grid]
nx = 16
ny = 1
nz = 40
Lx = 32.0
Ly = 1.0
Lz = 40.0
[drive]
Gamma = 2.2
H = 3.0
[init]
perturbation = 0.01
[output]
dir = "$work/a"
checkpoint_cycles = 0.25
history_steps = 50
[sweep]
fstar_min = 0.3
fstar_max = 0.4
fstar_step = 0.05
spinup_cycles = 2
measured_cycles = 3
TOML
export OMP_NUM_THREADS=1

# the uninterrupted sweep
"$exe" sweep "$work/s.toml" > "$work/a.log" 2>&1 || fail "uninterrupted sweep: rc $?: $(tail -3 "$work/a.log")"
[ "$(wc -l < "$work/a/sweep.csv")" -eq 4 ] || fail "sweep.csv: not a header and 3 rows: $(cat "$work/a/sweep.csv")"
[ -s "$work/a/sweep.h5" ] || fail "no sweep.h5"
grep -q '^fstar_0.3000,0.3,2.2,2,3,' "$work/a/sweep.csv" || fail "first row: $(sed -n 2p "$work/a/sweep.csv")"
if grep -q ',nan,\|,inf,' "$work/a/sweep.csv"; then fail "a cell is not finite: $(cat "$work/a/sweep.csv")"; fi
# sweep.h5 holds the same numbers, one dataset per numeric column, and the sweep's config
if [ -x /usr/bin/python3 ] && /usr/bin/python3 -c 'import h5py' 2> /dev/null; then
  /usr/bin/python3 - "$work/a" <<'PY' || fail "sweep.h5 differs from sweep.csv"
import csv, sys, h5py
folder = sys.argv[1]
rows = list(csv.DictReader(open(folder + "/sweep.csv")))
with h5py.File(folder + "/sweep.h5", "r") as h:
    assert h.attrs["format"] == "granhydro-sweep" and "[sweep]" in h.attrs["config"], dict(h.attrs)
    for col in rows[0]:
        if col == "folder":
            continue
        got = list(h[col][...])
        want = [float(r[col]) for r in rows]
        assert got == want, (col, got, want)
PY
fi

# SIGKILL once the second frequency has its first checkpoint
"$exe" sweep "$work/s.toml" --set output.dir=\"$work/b\" > "$work/b1.log" 2>&1 &
pid=$!
for _ in $(seq 1 3000); do [ -f "$work/b/fstar_0.3500/checkpoint.h5" ] && break; sleep 0.02; done  # up to 60 s: a loaded machine
kill -9 $pid 2>/dev/null; wait $pid 2>/dev/null
rows=$(($(wc -l < "$work/b/sweep.csv") - 1))
[ $rows -ge 1 ] || fail "killed sweep: no row written"
echo "killed after $rows finished frequencies"
sum_first=$(cd "$work/b/fstar_0.3000" && ls -l --time-style=full-iso . && md5sum *)
"$exe" sweep "$work/s.toml" --set output.dir=\"$work/b\" > "$work/b2.log" 2>&1 || fail "resumed sweep: rc $?: $(tail -3 "$work/b2.log")"
grep -q 'f\* = 0.3 (1 of 3) done before' "$work/b2.log" || fail "the finished f* = 0.3 was not skipped: $(cat "$work/b2.log")"
[ $rows -ge 2 ] || grep -q 'continued from its checkpoint' "$work/b2.log" || fail "f* = 0.35 did not continue from its checkpoint"
[ "$sum_first" = "$(cd "$work/b/fstar_0.3000" && ls -l --time-style=full-iso . && md5sum *)" ] || fail "the finished frequency's folder changed"
cmp "$work/a/sweep.csv" "$work/b/sweep.csv" || fail "the resumed table differs from the uninterrupted one"

# SIGTERM: a checkpoint, exit 143, then the same command finishes the sweep
"$exe" sweep "$work/s.toml" --set output.dir=\"$work/c\" > "$work/c1.log" 2>&1 &
pid=$!
for _ in $(seq 1 600); do [ -f "$work/c/fstar_0.3000/checkpoint.h5" ] && break; sleep 0.02; done
kill -TERM $pid; wait $pid; rc=$?
if [ $rc -ne 143 ] && [ $rc -ne 0 ]; then fail "SIGTERM: rc $rc, not 143: $(tail -3 "$work/c1.log")"; fi
"$exe" sweep "$work/s.toml" --set output.dir=\"$work/c\" > "$work/c2.log" 2>&1 || fail "after SIGTERM: rc $?"
cmp "$work/a/sweep.csv" "$work/c/sweep.csv" || fail "the table after SIGTERM differs"

# killed after its last frequency finished but before the table was written: the runs are
# measured as they are, not stepped again (their logs unchanged), and the table is the same
cp -r "$work/b" "$work/h" && rm "$work/h/sweep.csv" "$work/h/sweep.h5"
logs=$(cd "$work/h" && md5sum fstar_*/history.csv fstar_*/cycles.csv)
"$exe" sweep "$work/s.toml" --set output.dir=\"$work/h\" > "$work/h.log" 2>&1 || fail "table lost: rc $?"
cmp "$work/b/sweep.csv" "$work/h/sweep.csv" || fail "the table remade from finished runs differs"
[ "$logs" = "$(cd "$work/h" && md5sum fstar_*/history.csv fstar_*/cycles.csv)" ] || fail "finished runs were stepped again"

# another sweep (a different Gamma) in the same folder: refused, nothing changed
before=$(cd "$work/a" && md5sum sweep.csv sweep.toml)
"$exe" sweep "$work/s.toml" --set drive.Gamma=2.5 > "$work/d.log" 2>&1; rc=$?
[ $rc -eq 2 ] || fail "another sweep's folder: rc $rc, not 2"
grep -q 'holds another sweep: its drive.Gamma' "$work/d.log" || fail "message does not name drive.Gamma: $(cat "$work/d.log")"
[ "$before" = "$(cd "$work/a" && md5sum sweep.csv sweep.toml)" ] || fail "the refused sweep changed the folder"

# a longer list: the three rows are kept, one frequency runs
"$exe" sweep "$work/s.toml" --set sweep.fstar_max=0.45 > "$work/e.log" 2>&1 || fail "longer list: rc $?"
[ "$(grep -c 'done before' "$work/e.log")" -eq 3 ] || fail "longer list: the 3 rows were not reused: $(cat "$work/e.log")"
[ "$(wc -l < "$work/a/sweep.csv")" -eq 5 ] || fail "longer list: not 4 rows"
[ "$(head -4 "$work/a/sweep.csv")" = "$(cat "$work/b/sweep.csv")" ] || fail "longer list: the old rows changed"

# --overwrite on the same sweep starts afresh: nothing is "done before", the table is the same
"$exe" sweep "$work/s.toml" --set output.dir=\"$work/c\" --overwrite > "$work/f.log" 2>&1 || fail "--overwrite: rc $?"
if grep -q 'done before' "$work/f.log"; then fail "--overwrite kept rows"; fi
cmp "$work/b/sweep.csv" "$work/c/sweep.csv" || fail "the table after --overwrite differs"

# a non-empty folder that holds no sweep: refused with or without --overwrite, its files untouched
mkdir -p "$work/g/fstar_0.3000" && echo mine > "$work/g/fstar_0.3000/notes.txt"
for flag in "" --overwrite; do
  "$exe" sweep "$work/s.toml" --set output.dir=\"$work/g\" $flag > "$work/g.log" 2>&1; rc=$?
  [ $rc -eq 2 ] || fail "a folder without sweep.toml ($flag): rc $rc, not 2"
done
[ "$(ls "$work/g" "$work/g/fstar_0.3000" | tr '\n' ' ')" = "$work/g: fstar_0.3000  $work/g/fstar_0.3000: notes.txt " ] || fail "the foreign folder changed: $(ls -R "$work/g")"

echo "$fails failed"
[ $fails -eq 0 ]
