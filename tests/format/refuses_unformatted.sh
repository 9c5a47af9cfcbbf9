#!/usr/bin/env bash
# refuses_unformatted.sh CHECK CLANG_FORMAT_FILE: scripts/check-format on a small tree of its own names a file that
# differs from its formatting and exits 1, and exits 0 once the file is formatted.
set -u
check=$1 style=$2
tree=$(mktemp -d /tmp/row-format-XXXXXX)
trap 'rm -rf "$tree"' EXIT
mkdir -p "$tree/src/model"
cp "$style" "$tree/.clang-format"
printf 'int  f( int x ){return x+1;}\n' >"$tree/src/model/a.cpp"
out=$("$check" "$tree")
code=$?
[ "$code" -eq 1 ] || { echo "expected exit 1, got $code: $out"; exit 1; }
grep -qF 'src/model/a.cpp: not formatted' <<<"$out" || { echo "the file is not named: $out"; exit 1; }
printf 'int f(int x) { return x + 1; }\n' >"$tree/src/model/a.cpp"
out=$("$check" "$tree") || { echo "expected exit 0 on a formatted tree: $out"; exit 1; }
echo "refuses_unformatted: ok"
