#!/bin/sh
# install_example.sh CMAKE BUILD SOURCE NETNS_RUN DOMAIN: installs BUILD (cmake --install, DESTDIR staging under /tmp),
# builds examples/own_loop against the staged tree with find_package(row), and runs it in-process and over
# Cyclone DDS (in a network namespace of its own, on DOMAIN). Exit 0 when both runs completed the lane change.
set -eu
cmake=$1 build=$2 src=$3 netns_run=$4 domain=$5
work=$(mktemp -d /tmp/row-install-XXXXXX)
trap 'rm -rf "$work"' EXIT
DESTDIR=$work/stage "$cmake" --install "$build" --prefix /usr >"$work/install.log"
"$cmake" -S "$src/examples/own_loop" -B "$work/own_loop" -DCMAKE_PREFIX_PATH="$work/stage/usr" >"$work/configure.log" ||
  { cat "$work/configure.log"; exit 1; }
"$cmake" --build "$work/own_loop" >"$work/build.log" 2>&1 || { tail -30 "$work/build.log"; exit 1; }
# The example links only what it asked for: no Protobuf, no CLI.
link="$work/own_loop/CMakeFiles/own_loop.dir/link.txt"
[ -f "$link" ] || { echo "no $link: cannot tell what own_loop links"; exit 1; }
if grep -q protobuf "$link"; then
  echo "own_loop links Protobuf, which the core and transport components do not need"; exit 1
fi
timeout -k 5 60 "$work/own_loop/own_loop" inproc
timeout -k 5 120 "$netns_run" "$work/own_loop/own_loop" cyclonedds "$domain"
