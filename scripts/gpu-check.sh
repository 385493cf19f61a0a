#!/usr/bin/env bash
# The GPU check of issue 8, prepared in one script (docs/performance.md, "GPU check"):
#
#   Kokkos_ROOT=/path/to/kokkos-cuda scripts/gpu-check.sh build   build the `cuda` preset here (nvcc, no GPU
#                                       needed) and pack what the run needs into build/gpu-check-cuda/
#   scripts/gpu-check.sh run [DIR]      there (no compiler, no network), from that folder: facts, ctest
#                                       (unit + verification), kernel and full-step benchmarks, a short
#                                       3D BD11 run, the table (h100_table.md) and figures, into DIR
#   scripts/gpu-check.sh all [DIR]      both, on a machine that has both
#   scripts/gpu-check.sh report FETCHED [DEST]   here, afterwards: unpack a fetched result folder into
#                                       DEST, redo the table and draw what its data allow
#
# DIR is $OUT when set (the device tool's folder that comes back), else out/gpu-check-<preset>.
# `run` keeps to a hard budget (GPU_CHECK_BUDGET_S, default 540 s = 9 min), every phase under its
# own `timeout`; a phase that fails or times out is recorded and the next one still runs. Exit 0
# only when every phase passed. On the device tool only 8 files come back, so with $OUT set (or
# GPU_CHECK_PACK=1) everything is also packed into DIR/gpu-check.tar.gz and DIR keeps only the
# table, status.txt, the tarball and the PNGs. Snapshots stay in GPU_CHECK_SCRATCH.
#
# CPU dry run of exactly the same run phase, on these 2 cores (docs/performance.md):
#   GPU_CHECK_PRESET=openmp scripts/gpu-check.sh build
#   OUT=/tmp/gpu-check-dry GPU_CHECK_PRESET=openmp GPU_CHECK_GRIDS=84x10x80,32x32x32 GPU_CHECK_STEPS=10 \
#     GPU_CHECK_BD11_GRID=84x5x80 GPU_CHECK_BD11_CYCLES=0.3 GPU_CHECK_BENCH_MIN_TIME=0.1 \
#     GPU_CHECK_CTEST_EXCLUDE='Shaken|Hydrostatic|Positivity[.](Column|Quasi|Small)' scripts/gpu-check.sh run
#
# Knobs (environment; the defaults are the issue's GPU check):
#   GPU_CHECK_PRESET=cuda            preset to build / pack to run (openmp: the CPU dry run)
#   GPU_CHECK_CMAKE_ARGS=            extra configure arguments (e.g. -DCMAKE_CXX_STANDARD=20 for Kokkos 5)
#   GPU_CHECK_BUDGET_S=540           the whole run phase, seconds
#   GPU_CHECK_T_{FACTS,CTEST,KERNELS,STEP,BD11,FIGURES}=15,220,40,80,130,45   per-phase caps, seconds
#   GPU_CHECK_CTEST_LABELS='unit|verification'   GPU_CHECK_CTEST_EXCLUDE= (a ctest -E regex)
#   GPU_CHECK_CTEST_JOBS=min(nproc,8)
#   GPU_CHECK_GRIDS=336x20x320,256x256x256   GPU_CHECK_STEPS=40   GPU_CHECK_WARMUP=5   (full step)
#   GPU_CHECK_BENCH_MIN_TIME=        Google Benchmark --benchmark_min_time for the kernels (default its own)
#   GPU_CHECK_BD11_CYCLES=1          GPU_CHECK_BD11_GRID= (empty: the config's 336x20x320)
#   GPU_CHECK_PYTHON=                a python3 with numpy, matplotlib and h5py for the figures
#   GPU_CHECK_SCRATCH=/tmp/granhydro-gpu-check-<preset>   large outputs (snapshots, checkpoint)
set -uo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
self="$here/scripts/gpu-check.sh"
preset=${GPU_CHECK_PRESET:-cuda}
pack="$here/build/gpu-check-$preset"
log() { echo "[gpu-check] $*"; }
die() { echo "[gpu-check] error: $*" >&2; exit 2; }

# ---------------------------------------------------------------------------------------- build
# The executables the run needs (relative to the build folder); everything else stays behind.
pack_exes=(src/granhydro benchmarks/granhydro_bench benchmarks/granhydro_step_bench
           tests/unit_tests tests/io_tests tests/config_tests tests/verification_tests
           tests/write_sample_snapshot)

build() {
  set -e
  local bld="$here/build/$preset" jobs=${GPU_CHECK_JOBS:-$(nproc)}
  case $preset in
    cuda)
      [ -n "${Kokkos_ROOT:-}" ] || die "set Kokkos_ROOT to a CUDA-enabled Kokkos install (docs/portability.md)"
      [ -x "$Kokkos_ROOT/bin/nvcc_wrapper" ] || die "no $Kokkos_ROOT/bin/nvcc_wrapper: is Kokkos_ROOT a CUDA Kokkos?"
      command -v nvcc >/dev/null || export PATH="$PATH:/usr/local/cuda/bin"
      ;;
    *)
      # the CPU dry run: its own build folder, so build/<preset> stays as scripts/test.sh left it
      bld="$here/build/gpu-check-build-$preset"
      [ -n "${Kokkos_ROOT:-}" ] || "$here/scripts/setup-deps.sh" packages kokkos
      ;;
  esac
  # The test executables are listed at build time (gtest discovery, no Kokkos started); a CUDA
  # program may still need libcuda.so.1 to load, which a machine without a GPU lacks: the stub.
  local stub="" stubdir
  if ! ldconfig -p 2>/dev/null | grep -q 'libcuda\.so\.1'; then
    for stubdir in /usr/local/cuda/lib64/stubs /usr/local/cuda/targets/x86_64-linux/lib/stubs; do
      [ -f "$stubdir/libcuda.so" ] || continue
      stub=$(mktemp -d)
      ln -s "$stubdir/libcuda.so" "$stub/libcuda.so.1"
      export LD_LIBRARY_PATH="$stub${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}"
      break
    done
  fi
  local t0; t0=$(date +%s)
  # shellcheck disable=SC2086  # GPU_CHECK_CMAKE_ARGS is a list of words
  cmake --preset "$preset" -B "$bld" -DGRANHYDRO_TESTS=ON -DGRANHYDRO_BENCHMARKS=ON \
        -DGRANHYDRO_HDF5_STATIC=ON ${GPU_CHECK_CMAKE_ARGS:-} >"$bld.configure.log" 2>&1 \
    || { tail -30 "$bld.configure.log"; die "configure failed ($bld.configure.log)"; }
  log "configured $bld ($(grep -o 'Kokkos [0-9.]* from [^,]*, devices: .*' "$bld.configure.log" || echo Kokkos))"
  local t_exes=(); local e
  for e in "${pack_exes[@]}"; do t_exes+=("$(basename "$e")"); done
  cmake --build "$bld" -j "$jobs" --target "${t_exes[@]}" >"$bld.build.log" 2>&1 \
    || { tail -40 "$bld.build.log"; die "build failed ($bld.build.log)"; }
  log "built ${t_exes[*]} in $(( $(date +%s) - t0 )) s"
  [ -z "$stub" ] || rm -rf "$stub"
  pack_build "$bld"
  set +e
}

# Copy what the run needs into $pack with the build folder's layout, ctest files rewritten to it.
pack_build() {
  local bld=$1 e f lib
  rm -rf "$pack"
  mkdir -p "$pack/lib" "$pack/lib-compat"
  for e in "${pack_exes[@]}"; do
    [ -x "$bld/$e" ] || die "missing $bld/$e"
    mkdir -p "$pack/$(dirname "$e")"
    cp "$bld/$e" "$pack/$e"
    strip --strip-unneeded "$pack/$e" 2>/dev/null || true
  done
  # ctest's files and the discovered test lists, every path moved from the build folder to here
  (cd "$bld" && find . -path '*/CMakeFiles' -prune -o \( -name CTestTestfile.cmake -o -name '*_include.cmake' \
     -o -name '*_tests.cmake' \) -type f -print) | while read -r f; do
    mkdir -p "$pack/$(dirname "$f")"
    sed "s#$bld#$pack#g" "$bld/$f" > "$pack/$f"
  done
  # shared libraries beyond glibc and the driver travel along; libstdc++/libgcc_s/libgomp only in
  # lib-compat, used there if the machine's own are older than this compiler's
  for e in "${pack_exes[@]}"; do ldd "$pack/$e"; done | awk '/=> \// { print $3 }' | sort -u | while read -r lib; do
    case $(basename "$lib") in
      libc.so*|libm.so*|libdl.so*|libpthread.so*|librt.so*|ld-linux*|libcuda.so*|libnvidia*) ;;
      libstdc++.so*|libgcc_s.so*|libgomp.so*) cp -L "$lib" "$pack/lib-compat/" ;;
      *) cp -L "$lib" "$pack/lib/" ;;
    esac
  done
  {
    printf 'GC_BUILT_SRC=%q\nGC_BUILT_PACK=%q\nGC_PRESET=%q\n' "$here" "$pack" "$preset"
    printf 'GC_BUILT_ON=%q\n' "$(hostname) $(date -u +%Y-%m-%dT%H:%MZ) commit $(git -C "$here" rev-parse --short=12 HEAD 2>/dev/null)"
  } > "$pack/gpu-check.env"
  local mib; mib=$(( $(du -sb "$pack" | cut -f1) / 1048576 ))
  log "packed $pack: $mib MiB (carry limit 64 MiB with the working tree); libs: $(find "$pack/lib" "$pack/lib-compat" -name '*.so*' | wc -l)"
  [ "$mib" -lt 60 ] || log "WARNING: $pack is $mib MiB: too big to carry"
}

# ------------------------------------------------------------------------------------------ run
# Phases re-enter this script as `_phase NAME` under `timeout`, with the state in GC_* variables.
run() {
  [ -f "$pack/gpu-check.env" ] || die "no $pack/gpu-check.env: run 'GPU_CHECK_PRESET=$preset $self build' first"
  # shellcheck source=/dev/null
  source "$pack/gpu-check.env"
  local dir=${1:-${OUT:-$here/out/gpu-check-$preset}}
  mkdir -p "$dir" || die "cannot create $dir"
  dir=$(cd "$dir" && pwd)
  local scratch=${GPU_CHECK_SCRATCH:-${TMPDIR:-/tmp}/granhydro-gpu-check-$preset}
  mkdir -p "$scratch" || die "cannot create $scratch"
  local budget=${GPU_CHECK_BUDGET_S:-540} t_start; t_start=$(date +%s)
  export GPU_CHECK_GRIDS=${GPU_CHECK_GRIDS:-336x20x320,256x256x256}
  export GC_DIR=$dir GC_SCRATCH=$scratch GC_PACK=$pack GC_HERE=$here GC_PRESET GC_BUILT_SRC GC_BUILT_PACK GC_BUILT_ON
  : > "$dir/status.txt"
  relocate
  libs_path
  log "run of $pack (built $GC_BUILT_ON) into $dir; budget $budget s"
  local deadline=$(( t_start + budget ))
  local reserve=10  # for the table and the packing at the end
  phase() {
    local name=$1 cap=$2 left t rc t0
    left=$(( deadline - $(date +%s) - reserve ))
    if [ "$left" -lt 5 ]; then
      echo "$name: SKIPPED (budget of $budget s spent)" | tee -a "$dir/status.txt"; return
    fi
    t=$(( cap < left ? cap : left )); t0=$(date +%s)
    log "phase $name (at most $t s) ..."
    GC_PHASE_LIMIT=$t timeout -k 15 "$t" "$self" _phase "$name" > "$dir/$name.log" 2>&1; rc=$?
    local took=$(( $(date +%s) - t0 )) verdict
    case $rc in
      0) verdict="ok" ;;
      124|137) verdict="TIMED OUT after $t s" ;;
      *) verdict="FAILED (exit $rc)" ;;
    esac
    echo "$name: $verdict, $took s" | tee -a "$dir/status.txt"
    [ $rc = 0 ] || tail -n 15 "$dir/$name.log" | sed 's/^/    /'
  }
  phase facts "${GPU_CHECK_T_FACTS:-15}"
  phase ctest "${GPU_CHECK_T_CTEST:-220}"
  phase kernels "${GPU_CHECK_T_KERNELS:-40}"
  phase step "${GPU_CHECK_T_STEP:-80}"
  phase bd11 "${GPU_CHECK_T_BD11:-130}"
  phase figures "${GPU_CHECK_T_FIGURES:-45}"
  reserve=0
  phase table 10
  echo "total: $(( $(date +%s) - t_start )) s of a $budget s budget" | tee -a "$dir/status.txt"
  [ ! -f "$dir/h100_table.md" ] || cat "$dir/h100_table.md"
  if [ -n "${OUT:-}" ] || [ "${GPU_CHECK_PACK:-0}" = 1 ]; then pack_results "$dir"; fi
  ! grep -qv ': ok, \|^total: ' "$dir/status.txt"
}

# The build folder's absolute paths (ctest files, the configs compiled into the verification
# tests) name the tree it was built in; on another machine that path leads here.
relocate() {
  local now built
  now=$(cd "$here" && pwd -P)
  built=""
  if [ -d "$GC_BUILT_SRC" ]; then built=$(cd "$GC_BUILT_SRC" && pwd -P); fi
  [ "$built" != "$now" ] || return 0
  if [ -z "$built" ] && mkdir -p "$(dirname "$GC_BUILT_SRC")" 2>/dev/null && ln -s "$here" "$GC_BUILT_SRC" 2>/dev/null; then
    log "built in $GC_BUILT_SRC, running in $here: linked the first to the second"
  else
    log "WARNING: built in $GC_BUILT_SRC, running in $here and that path exists: rewriting the ctest files;" \
        "the verification tests still read configs from $GC_BUILT_SRC/configs"
    find "$pack" -name '*.cmake' -type f -exec sed -i "s#$GC_BUILT_PACK#$pack#g; s#$GC_BUILT_SRC#$here#g" {} +
  fi
}

# LD_LIBRARY_PATH for the packed programs: lib/, and lib-compat/ only if the machine's C++
# runtime is older than the one they were built with.
libs_path() {
  local p="$pack/lib"
  if LD_LIBRARY_PATH="$p${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}" ldd "$pack/src/granhydro" 2>&1 | grep -q 'not found'; then
    p="$p:$pack/lib-compat"
    log "this machine's C++ runtime is older than the build's: using $pack/lib-compat"
  fi
  export GC_LIBS="$p${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}"
}

with_libs() { LD_LIBRARY_PATH="$GC_LIBS" "$@"; }

# A python3 that has numpy, matplotlib and h5py (the figures), or any python3 (the table).
find_python() {
  local want=$1 p
  for p in ${GPU_CHECK_PYTHON:-} python3 /usr/bin/python3 python; do
    command -v "$p" >/dev/null 2>&1 || continue
    if [ "$want" = plots ]; then "$p" -c 'import numpy, matplotlib, h5py' 2>/dev/null || continue; fi
    echo "$p"; return 0
  done
  return 1
}

phase_facts() {
  date -u +'date: %Y-%m-%dT%H:%M:%SZ'
  echo "host: $(hostname), $(nproc) cores, $(free -g 2>/dev/null | awk '/Mem:/ {print $2 " GiB"}') memory"
  uname -a
  echo "pack: built $GC_BUILT_ON"
  with_libs "$GC_PACK/src/granhydro" --version
  if command -v nvidia-smi >/dev/null; then
    nvidia-smi --query-gpu=name,memory.total,driver_version,clocks.max.sm,clocks.max.memory,power.limit \
      --format=csv
    nvidia-smi --query-gpu=name --format=csv,noheader | head -n 1 > "$GC_DIR/device.txt"
    nvidia-smi
  else
    echo "no nvidia-smi: a CPU run"
    lscpu 2>/dev/null | grep -E 'Model name|^CPU\(s\)|Thread|MHz' || true
    echo "$(lscpu 2>/dev/null | sed -n 's/^Model name: *//p' | head -n 1), $(nproc) cores ($GC_PRESET)" \
      > "$GC_DIR/device.txt"
  fi
  echo "ldd $GC_PACK/src/granhydro:"
  with_libs ldd "$GC_PACK/src/granhydro"
} 

phase_ctest() {
  local labels=${GPU_CHECK_CTEST_LABELS:-unit|verification} n jobs exclude=${GPU_CHECK_CTEST_EXCLUDE:-}
  n=$(nproc); jobs=${GPU_CHECK_CTEST_JOBS:-$(( n < 8 ? n : 8 ))}
  # the tool tests run /usr/bin/python3 (tests/io/tests.cmake), which needs numpy, h5py, matplotlib
  if ! /usr/bin/python3 -c 'import numpy, h5py, matplotlib' 2>/dev/null; then
    echo "note: /usr/bin/python3 lacks numpy/h5py/matplotlib here: the Python tool tests (*_python) are left out"
    exclude=${exclude:+$exclude|}'_python$'
  fi
  local ex=(); [ -z "$exclude" ] || ex=(-E "$exclude")
  # ctest itself stops launching tests 10 s before the phase's limit, and still writes its summary
  local stop; stop=$(date -d "+$(( ${GC_PHASE_LIMIT:-180} - 10 )) seconds" +%H:%M:%S)
  export OMP_NUM_THREADS=1 OMP_PROC_BIND=false  # as the openmp test preset: one thread per test
  if command -v ctest >/dev/null; then
    cd "$GC_PACK" || return 1
    echo "ctest -L '$labels' -LE long ${ex[*]} -j $jobs --stop-time $stop"
    with_libs ctest -L "$labels" -LE long "${ex[@]}" -j "$jobs" --output-on-failure --no-tests=error \
      --stop-time "$stop" --output-junit "$GC_DIR/ctest_junit.xml"
  else
    echo "no ctest on this machine: running the test programs directly"
    local rc=0 t
    for t in unit_tests io_tests config_tests verification_tests; do
      (cd "$GC_PACK/tests" && with_libs "./$t" --gtest_output="xml:$GC_DIR/gtest_$t.xml") || rc=1
    done
    return $rc
  fi
}

bench_env() { export OMP_PROC_BIND=${OMP_PROC_BIND:-spread} OMP_PLACES=${OMP_PLACES:-threads}; }

phase_kernels() {
  bench_env
  local extra=()
  [ -z "${GPU_CHECK_BENCH_MIN_TIME:-}" ] || extra=(--benchmark_min_time="$GPU_CHECK_BENCH_MIN_TIME")
  with_libs "$GC_PACK/benchmarks/granhydro_bench" --benchmark_out="$GC_DIR/bench_kernels.json" \
    --benchmark_out_format=json "${extra[@]}"
}

# One program per grid, so a grid that runs out of time keeps the others' JSON whole.
phase_step() {
  bench_env
  local grids=${GPU_CHECK_GRIDS:-336x20x320,256x256x256} g rc=0 extra=()
  [ -z "${GPU_CHECK_BENCH_MIN_TIME:-}" ] || extra=(--benchmark_min_time="$GPU_CHECK_BENCH_MIN_TIME")
  for g in ${grids//,/ }; do
    echo "== full step and kernels on $g"
    with_libs "$GC_PACK/benchmarks/granhydro_step_bench" --config="$GC_HERE/configs/paper/f025_3d.toml" \
      --grid="$g" --steps="${GPU_CHECK_STEPS:-40}" --warmup="${GPU_CHECK_WARMUP:-5}" \
      --benchmark_out="$GC_DIR/bench_step_$g.json" --benchmark_out_format=json "${extra[@]}" || rc=1
  done
  return $rc
}

# BD11's 3D box from rest for a cycle, snapshots every 0.1 cycle, stopped by its own wall-clock
# limit (exit 4, a checkpoint written) before the phase's timeout if the GPU is slower than hoped.
phase_bd11() {
  bench_env
  local cycles=${GPU_CHECK_BD11_CYCLES:-1} cap=${GC_PHASE_LIMIT:-130} sets=() rc to
  to=$(awk -v c="$cycles" 'BEGIN { print c + 0.01 }')  # the snapshot at the last phase too
  local wall=$(( cap > 60 ? cap - 25 : cap * 2 / 3 ))
  if [ -n "${GPU_CHECK_BD11_GRID:-}" ]; then
    local n; IFS=x read -r -a n <<< "$GPU_CHECK_BD11_GRID"
    sets=(--set "grid.nx=${n[0]}" --set "grid.ny=${n[1]}" --set "grid.nz=${n[2]}")
  fi
  with_libs "$GC_PACK/src/granhydro" run "$GC_HERE/configs/paper/f025_3d.toml" --overwrite "${sets[@]}" \
    --set "run.cycles=$cycles" --set "output.dir=\"$GC_SCRATCH/bd11\"" --set output.snapshot_phase=0.1 \
    --set output.snapshot_from=0 --set "output.snapshot_to=$to" --set output.checkpoint_cycles=0 \
    --set output.history_steps=100 --set output.progress_s=10 --set "output.wall_limit_s=$wall"
  rc=$?
  local f
  for f in history.csv cycles.csv config.toml snapshots.txt; do
    [ ! -f "$GC_SCRATCH/bd11/$f" ] || cp "$GC_SCRATCH/bd11/$f" "$GC_DIR/bd11_$f"
  done
  [ $rc = 4 ] && { echo "stopped at its wall-clock limit of $wall s (exit 4): the outputs up to there are kept"; rc=0; }
  return $rc
}

phase_figures() {
  local py run="$GC_SCRATCH/bd11" rc=0 last
  if ! py=$(find_python plots); then
    echo "no python3 with numpy, matplotlib and h5py here: no figures drawn. Raw outputs: $GC_DIR"
    echo "(history, cycles) and $run (snapshots). Draw them later with"
    echo "  scripts/gpu-check.sh report FETCHED_DIR [DEST]   (and GPU_CHECK_SCRATCH=<the snapshots' folder>)"
    return 1
  fi
  export MPLBACKEND=Agg MPLCONFIGDIR="$GC_SCRATCH/mplconfig"
  echo "python: $py"
  [ ! -f "$GC_DIR/bd11_history.csv" ] || "$py" "$GC_HERE/tools/plot_history.py" "$GC_DIR/bd11_history.csv" \
    -o "$GC_DIR/bd11_history.png" --x cycle --columns dt,mass,energy,kinetic,ma_1pct,plate_force || rc=1
  if [ -s "$run/snapshots.txt" ]; then
    last=$(tail -n 1 "$run/snapshots.txt" | cut -d' ' -f1)
    "$py" "$GC_HERE/tools/side_view.py" "$run/$last" -o "$GC_DIR/bd11_last.png" --zmax 40 || rc=1
    "$py" "$GC_HERE/tools/cycle_panels.py" "$run" -o "$GC_DIR/bd11_cycle_panels.png" --zmax 30 || rc=1
  else
    echo "no snapshots in $run: no side views"; rc=1
  fi
  ls -l "$GC_DIR"/*.png 2>/dev/null
  return $rc
}

phase_table() {
  local py device=""
  py=$(find_python any) || { echo "no python3 here: no table; the JSON is in $GC_DIR"; return 1; }
  [ ! -f "$GC_DIR/device.txt" ] || device=$(head -n 1 "$GC_DIR/device.txt")
  local json=() runlog=() f
  shopt -s nullglob
  json=("$GC_DIR"/bench_kernels.json)
  local g  # the grids in their given order, then any others
  local grids=${GPU_CHECK_GRIDS:-}
  for g in ${grids//,/ }; do [ ! -f "$GC_DIR/bench_step_$g.json" ] || json+=("$GC_DIR/bench_step_$g.json"); done
  for f in "$GC_DIR"/bench_step_*.json; do [[ " ${json[*]} " == *" $f "* ]] || json+=("$f"); done
  [ ! -f "$GC_DIR/bd11.log" ] || runlog=(--run-log "$GC_DIR/bd11.log")
  [ ${#json[@]} -gt 0 ] || { echo "no benchmark JSON in $GC_DIR"; return 1; }
  # a program killed by its timeout leaves its JSON unfinished: left out, and said
  local ok=()
  for f in "${json[@]}"; do
    if "$py" -c 'import json, sys; json.load(open(sys.argv[1]))' "$f" 2>/dev/null; then ok+=("$f"); else
      echo "left out (missing, or unfinished JSON): $f"; fi
  done
  [ ${#ok[@]} -gt 0 ] || return 1
  "$py" "$GC_HERE/tools/bench_table.py" "${ok[@]}" --device "$device" "${runlog[@]}" -o "$GC_DIR/h100_table.md" \
    && echo "wrote $GC_DIR/h100_table.md" && [ ${#ok[@]} = ${#json[@]} ]
}

# Only 8 files come back from the device tool: everything goes into one tarball, and the folder
# keeps the table, status.txt, the PNGs and the tarball.
pack_results() {
  local dir=$1
  (cd "$dir" && tar czf "$GC_SCRATCH/gpu-check.tar.gz" --exclude=gpu-check.tar.gz . && mv "$GC_SCRATCH/gpu-check.tar.gz" .) \
    || { log "packing the results failed"; return; }
  find "$dir" -mindepth 1 -maxdepth 1 ! -name gpu-check.tar.gz ! -name h100_table.md ! -name status.txt \
    ! -name '*.png' -exec rm -rf {} +
  log "results packed: $dir/gpu-check.tar.gz ($(du -h "$dir/gpu-check.tar.gz" | cut -f1)); kept: $(find "$dir" -mindepth 1 -maxdepth 1 -printf '%f ')"
}

# -------------------------------------------------------------------------------------- report
# Here, on a folder fetched from the device (read-only): unpack into DEST, redo table and figures.
report() {
  local src=${1:?usage: gpu-check.sh report FETCHED_DIR [DEST]} dest=${2:-$here/out/gpu-check-report}
  mkdir -p "$dest" || die "cannot create $dest"
  dest=$(cd "$dest" && pwd)
  cp -r "$src"/. "$dest"/ && chmod -R u+w "$dest"
  [ ! -f "$dest/gpu-check.tar.gz" ] || tar xzf "$dest/gpu-check.tar.gz" -C "$dest"
  export GC_DIR=$dest GC_HERE=$here GC_PRESET=$preset
  export GC_SCRATCH=${GPU_CHECK_SCRATCH:-$dest/scratch}
  phase_table; phase_figures
  log "report in $dest"
}

case ${1:-} in
  build) build ;;
  run) shift; run "$@" ;;
  all) shift; build && run "$@" ;;
  report) shift; report "$@" ;;
  _phase) "phase_$2" ;;
  *) sed -n '2,/^set -uo/p' "$self" | sed '$d; s/^# \{0,1\}//'; exit 2 ;;
esac
