#!/usr/bin/env bash
# The C++ layout of .clang-format, applied or checked:
#   scripts/format.sh            format every tracked C++ file in place
#   scripts/format.sh --check    list the files that differ and exit 1 (CI: .ci/run); nothing is changed
#   scripts/format.sh [--check] FILE...   the same for the given files only
# Uses clang-format 14 (Debian 12's `clang-format`; scripts/setup-deps.sh installs it): another
# major version lays some constructs out differently, so the check insists on 14.
set -euo pipefail
top=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
check=0
if [ "${1:-}" = --check ]; then check=1; shift; fi
cf=$(command -v clang-format-14 || command -v clang-format || true)
[ -n "$cf" ] || { echo "format: clang-format not found (scripts/setup-deps.sh packages installs it)" >&2; exit 2; }
"$cf" --version | grep -q "version 14\." || { echo "format: $cf is not clang-format 14" >&2; exit 2; }
if [ $# -gt 0 ]; then
  files=("$@")
else
  mapfile -t files < <(cd "$top" && git ls-files --cached --others --exclude-standard \
    '*.cpp' '*.hpp' | grep -E '^(src|include|tests|benchmarks)/' | sed "s|^|$top/|")
fi
if [ $check = 0 ]; then
  "$cf" -i --style=file "${files[@]}"
  exit 0
fi
bad=0
for f in "${files[@]}"; do
  if ! "$cf" --style=file --dry-run -Werror "$f" >/dev/null 2>&1; then
    echo "format: ${f#"$top"/} is not formatted (run scripts/format.sh)"
    bad=1
  fi
done
[ $bad = 0 ] && echo "format: ${#files[@]} files formatted as .clang-format says"
exit $bad
