#!/bin/sh
# deb_runs_fleet.sh CPACK BUILD NETNS_RUN DOMAIN: makes the .deb of BUILD (cpack -G DEB, into a folder under /tmp), lists
# it, unpacks it into a staging tree and runs that tree's /usr/bin/row: the default fleet over Cyclone DDS in a
# network namespace of its own, on DOMAIN. Exit 0 when the fleet's ego completed its lane change.
set -eu
cpack=$1 build=$2 netns_run=$3 domain=$4
work=$(mktemp -d /tmp/row-deb-XXXXXX)
trap 'rm -rf "$work"' EXIT
"$cpack" -G DEB -B "$work/pkg" --config "$build/CPackConfig.cmake" >"$work/cpack.log" 2>&1 ||
  { tail -20 "$work/cpack.log"; exit 1; }
deb=$(ls "$work"/pkg/row_*.deb)
dpkg-deb -I "$deb" | grep -E '^ (Package|Version|Depends):'
dpkg-deb -c "$deb" | grep -E ' \./usr/(bin/row|lib/cmake/row/rowConfig\.cmake|include/row/host/vehicle_host\.hpp)$'
dpkg-deb -x "$deb" "$work/stage"
cd "$work"
timeout -k 5 300 "$netns_run" "$work/stage/usr/bin/row" fleet --domain "$domain" --trace "$work/fleet.trace" >"$work/fleet.out" 2>&1 ||
  { cat "$work/fleet.out"; exit 1; }
grep -E '^  ego +new +completed' "$work/fleet.out"
