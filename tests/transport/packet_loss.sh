#!/usr/bin/env bash
# Real packet loss between two network namespaces (docs/faults-network.md, "Real packet loss (nftables)").
#   packet_loss.sh PROBE DOMAIN [LOSS%...]      (default losses: 0 20 50; ROW_LOSS_PINGS: requests per level, 200)
# As root: two namespaces of this test's own, joined by a veth pair (10.231.0.1/24 in A, 10.231.0.2/24 in B), with
# no route out of them. In A an nftables table drops LOSS% of the UDP packets that come in on the veth
# (`numgen random mod 100 < LOSS drop`). transport_probe runs two responders in A and, in B, a pinger (COUNT requests
# to the first, every one must be answered) and a requester (one negotiation with the second, which must end
# consented: the first stays granted to the pinger and would answer busy), over Cyclone DDS configured for
# the veth interface only (a Cyclone XML in the test's temp dir, passed with --vendor-config). The test prints the
# round trips and the nft counters, and fails unless packets were dropped at every loss above 0.
# Every process it starts runs under `timeout` and is killed by its pid on exit; the namespaces (and with them the
# veth pair and the nft table) and the temp dir are removed on every exit path. Not root: exit 77 (skipped).
set -u
probe=$1 domain=$2
shift 2
losses=("$@")
[ ${#losses[@]} -gt 0 ] || losses=(0 20 50)
pings=${ROW_LOSS_PINGS:-200}

if [ "$(id -u)" -ne 0 ] || ! command -v ip >/dev/null || ! command -v nft >/dev/null; then
  echo "SKIP: needs root, ip and nft"
  exit 77
fi

ns_a="row-loss-a-$$" ns_b="row-loss-b-$$"
if_a="rlossa$$" if_b="rlossb$$"  # at most 15 characters; they only ever exist inside the two namespaces
if_a=${if_a:0:15} if_b=${if_b:0:15}
addr_a=10.231.0.1 addr_b=10.231.0.2
dir=$(mktemp -d)
pids=()
shm_before=$(ls /dev/shm 2>/dev/null | sort)

cleanup() {
  for p in "${pids[@]}"; do kill -TERM "$p" 2>/dev/null; done
  for p in "${pids[@]}"; do
    for _ in $(seq 1 50); do kill -0 "$p" 2>/dev/null || break; sleep 0.1; done  # at most 5 s each
    kill -KILL "$p" 2>/dev/null
    wait "$p" 2>/dev/null
  done
  ip netns del "$ns_a" 2>/dev/null
  ip netns del "$ns_b" 2>/dev/null
  # Cyclone without iceoryx creates no /dev/shm files; remove any this run left, should one ever appear.
  comm -13 <(echo "$shm_before") <(ls /dev/shm 2>/dev/null | sort) | while read -r f; do
    case "$f" in iceoryx*|iox*|cyclonedds*) rm -f "/dev/shm/$f" ;; esac
  done
  rm -rf "$dir"
}
trap cleanup EXIT
trap 'exit 130' INT TERM HUP
fail() { echo "FAIL: $*"; exit 1; }

# --- two namespaces and a veth pair, created inside them (the host's interfaces are never touched) ---
ip netns add "$ns_a" || fail "ip netns add $ns_a"
ip netns add "$ns_b" || fail "ip netns add $ns_b"
ip -n "$ns_a" link add "$if_a" type veth peer name "$if_b" netns "$ns_b" || fail "veth pair"
for ns in "$ns_a" "$ns_b"; do
  ip netns exec "$ns" sysctl -qw net.ipv6.conf.all.disable_ipv6=1 net.ipv6.conf.default.disable_ipv6=1
  ip -n "$ns" link set lo up
done
ip -n "$ns_a" addr add "$addr_a/24" dev "$if_a"
ip -n "$ns_b" addr add "$addr_b/24" dev "$if_b"
ip -n "$ns_a" link set "$if_a" up
ip -n "$ns_b" link set "$if_b" up

# No route out: each namespace knows only its lo and the veth subnet, and has no default route.
for ns in "$ns_a" "$ns_b"; do
  echo "routes in $ns:"
  ip -n "$ns" route show | sed 's/^/  /'
  [ -z "$(ip -n "$ns" route show default)" ] || fail "$ns has a default route"
  [ -z "$(ip -n "$ns" route show | grep -v '^10\.231\.0\.0/24 ')" ] || fail "$ns has a route beyond 10.231.0.0/24"
done
if command -v ping >/dev/null; then
  ip netns exec "$ns_b" ping -c 1 -W 2 "$addr_a" >/dev/null || fail "no ping from $ns_b to $addr_a over the veth"
fi

# --- Cyclone configurations: the veth interface only, multicast for participant discovery only ---
cyclone_xml() {  # cyclone_xml INTERFACE
  cat <<EOF
<?xml version="1.0" encoding="UTF-8"?>
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain id="any">
    <General>
      <Interfaces>
        <NetworkInterface name="$1"/>
      </Interfaces>
      <AllowMulticast>spdp</AllowMulticast>
      <MulticastTimeToLive>1</MulticastTimeToLive>
      <DontRoute>true</DontRoute>
    </General>
    <Discovery>
      <ParticipantIndex>none</ParticipantIndex>
      <SPDPInterval>1s</SPDPInterval>
    </Discovery>
    <Internal>
      <HeartbeatInterval min="5ms" minsched="10ms" max="100ms">20ms</HeartbeatInterval>
      <NackDelay>10ms</NackDelay>
      <AutoReschedNackDelay>200ms</AutoReschedNackDelay>
    </Internal>
    <Tracing>
      <Verbosity>warning</Verbosity>
      <OutputFile>stderr</OutputFile>
    </Tracing>
  </Domain>
</CycloneDDS>
EOF
}
cyclone_xml "$if_a" >"$dir/cyclone-a.xml"
cyclone_xml "$if_b" >"$dir/cyclone-b.xml"

# --- the loss table in A, plus an output check in both: packets leaving for anywhere but the veth subnet, the
# --- DDS multicast groups or loopback (there should be none) ---
for ns in "$ns_a" "$ns_b"; do
  ip netns exec "$ns" nft -f - <<EOF || fail "nft check table in $ns"
table inet rowcheck {
  chain output {
    type filter hook output priority 0; policy accept;
    oifname != "lo" ip daddr != { 10.231.0.0/24, 224.0.0.0/4 } counter
    oifname != "lo" meta nfproto ipv6 counter
  }
}
EOF
done
set_loss() {  # set_loss PERCENT: resets the counters too
  ip netns exec "$ns_a" nft delete table inet rowloss 2>/dev/null
  {
    echo "table inet rowloss {"
    echo "  chain input {"
    echo "    type filter hook input priority 0; policy accept;"
    echo "    iifname \"$if_a\" meta l4proto udp counter"
    [ "$1" -gt 0 ] && echo "    iifname \"$if_a\" meta l4proto udp numgen random mod 100 < $1 counter drop"
    echo "  }"
    echo "}"
  } | ip netns exec "$ns_a" nft -f - || fail "nft loss table"
}
counter_of() {  # counter_of TABLE PATTERN: the packet count of the first rule of TABLE in A matching PATTERN
  ip netns exec "${3:-$ns_a}" nft list table inet "$1" | grep -- "$2" | head -1 |
    sed -n 's/.*counter packets \([0-9]*\) bytes.*/\1/p'
}

run() {  # run LOG TIMEOUT_S NAMESPACE ARGS...: one probe, bounded, its pid recorded
  local log=$1 limit=$2 ns=$3
  shift 3
  timeout -k 5 "$limit" ip netns exec "$ns" "$probe" --vendor=cyclonedds --domain="$domain" "$@" >"$log" 2>&1 &
  pids+=("$!")
}

summary=()
for loss in "${losses[@]}"; do
  echo "=== loss $loss % of the UDP packets into $ns_a ($if_a) ==="
  set_loss "$loss"
  run "$dir/responder-$loss.log" 150 "$ns_a" --role=responder --id=resp --limit=140 --vendor-config="$dir/cyclone-a.xml"
  responder=$!
  # A second responder for the requester: the first one stays granted to the pinger and would answer "busy".
  run "$dir/responder2-$loss.log" 150 "$ns_a" --role=responder --id=resp2 --limit=140 \
      --vendor-config="$dir/cyclone-a.xml"
  responder2=$!
  run "$dir/pinger-$loss.log" 100 "$ns_b" --role=pinger --id=ping --peer=resp --count="$pings" --limit=90 \
      --vendor-config="$dir/cyclone-b.xml"
  pinger=$!
  wait "$pinger"; ping_rc=$?
  run "$dir/requester-$loss.log" 40 "$ns_b" --role=requester --id=req --peer=resp2 --limit=30 \
      --vendor-config="$dir/cyclone-b.xml"
  requester=$!
  wait "$requester"; req_rc=$?
  kill -TERM "$responder" "$responder2" 2>/dev/null
  wait "$responder" "$responder2" 2>/dev/null
  rtt=$(grep '^round trips' "$dir/pinger-$loss.log")
  nego=$(grep '^negotiation' "$dir/requester-$loss.log")
  seen=$(counter_of rowloss 'udp counter')
  dropped=0
  [ "$loss" -gt 0 ] && dropped=$(counter_of rowloss 'drop')
  echo "pinger (exit $ping_rc): ${rtt:-no round trips}"
  echo "requester (exit $req_rc): ${nego:-no end}"
  echo "nft in $ns_a: $seen UDP packets in on $if_a, ${dropped:-?} dropped"
  ip netns exec "$ns_a" nft list table inet rowloss | sed 's/^/  /'
  if [ "$ping_rc" -ne 0 ] || [ "$req_rc" -ne 0 ]; then
    for f in responder responder2 pinger requester; do echo "--- $f log ---"; cat "$dir/$f-$loss.log"; done
    fail "at $loss % loss the negotiation did not complete (pinger exit $ping_rc, requester exit $req_rc)"
  fi
  [ "$loss" -eq 0 ] || [ "${dropped:-0}" -gt 0 ] || fail "at $loss % loss nft dropped no packet"
  summary+=("loss $loss %: ${rtt#round trips }; $nego; nft dropped ${dropped:-0} of $seen UDP packets in")
done

# --- part 2 (when ROW_LOSS_ROW and ROW_LOSS_SCENARIO are set): a lockstep fleet across the namespaces, `row fleet
# --- --no-spawn` in A and its vehicles (`row vehicle --index=K`) in B, at ROW_LOSS_FLEET % loss (default 20) ---
if [ -n "${ROW_LOSS_ROW:-}" ] && [ -n "${ROW_LOSS_SCENARIO:-}" ]; then
  row=$ROW_LOSS_ROW scenario=$ROW_LOSS_SCENARIO loss=${ROW_LOSS_FLEET:-20} vehicles=${ROW_LOSS_VEHICLES:-6}
  echo "=== fleet: $scenario, $vehicles vehicles in $ns_b, the fleet in $ns_a, loss $loss % ==="
  set_loss "$loss"
  started=$(date +%s.%N)
  timeout -k 5 150 ip netns exec "$ns_a" "$row" fleet "$scenario" --no-spawn --quiet --vendor cyclonedds \
    --domain "$domain" --until 30 --vendor-config "$dir/cyclone-a.xml" --trace "$dir/fleet.trace" \
    >"$dir/fleet.log" 2>&1 &
  fleet=$!
  pids+=("$fleet")
  for k in $(seq 0 $((vehicles - 1))); do
    timeout -k 5 150 ip netns exec "$ns_b" "$row" vehicle --scenario "$scenario" --index "$k" --vendor cyclonedds \
      --domain "$domain" --until 30 --vendor-config "$dir/cyclone-b.xml" >"$dir/vehicle-$k.log" 2>&1 &
    pids+=("$!")
  done
  wait "$fleet"; fleet_rc=$?
  wall=$(echo "$(date +%s.%N) $started" | awk '{ printf "%.1f", $1 - $2 }')
  seen=$(counter_of rowloss 'udp counter')
  dropped=0
  [ "$loss" -gt 0 ] && dropped=$(counter_of rowloss 'drop')
  cat "$dir/fleet.log"
  echo "fleet exit $fleet_rc after $wall s wall; nft dropped $dropped of $seen UDP packets in"
  if [ "$fleet_rc" -ne 0 ] || ! grep -q "Run: completed after 300 steps" "$dir/fleet.log"; then
    for k in $(seq 0 $((vehicles - 1))); do echo "--- vehicle $k ---"; tail -5 "$dir/vehicle-$k.log"; done
    fail "the fleet across the namespaces did not complete at $loss % loss"
  fi
  [ "$loss" -eq 0 ] || [ "${dropped:-0}" -gt 0 ] || fail "at $loss % loss nft dropped no packet"
  summary+=("fleet at loss $loss %: completed 300 steps with $vehicles vehicles in $wall s wall; nft dropped $dropped of $seen UDP packets in")
fi

for ns in "$ns_a" "$ns_b"; do
  stray=$(ip netns exec "$ns" nft list table inet rowcheck | sed -n 's/.*counter packets \([0-9]*\) bytes.*/\1/p' |
          awk '{ n += $1 } END { print n + 0 }')
  echo "packets out of $ns to an address outside 10.231.0.0/24 and the multicast groups: ${stray:-?}"
  [ "${stray:-1}" -eq 0 ] || fail "$ns sent packets to an address outside the namespaces"
done
leftover=$(comm -13 <(echo "$shm_before") <(ls /dev/shm 2>/dev/null | sort))
echo "new /dev/shm files: ${leftover:-none}"
echo "=== summary (Cyclone DDS over a veth pair, domain $domain, $pings requests per level) ==="
printf '%s\n' "${summary[@]}"
