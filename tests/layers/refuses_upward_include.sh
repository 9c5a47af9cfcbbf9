#!/usr/bin/env bash
# refuses_upward_include.sh CHECK: scripts/check-layers on a small tree of its own fails on an include that goes up
# a layer (model -> vehicle) and on a folder that is no layer, names both, and passes once they are gone.
set -u
check=$1
tree=$(mktemp -d /tmp/row-layers-XXXXXX)
trap 'rm -rf "$tree"' EXIT
mkdir -p "$tree/include/row/model" "$tree/include/row/vehicle" "$tree/src/model"
printf '#include "row/model/a.hpp"\n' >"$tree/include/row/vehicle/b.hpp"
printf '#include "row/vehicle/b.hpp"\n' >"$tree/src/model/a.cpp"
mkdir -p "$tree/src/gadgets"
out=$("$check" "$tree")
code=$?
[ "$code" -eq 1 ] || { echo "expected exit 1, got $code: $out"; exit 1; }
grep -qF 'src/model/a.cpp:1: model includes row/vehicle/...' <<<"$out" || { echo "no upward include named: $out"; exit 1; }
grep -qF 'src/gadgets/: a folder that is no layer' <<<"$out" || { echo "no unknown folder named: $out"; exit 1; }
rm "$tree/src/model/a.cpp"
rmdir "$tree/src/gadgets"
out=$("$check" "$tree") || { echo "expected exit 0 on a clean tree: $out"; exit 1; }
echo "refuses_upward_include: ok"
