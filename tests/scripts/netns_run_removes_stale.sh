#!/bin/sh
# netns_run_removes_stale.sh NETNS_RUN: a row-test-PID-* namespace whose PID is no process (what a netns-run killed
# with SIGKILL leaves) is removed by the next netns-run; the namespace of a live one is kept. Skipped (exit 0, a
# line saying so) when not root.
set -eu
netns_run=$1
if [ "$(id -u)" -ne 0 ] || ! command -v ip >/dev/null; then echo "not root: netns-run makes no namespace"; exit 0; fi
sh -c 'exit 0' & dead=$!
wait "$dead"
sleep 60 & alive=$!
stale="row-test-$dead-1" kept="row-test-$alive-1"
trap 'kill "$alive" 2>/dev/null || true; ip netns del "$stale" 2>/dev/null || true; ip netns del "$kept" 2>/dev/null || true' EXIT
ip netns add "$stale"
ip netns add "$kept"
"$netns_run" true
if ip netns list | grep -q "^$stale\b"; then echo "netns-run left $stale, whose process $dead is gone"; exit 1; fi
if ! ip netns list | grep -q "^$kept\b"; then echo "netns-run removed $kept, whose process $alive lives"; exit 1; fi
echo "removed $stale (process $dead gone), kept $kept (process $alive alive)"
