# Sourced by the command-line regression scripts: the config of a small shaken quasi-2D layer
# (32 x 64 cells, a few ms per step) that runs for `max_steps` unless something stops it first.
#   small_config OUTPUT_DIR MAX_STEPS [extra [output] lines]
small_config() {
  cat <<TOML
[grid]
nx = 32
nz = 64
Lx = 32
Lz = 32
[run]
cycles = 50
max_steps = $2
[output]
dir = "$1"
${3:-}
TOML
}
export OMP_NUM_THREADS=1 OMP_PROC_BIND=false

# check CONDITION DESCRIPTION: count a check, report it when CONDITION (eval'ed) fails;
# report_checks at the end prints the tally and exits non-zero on any failure.
fails=0; n=0
check() { n=$((n+1)); if eval "$1"; then :; else echo "FAIL: $2"; fails=$((fails+1)); fi; }
report_checks() { echo "$((n - fails)) passed, $fails failed"; [ $fails -eq 0 ]; }
