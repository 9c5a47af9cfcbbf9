#!/bin/sh
# trace_name.sh ROW: a scenario's name is free text; the default trace file of `row fleet` stays in the working
# folder whatever the name holds ("../x/y z": row-_._x_y_z-seed1-inproc.trace), and nothing is written elsewhere.
set -eu
row=$1
dir=$(mktemp -d /tmp/row-trace-name-XXXXXX)
trap 'rm -rf "$dir"' EXIT
mkdir "$dir/run"
timeout -k 5 60 "$row" scenario default | sed 's/^name: .*/name: "..\/x\/y z"/' >"$dir/run/s.textproto"
cd "$dir/run"
timeout -k 5 60 "$row" fleet s.textproto --vendor inproc --until 1 --quiet >/dev/null
[ -f "row-_._x_y_z-seed1-inproc.trace" ] || { echo "no row-_._x_y_z-seed1-inproc.trace in the working folder"; ls -R "$dir"; exit 1; }
[ "$(find "$dir" -name '*.trace' | wc -l)" -eq 1 ] || { echo "a trace outside the working folder"; ls -R "$dir"; exit 1; }
echo "trace_name: ok"
