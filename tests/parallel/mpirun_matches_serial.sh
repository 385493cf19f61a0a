#!/usr/bin/env bash
# `mpirun -n N granhydro run` against the serial program, on a small quasi-2D shaken layer that
# reaches its first impact (the positivity fallback, the floors):
#   1. 4 ranks write snapshots and checkpoints whose datasets are byte-equal to the serial run's;
#   2. a checkpoint written on 4 ranks restarts on 2 and ends byte-equal to the uninterrupted run;
#   3. a rank killed (SIGKILL) mid-run leaves the last checkpoint intact: it restarts on 1 rank;
#   4. --ranks-x that does not fit is refused (exit 2) before anything is written;
#   5. the sweep (one rank so far) is refused on two;
#   6. the wall-time limit and SIGTERM (to mpirun) stop every rank with a checkpoint that restarts;
#   7. a write failing on one rank only ends the job (exit 1) instead of hanging it.
# usage: mpirun_matches_serial.sh GRANHYDRO MPIEXEC
set -u
exe=$1 mpiexec=$2
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
mpi() { local n=$1; shift; "$mpiexec" -n "$n" --oversubscribe "$@"; }
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
cat > "$work/c.toml" <<TOML
[grid]
nx = 24
ny = 1
nz = 40
Lx = 24.0
Ly = 1.0
Lz = 40.0
[drive]
Gamma = 3.0
fstar = 0.25
H = 5.4
[init]
perturbation = 0.05
[run]
cycles = 1.1
[output]
dir = "$work/serial"
snapshot_phase = 0.25
checkpoint_cycles = 0.5
history_steps = 50
TOML
# Every float dataset of each HDF5 file of folder A byte-equal to B's (the checkpoint's scalars
# are sums over the ranks: left out).
same_datasets() {
  /usr/bin/python3 - "$1" "$2" <<'PY'
import glob, os, sys, h5py
a_dir, b_dir = sys.argv[1:3]
files = sorted(glob.glob(os.path.join(a_dir, "*.h5")))
bad = []
for fa in files:
    fb = os.path.join(b_dir, os.path.basename(fa))
    if not os.path.exists(fb):
        bad.append(os.path.basename(fa) + " missing"); continue
    with h5py.File(fa, "r") as a, h5py.File(fb, "r") as b:
        def visit(name, obj):
            if isinstance(obj, h5py.Dataset) and name != "scalars" and obj.dtype.kind == "f":
                if name not in b or obj[()].tobytes() != b[name][()].tobytes():
                    bad.append(os.path.basename(fa) + ":" + name)
        a.visititems(visit)
        for k in ("time", "step"):
            if k in a.attrs and a.attrs[k] != b.attrs[k]: bad.append(os.path.basename(fa) + "@" + k)
print(f"{len(files)} files compared; differing: {bad if bad else 'none'}")
sys.exit(1 if bad or not files else 0)
PY
}

"$exe" run "$work/c.toml" --quiet > "$work/serial.log" 2>&1 || fail "serial run: $(tail -3 "$work/serial.log")"

# 1. four ranks, the whole run
mpi 4 "$exe" run "$work/c.toml" --quiet --set output.dir=\""$work/n4"\" > "$work/n4.log" 2>&1 \
  || fail "4 ranks: $(tail -5 "$work/n4.log")"
same_datasets "$work/serial" "$work/n4" || fail "4 ranks: datasets differ from the serial run's"
cmp -s "$work/serial/cycles.csv" "$work/n4/cycles.csv" || fail "4 ranks: cycles.csv differs from the serial run's"

# 2. half the run on 4 ranks, the rest on 2 from its checkpoint
mpi 4 "$exe" run "$work/c.toml" --quiet --set run.cycles=0.5 --set output.dir=\""$work/split"\" > "$work/a.log" 2>&1 \
  || fail "4 ranks to cycle 0.5: $(tail -5 "$work/a.log")"
mpi 2 "$exe" run --restart "$work/split/checkpoint.h5" --quiet --set run.cycles=1.1 > "$work/b.log" 2>&1 \
  || fail "restart on 2 ranks: $(tail -5 "$work/b.log")"
mkdir -p "$work/final_serial" "$work/final_split"
cp "$work/serial/checkpoint.h5" "$work/final_serial/" && cp "$work/split/checkpoint.h5" "$work/final_split/"
same_datasets "$work/final_serial" "$work/final_split" || fail "4 -> 2 ranks: the final state differs"

# 3. SIGKILL one rank of a longer run once a checkpoint exists
mpi 2 "$exe" run "$work/c.toml" --quiet --set run.cycles=50 --set output.checkpoint_cycles=0.1 \
  --set output.dir=\""$work/killed"\" > "$work/k.log" 2>&1 &
job=$!
for _ in $(seq 1 600); do [ -f "$work/killed/checkpoint.h5" ] && break; sleep 0.1; done
sleep 1
victim=$(pgrep -f "output.dir=\"$work/killed\"" | while read -r p; do [ "$(ps -o comm= -p "$p")" = granhydro ] && echo "$p"; done | tail -1)
[ -n "$victim" ] || fail "no rank found to kill"
[ -n "$victim" ] && kill -9 "$victim"
wait $job; rc=$?
[ $rc -ne 0 ] || fail "the job survived the loss of a rank (rc 0)"
t=$(/usr/bin/python3 -c "import h5py,sys; f=h5py.File(sys.argv[1],'r'); print(f.attrs['time'])" "$work/killed/checkpoint.h5" 2>&1) \
  || fail "the checkpoint left by the killed job does not open: $t"
"$exe" run --restart "$work/killed/checkpoint.h5" --quiet --set run.max_steps=1 > "$work/r.log" 2>&1 \
  || fail "the checkpoint left by the killed job does not restart: $(tail -3 "$work/r.log")"
echo "killed rank $victim (job rc $rc); its checkpoint at t = $t restarts"

# 4. a layout that does not fit
mpi 2 "$exe" run "$work/c.toml" --quiet --ranks-x 4 --set output.dir=\""$work/bad"\" > "$work/bad.log" 2>&1; rc=$?
[ $rc -eq 2 ] || fail "--ranks-x 4 on 2 ranks: rc $rc, not 2"
grep -q "cannot decompose" "$work/bad.log" || fail "--ranks-x 4 on 2 ranks: no message: $(cat "$work/bad.log")"
[ ! -e "$work/bad" ] || fail "--ranks-x 4 on 2 ranks wrote its folder"

# 5. the sweep is not yet decomposed: refused on several ranks, nothing written
mpi 2 "$exe" sweep "$work/c.toml" --set output.dir=\""$work/sweep"\" > "$work/sweep.log" 2>&1; rc=$?
[ $rc -eq 2 ] || fail "sweep on 2 ranks: rc $rc, not 2"
[ ! -e "$work/sweep" ] || fail "sweep on 2 ranks wrote its folder"

# 6. signals and the wall-time limit under mpirun: every rank stops at the same step, writes its
#    part of the checkpoint and exits as the serial program does (4: wall limit, 143: SIGTERM)
mpi 2 "$exe" run "$work/c.toml" --quiet --set run.cycles=50 --set output.wall_limit_s=3 \
  --set output.dir=\""$work/walled"\" > "$work/w.log" 2>&1; rc=$?
[ $rc -eq 4 ] || fail "wall limit on 2 ranks: rc $rc, not 4: $(tail -3 "$work/w.log")"
mpi 2 "$exe" run --restart "$work/walled/checkpoint.h5" --quiet --set run.max_steps=1 > "$work/w2.log" 2>&1 \
  || fail "the wall-limit checkpoint does not restart on 2 ranks: $(tail -3 "$work/w2.log")"
# mpiexec itself in the background, not the mpi function: $! of a backgrounded function is a bash
# subshell, and a SIGTERM to it kills that shell alone, orphaning a job that runs on (and, holding
# its folder, refuses the restart below)
"$mpiexec" -n 2 --oversubscribe "$exe" run "$work/c.toml" --quiet --set run.cycles=50 \
  --set output.dir=\""$work/termed"\" > "$work/t.log" 2>&1 &
job=$!
for _ in $(seq 1 600); do [ -f "$work/termed/history.csv" ] && break; sleep 0.1; done
sleep 2
kill -TERM $job
wait $job; rc=$?
# mpirun forwards the signal to every rank; its own exit code is its own (Open MPI 4.1 exits 1
# when signalled, while each rank exits 143), so the ranks' message is what is checked
[ $rc -ne 0 ] || fail "SIGTERM to mpirun: rc 0"
grep -q "signal 15: checkpoint written" "$work/t.log" || fail "SIGTERM to mpirun: no checkpoint: $(tail -3 "$work/t.log")"
pgrep -f "output.dir=\"$work/termed\"" > /dev/null && fail "SIGTERM to mpirun: a rank still runs after mpirun ended"
mpi 2 "$exe" run --restart "$work/termed/checkpoint.h5" --quiet --set run.max_steps=1 > "$work/t2.log" 2>&1 \
  || fail "the SIGTERM checkpoint does not restart on 2 ranks: $(tail -3 "$work/t2.log")"

# 7. a write that fails on one rank only (rank 0 may not grow a file past 40 KB: its snapshot's
#    collective write fails there and nowhere else) ends the whole job with exit code 1 and the
#    error, instead of leaving the other rank waiting in the collective call forever
timeout 120 "$mpiexec" -n 2 --oversubscribe bash -c \
  'trap "" XFSZ; if [ "$OMPI_COMM_WORLD_RANK" = 0 ]; then ulimit -f 40; fi; exec "$0" "$@"' \
  "$exe" run "$work/c.toml" --quiet --set output.dir=\""$work/efbig"\" > "$work/e.log" 2>&1; rc=$?
[ $rc -eq 1 ] || fail "a write failing on rank 0 alone: rc $rc, not 1 (124: the job hung): $(tail -3 "$work/e.log")"
grep -q "granhydro: error: snapshot" "$work/e.log" || fail "a write failing on rank 0 alone: no error message"

echo "$fails failed"
[ $fails -eq 0 ]
