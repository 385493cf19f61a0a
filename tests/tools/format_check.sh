#!/usr/bin/env bash
# scripts/format.sh --check must pass a file laid out as .clang-format says and fail (exit 1,
# naming it) on the same code misformatted, without changing either file.
set -euo pipefail
top=$1
work=$(mktemp -d "$top/tests/tools/.format-check-XXXXXX")  # inside the tree: .clang-format applies
trap 'rm -rf "$work"' EXIT
cat > "$work/good.cpp" <<'CPP'
namespace granhydro {

int twice(int x) { return 2 * x; }

}  // namespace granhydro
CPP
printf 'namespace granhydro {\nint   twice( int x ){\n   return 2*x;}\n}\n' > "$work/bad.cpp"
cp "$work/bad.cpp" "$work/bad.orig"
"$top/scripts/format.sh" --check "$work/good.cpp"
if out=$("$top/scripts/format.sh" --check "$work/good.cpp" "$work/bad.cpp"); then
  echo "FAIL: the check passed a misformatted file"; exit 1
fi
echo "$out" | grep -q "bad.cpp is not formatted" || { echo "FAIL: the check did not name bad.cpp: $out"; exit 1; }
echo "$out" | grep -q "good.cpp" && { echo "FAIL: the check named good.cpp: $out"; exit 1; }
cmp -s "$work/bad.cpp" "$work/bad.orig" || { echo "FAIL: --check changed the file"; exit 1; }
echo "format check: passes the formatted file, fails the misformatted one"
