#!/usr/bin/env bash
# `granhydro eos-table` prints to stdout and writes nothing unless asked (--csv FILE), never
# replaces a file without --overwrite, keeps stdout free of Kokkos's messages, and reports bad
# options with readable bounds (no 309-digit numbers).
set -u
exe=$1
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
source "$(dirname "$0")/small_run.sh"
mkdir "$work/cwd"; cd "$work/cwd"

"$exe" eos-table > ../out 2> ../err; rc=$?
check "[ $rc -eq 0 ] && head -1 ../out | grep -q '^Equation of state' && [ \$(wc -l < ../out) -eq 28 ]" \
  "eos-table: exit code $rc, output: $(head -3 ../out) $(cat ../err)"
check "[ -z \"\$(ls -A)\" ]" "eos-table wrote $(ls -A) into the working directory"

echo precious > t.csv
"$exe" eos-table --csv t.csv > ../out 2> ../err; rc=$?
check "[ $rc -eq 2 ] && grep -q 't.csv exists: pass --overwrite' ../err && [ \"\$(cat t.csv)\" = precious ]" \
  "--csv over an existing file: exit code $rc, $(cat ../err), t.csv: $(head -1 t.csv)"
"$exe" eos-table --csv t.csv --overwrite --rows 7 > ../out 2> ../err; rc=$?
check "[ $rc -eq 0 ] && head -1 t.csv | grep -q '^nu,n,g0,chi,p,c,mu,lambda,kappa,gamma,ell,dufour,zeta$' && [ \$(wc -l < t.csv) -eq 8 ]" \
  "--csv --overwrite: exit code $rc: $(cat ../err)"
"$exe" eos-table --csv new.csv --rows 3 > ../out 2> ../err; rc=$?
check "[ $rc -eq 0 ] && [ \$(wc -l < new.csv) -eq 4 ] && grep -q 'wrote new.csv' ../out" "--csv new.csv: exit code $rc"
# CSV on stdout, and nothing else there, even with Kokkos's OMP_PROC_BIND warning provoked
KOKKOS_DISABLE_WARNINGS=OFF OMP_PROC_BIND= "$exe" eos-table --csv - --rows 5 > ../out 2> ../err; rc=$?
check "[ $rc -eq 0 ] && head -1 ../out | grep -q '^nu,' && [ \$(wc -l < ../out) -eq 6 ] && [ \$(grep -vc '^[0-9nu]' ../out) -eq 0 ]" \
  "--csv -: exit code $rc, stdout: $(cat ../out)"

# a run's stdout holds no Kokkos warning either (Kokkos prints it on std::cout at initialize); with
# the OpenMP backend and KOKKOS_DISABLE_WARNINGS=OFF the warning is provoked, and must be on stderr
small_config ../run 3 > ../run.toml
env -u OMP_PROC_BIND -u OMP_PLACES KOKKOS_DISABLE_WARNINGS=OFF "$exe" run ../run.toml --quiet --overwrite > ../out 2> ../err; rc=$?
check "[ $rc -eq 0 ] && ! grep -q 'OMP_PROC_BIND\|Kokkos::' ../out" \
  "Kokkos's warning on stdout: exit code $rc; stdout: $(grep 'OMP_PROC_BIND\|Kokkos::' ../out)"
if "$exe" --version | grep -q OpenMP; then
  check "grep -q 'OMP_PROC_BIND' ../err" "Kokkos's OMP_PROC_BIND warning not provoked: $(cat ../err)"
fi
# a quiet start: by default neither stream carries it
env -u OMP_PROC_BIND -u OMP_PLACES -u KOKKOS_DISABLE_WARNINGS "$exe" run ../run.toml --quiet --overwrite > ../out 2> ../err; rc=$?
check "[ $rc -eq 0 ] && ! grep -q 'OMP_PROC_BIND\|Kokkos::' ../out ../err" \
  "the default start is not quiet: exit code $rc; $(cat ../out ../err)"
check "env -u OMP_PROC_BIND \"$exe\" --version | grep -q 'OMP_PROC_BIND=(unset).*spread'" "--version gives no binding advice"

# readable bounds
for bad in "--T -1:--T -1 is out of range: must be a finite number > 0" \
           "--T inf:must be a finite number > 0" \
           "--nu-min 0:--nu-min 0 is out of range: must be a volume fraction in (0, 1)" \
           "--nu-max 1.5:must be a volume fraction in (0, 1)" \
           "--rows 0:must be in [1, 100000]" \
           "--set granular.e=2:granular.e = 2 is out of range: must be a number in (0, 1]" \
           "--e 0:granular.e = 0 is out of range"; do
  opts=${bad%%:*}; want=${bad#*:}
  "$exe" eos-table $opts > ../out 2> ../err; rc=$?
  check "[ $rc -eq 2 ] && grep -qF -- '$want' ../err && ! grep -Eq '[0-9]{20}' ../err && [ ! -s ../out ]" \
    "eos-table $opts: exit code $rc: $(cat ../err)"
done
check "[ -z \"\$(ls -A | grep -v '^t.csv$\|^new.csv$')\" ]" "eos-table wrote $(ls -A) into the working directory"
report_checks
