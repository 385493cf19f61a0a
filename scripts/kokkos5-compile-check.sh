#!/usr/bin/env bash
# Compile (-c, no link) granhydro's translation units against Kokkos 5.2.2's headers (nvcc: the
# device-side ones only):
#   scripts/kokkos5-compile-check.sh gcc    g++ -std=c++20 -fopenmp (the headers as shipped: OpenMP)
#   scripts/kokkos5-compile-check.sh nvcc   nvcc -cuda for sm_90's PTX (the overlay: Serial host + CUDA device)
# This proves the code is Kokkos-5 clean and device clean without a GPU. The headers come from
# scripts/setup-deps.sh kokkos5-headers. Objects go to build/k5-<mode>/ and are thrown away.
# Both stop early to keep CI short: what the check looks for (an API Kokkos 5 dropped, a host call
# in device code) is found by the front ends. g++ compiles at -O0 (half the time of -O1). nvcc runs
# its front end and device compiler (cudafe++ on every line, cicc on every kernel, down to Hopper's
# PTX) and stops there (-cuda): ptxas and the host compile of cudafe++'s output, 40% of its time,
# are skipped (the host side is g++'s mode). The `cuda` preset and scripts/gpu-check.sh build the
# real sm_90 code.
set -euo pipefail
mode=${1:?usage: kokkos5-compile-check.sh gcc|nvcc}
top=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cache=${GRANHYDRO_CACHE:-${XDG_CACHE_HOME:-$HOME/.cache}/granhydro}
k5="$cache/kokkos-5.2.2-headers"
[ -f "$k5/.granhydro-complete" ] || "$top/scripts/setup-deps.sh" kokkos5-headers
out="$top/build/k5-$mode"
mkdir -p "$out/generated/granhydro"
sed -e 's/@PROJECT_VERSION@/check/' -e 's/@GRANHYDRO_GIT_COMMIT@/check/' \
  "$top/cmake/version.hpp.in" > "$out/generated/granhydro/version.hpp"
printf '#pragma once\n#define GRANHYDRO_GIT_COMMIT "check"\n' > "$out/generated/granhydro/git_commit.hpp"
common=(-I"$top/include" -I"$out/generated" -I/usr/include/hdf5/serial -I"$top/tests/common" -DNDEBUG)
launcher=(); command -v ccache >/dev/null && launcher=(ccache)
case $mode in
  gcc)  cmd=("${launcher[@]}" g++ -std=c++20 -O0 -fopenmp -Wall -Wextra -Werror=return-type
             -isystem "$k5/usr/include/kokkos" "${common[@]}" -c) ;;
  nvcc) nvcc=$(command -v nvcc || echo /usr/local/cuda/bin/nvcc)
        cmd=("${launcher[@]}" "$nvcc" -x cu -std=c++20 -O0 -arch=compute_90 -code=compute_90 --extended-lambda
             --expt-relaxed-constexpr -Werror cross-execution-space-call
             -isystem "$k5/cuda-overlay" -isystem "$k5/usr/include/kokkos" "${common[@]}" -cuda) ;;
  *) echo "mode must be gcc or nvcc" >&2; exit 2 ;;
esac
mapfile -t units < <(cd "$top" && git ls-files --cached --others --exclude-standard \
  'src/*.cpp' 'tests/*.cpp' 'benchmarks/*.cpp' | sort)
# Host code (src/CMakeLists.txt: granhydro_config, granhydro_io, granhydro_app, granhydro_parallel and their tests)
# never sees Kokkos and is built by the host compiler even in a CUDA build, so nvcc skips it; the
# gcc mode still compiles it as C++20.
host_code='^(src/(config|io|app|parallel)|tests/(config|io))/'
if [ "$mode" = nvcc ]; then
  mapfile -t units < <(printf '%s\n' "${units[@]}" | grep -Ev "$host_code")
fi
echo "[k5-$mode] compiling ${#units[@]} translation units against Kokkos 5.2.2"
start=$(date +%s)
failed=0
printf '%s\n' "${units[@]}" | xargs -P "$(nproc)" -I{} bash -c '
  u={}; o="'"$out"'/$(echo "$u" | tr / _).o"
  if ! "$@" "'"$top"'/$u" -o "$o" > "$o.log" 2>&1; then echo "[k5] FAILED $u"; cat "$o.log" | head -40; exit 1; fi
  rm -f "$o"; echo "[k5] ok $u"' _ "${cmd[@]}" || failed=1
echo "[k5-$mode] $(( $(date +%s) - start )) s"
[ $failed = 0 ] && echo "[k5-$mode] all translation units compiled" || { echo "[k5-$mode] compile check FAILED"; exit 1; }
