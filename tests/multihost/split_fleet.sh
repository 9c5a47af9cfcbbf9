#!/usr/bin/env bash
# One lockstep fleet split over three hosts (docs/deployment.md), the hosts being three network namespaces joined by
# a bridge (scripts/netns-hosts.sh: 10.232.0.1-3/24, the bridge in a fourth namespace, no route out of any).
#   split_fleet.sh ROW SCENARIO DOMAIN [SETUP [HOST2]]
#   ROW_MH_UNTIL: simulated s of each run (default 30); ROW_MH_PART_BOUND: wall s each part may take (default 120)
# SETUP: cyclonedds-multicast (default): Cyclone DDS, each host on its own interface with multicast discovery
#        (--network interface:NAME); fastdds-discovery-server: Fast DDS, every participant a client of a discovery
#        server in host 0 (scripts/fastdds-discovery-server; --network discovery-server:10.232.0.1:11811@NAME);
#        fastdds-multicast: Fast DDS, each host on its own interface with multicast discovery (a comparison).
# 1. `row fleet --vendor inproc` gives the reference trace digest of SCENARIO and its seed.
# 2. `row fleet --hosts FILE --part K` in namespace K (K = 0, 1, 2), the networks from the hosts file: the same
#    digest, and part 0's summary.
# HOST2: the vehicles host 2 runs, comma-separated (default: the hosts file's even split). Give it the f2 of a
#        merging vehicle, so that the cut leaves a lost vehicle beside one that still has to merge.
# 3. The same, with host 2's link taken down at the bridge once the run is under way: part 0 must report exactly
#    host 2's vehicles lost, go on without them to the end, and see no right-of-way violation and no collision;
#    in particular no move into a lost vehicle's area (judged at its last state and speed, row/vehicle/referee.hpp):
#    the count is printed.
# Every process runs under `timeout` and is ended by its pid; the namespaces, their veths and bridge, and the temp
# dir are removed on every exit path. Not root, or no `ip`: exit 77 (skipped).
set -u
row=$1 scenario=$2 domain=$3 setup=${4:-cyclonedds-multicast} host2=${5:-}
until_s=${ROW_MH_UNTIL:-30}
part_bound=${ROW_MH_PART_BOUND:-120}
here=$(cd "$(dirname "$0")" && pwd)

if [ "$(id -u)" -ne 0 ] || ! command -v ip >/dev/null; then
  echo "SKIP: needs root and ip"
  exit 77
fi
# shellcheck source=../../scripts/netns-hosts.sh
. "$here/../../scripts/netns-hosts.sh"

dir=$(mktemp -d)
pids=()
shm_before=$(ls /dev/shm 2>/dev/null | sort)
cleanup() {
  local p
  for p in "${pids[@]}"; do kill -TERM "$p" 2>/dev/null; done
  for p in "${pids[@]}"; do
    for _ in $(seq 1 50); do kill -0 "$p" 2>/dev/null || break; sleep 0.1; done  # at most 5 s each
    kill -KILL "$p" 2>/dev/null
    wait "$p" 2>/dev/null
  done
  hosts_down
  # Cyclone without iceoryx makes no /dev/shm files; remove any this run left, should one appear.
  comm -13 <(echo "$shm_before") <(ls /dev/shm 2>/dev/null | sort) | while read -r f; do
    case "$f" in iceoryx*|iox*|cyclonedds*) rm -f "/dev/shm/$f" ;; esac
  done
  rm -rf "$dir"
}
trap cleanup EXIT
trap 'exit 130' INT TERM HUP
fail() { echo "FAIL: $*"; exit 1; }
digest_of() { sed -n 's/^Trace: .*digest \([0-9a-f]*\))$/\1/p' "$1"; }

hosts_up "rowmh-$$" 10.232.0 3 || fail "could not make the namespaces"
case $setup in
  cyclonedds-multicast)
    vendor=cyclonedds
    network() { echo "interface:$(host_if "$1")"; }
    ;;
  fastdds-multicast)
    vendor=fastdds
    network() { echo "interface:$(host_if "$1")"; }
    ;;
  fastdds-discovery-server)
    command -v fast-discovery-server >/dev/null || { echo "SKIP: no fast-discovery-server (fastdds-tools)"; exit 77; }
    vendor=fastdds
    network() { echo "discovery-server:$(host_addr 0):11811@$(host_if "$1")"; }
    timeout -k 5 $((2 * part_bound + 60)) ip netns exec "$(host_ns 0)" "$here/../../scripts/fastdds-discovery-server" "$(host_addr 0)" \
      >"$dir/server.log" 2>&1 &
    pids+=("$!")
    ;;
  *) fail "unknown setup $setup" ;;
esac
cat >"$dir/hosts.textproto" <<EOF
schema_version: 1
part { name: "a" network: "$(network 0)" }
part { name: "b" network: "$(network 1)" }
part { name: "c" network: "$(network 2)"$(for v in ${host2//,/ }; do printf ' vehicles: "%s"' "$v"; done) }
EOF
if command -v ping >/dev/null; then
  ip netns exec "$(host_ns 1)" ping -c 1 -W 2 "$(host_addr 0)" >/dev/null 2>&1 || fail "no ping from host 1 to host 0"
fi

# --- 1: the reference, in-process ---
timeout -k 5 60 "$row" fleet "$scenario" --quiet --vendor inproc --until "$until_s" --trace "$dir/inproc.trace" \
  >"$dir/inproc.log" 2>&1
reference=$(digest_of "$dir/inproc.log")
[ -n "$reference" ] || { cat "$dir/inproc.log"; fail "no digest from the in-process run"; }
echo "inproc: digest $reference"

split_run() {  # split_run NAME [--loss-bound S]: starts the three parts; part 0's pid in $part0, the others' in $parts
  local name=$1 k
  shift
  parts=()
  for k in 2 1 0; do
    timeout -k 5 "$part_bound" ip netns exec "$(host_ns "$k")" "$row" fleet "$scenario" --quiet --vendor "$vendor" \
      --domain "$domain" --until "$until_s" --hosts "$dir/hosts.textproto" --part "$k" \
      --trace "$dir/$name.trace" --startup-bound 60 "$@" >"$dir/$name-$k.log" 2>&1 &
    pids+=("$!")
    if [ "$k" -eq 0 ]; then part0=$!; else parts+=("$!"); fi
  done
}
show_logs() { local f; for f in "$dir/$1"-*.log; do echo "--- $f ---"; cat "$f"; done; }

# --- 2: split over the three hosts ---
bytes_before=$(hosts_bytes)
# Nobody is to be lost here: generous loss and step bounds, so that a vehicle a loaded machine leaves without a
# core for seconds is waited for, not dropped (a lost vehicle changes the run, and the digest with it).
split_run split --loss-bound 30 --step-bound 60
wait "$part0"; rc0=$?
for p in "${parts[@]}"; do wait "$p"; done
cat "$dir/split-0.log"
for k in 1 2; do grep -E '^(row fleet: part|Part )' "$dir/split-$k.log"; done
split=$(digest_of "$dir/split-0.log")
echo "split over 3 hosts ($setup): exit $rc0, digest ${split:-none}, $(($(hosts_bytes) - bytes_before)) bytes into the bridge"
[ "$rc0" -eq 0 ] || { show_logs split; fail "the split run ended with exit $rc0"; }
for k in 1 2; do grep -q '^Part [0-9]*: every vehicle left' "$dir/split-$k.log" || { show_logs split; fail "part $k"; }; done
[ "$split" = "$reference" ] || fail "the split run's digest $split differs from the in-process $reference"

# --- 3: host 2 cut off mid-run ---
cut_ids=$(sed -n 's/^row fleet: part 2 (c) of .*: [0-9]* vehicles (\(.*\)), network .*/\1/p' "$dir/split-2.log")
[ -n "$cut_ids" ] || fail "part 2's vehicles are not in its log"
split_run cut --loss-bound 5
for _ in $(seq 1 600); do grep -q '^Join: ' "$dir/cut-0.log" && break; sleep 0.1; done  # at most 60 s
grep -q '^Join: ' "$dir/cut-0.log" || { show_logs cut; fail "the fleet did not join within 60 s"; }
# Cut at once: the run is under way from its first tick, and a lockstep fleet can finish its 300 steps within a
# second of the join (docs/performance.md, "Lockstep speed"), so a wait here could miss the run.
hosts_cut 2
echo "host 2 ($(host_ns 2)) cut off at the bridge, $(grep '^Join: ' "$dir/cut-0.log")"
wait "$part0"; rc0=$?
for p in "${parts[@]}"; do wait "$p"; done
cat "$dir/cut-0.log"
lost=$(sed -n 's/^  lost \([^ ]*\) at step .*/\1/p' "$dir/cut-0.log" | sort | tr '\n' ' ')
expected=$(echo "$cut_ids" | tr -d ' ' | tr ',' '\n' | sort | tr '\n' ' ')
echo "lost: $lost"
echo "host 2 ran: $expected"
grep -q "^Run: completed after $((${until_s%.*} * 10)) steps" "$dir/cut-0.log" || { show_logs cut; fail "the run did not go on to its end"; }
[ "$lost" = "$expected" ] || fail "the fleet lost '$lost', not host 2's vehicles '$expected'"
grep -q '^Collisions: none' "$dir/cut-0.log" || fail "a collision after the cut"
entered=$(sed -n "s/^Moves into a lost vehicle's area: \([0-9]*\) (lost vehicles judged at their last speed: \([0-9]*\))$/\1 \2/p" \
  "$dir/cut-0.log")
[ -n "$entered" ] || fail "part 0 printed no count of moves into a lost vehicle's area"
echo "moves into a lost vehicle's area: ${entered% *} (lost vehicles judged at their last state and speed: ${entered#* })"
[ "${entered% *}" = 0 ] || fail "a vehicle moved into the area of a lost one"
[ "${entered#* }" = "$(echo "$expected" | wc -w)" ] || fail "the referee judged ${entered#* } lost vehicles, not all of host 2's"
grep -q '^Right-of-way violations: 0' "$dir/cut-0.log" || fail "a right-of-way violation after the cut"
# Vehicles lost and not expected by the scenario: exit 3, by design (docs/fleet.md).
[ "$rc0" -eq 3 ] || fail "part 0 exit $rc0, not 3 (vehicles lost)"
grep -q '^Part 1: every vehicle left' "$dir/cut-1.log" || { show_logs cut; fail "a vehicle of host 1 failed"; }

leftover=$(comm -13 <(echo "$shm_before") <(ls /dev/shm 2>/dev/null | sort))
echo "new /dev/shm files: ${leftover:-none}"
echo "same trace digest $reference in-process and split over 3 hosts ($setup); host 2 cut off: its vehicles lost, the run went on"
