# netns-hosts.sh: network namespaces as hosts, for fleets split over several hosts (docs/deployment.md).
# Source it (bash, as root), then:
#   hosts_up PREFIX SUBNET N   N namespaces PREFIX-a, PREFIX-b, ... ("hosts"), each with its lo and one veth named
#                              rowmh-a0, rowmh-b0, ... at SUBNET.1, SUBNET.2, ... /24 (SUBNET: three octets, e.g.
#                              10.232.0), plugged into the bridge rowmh-br of a namespace of its own, PREFIX-br
#                              (multicast snooping off: every port hears the discovery multicast). No namespace has
#                              a route beyond SUBNET.0/24; the root namespace and its eth0 are never touched.
#   hosts_down                 removes every namespace hosts_up made (and with them the veths and the bridge)
#   hosts_cut K / hosts_mend K takes host K's (0, 1, ...) link down / up at the bridge: the host is cut off
#   hosts_bytes / hosts_packets the bytes / packets all hosts have sent into the bridge so far
#   host_ns K, host_if K, host_addr K   host K's namespace, interface name, address
# Every name the namespaces hold begins with "rowmh-"; namespaces end up in HOSTS_MADE for hosts_down.
HOSTS_MADE=()
HOSTS_PREFIX=""
HOSTS_SUBNET=""
HOSTS_COUNT=0

_host_letter() { printf "\\$(printf '%03o' $((97 + $1)))"; }
host_ns() { echo "$HOSTS_PREFIX-$(_host_letter "$1")"; }
host_if() { echo "rowmh-$(_host_letter "$1")0"; }
host_addr() { echo "$HOSTS_SUBNET.$(($1 + 1))"; }
_host_port() { echo "rowmh-$(_host_letter "$1")1"; }  # the veth's end on the bridge

hosts_up() {  # hosts_up PREFIX SUBNET N: 0 on success
  HOSTS_PREFIX=$1 HOSTS_SUBNET=$2 HOSTS_COUNT=$3
  local br="$HOSTS_PREFIX-br" k ns
  ip netns add "$br" || return 1
  HOSTS_MADE+=("$br")
  ip -n "$br" link set lo up
  ip -n "$br" link add rowmh-br type bridge mcast_snooping 0 || return 1
  ip -n "$br" link set rowmh-br up
  for k in $(seq 0 $((HOSTS_COUNT - 1))); do
    ns=$(host_ns "$k")
    ip netns add "$ns" || return 1
    HOSTS_MADE+=("$ns")
    ip netns exec "$ns" sysctl -qw net.ipv6.conf.all.disable_ipv6=1 net.ipv6.conf.default.disable_ipv6=1
    ip -n "$ns" link set lo up
    ip -n "$br" link add "$(_host_port "$k")" type veth peer name "$(host_if "$k")" netns "$ns" || return 1
    ip -n "$br" link set "$(_host_port "$k")" master rowmh-br up || return 1
    ip -n "$ns" addr add "$(host_addr "$k")/24" dev "$(host_if "$k")" || return 1
    ip -n "$ns" link set "$(host_if "$k")" up || return 1
  done
  for k in $(seq 0 $((HOSTS_COUNT - 1))); do
    ns=$(host_ns "$k")
    # Only the subnet's route: a packet for anywhere else has no way out.
    if [ -n "$(ip -n "$ns" route show | grep -v "^$HOSTS_SUBNET\\.0/24 ")" ]; then
      echo "netns-hosts: $ns has a route beyond $HOSTS_SUBNET.0/24" >&2
      return 1
    fi
  done
}

hosts_down() {
  local ns
  for ns in "${HOSTS_MADE[@]}"; do ip netns del "$ns" 2>/dev/null; done
  HOSTS_MADE=()
}

hosts_cut() { ip -n "$HOSTS_PREFIX-br" link set "$(_host_port "$1")" down; }
hosts_mend() { ip -n "$HOSTS_PREFIX-br" link set "$(_host_port "$1")" up; }

_hosts_sum() {  # _hosts_sum COUNTER: a counter of the bridge-side veths, summed (rx there: sent by the hosts)
  local k n total=0
  for k in $(seq 0 $((HOSTS_COUNT - 1))); do
    n=$(ip netns exec "$HOSTS_PREFIX-br" cat "/sys/class/net/$(_host_port "$k")/statistics/$1" 2>/dev/null)
    total=$((total + ${n:-0}))
  done
  echo "$total"
}
hosts_bytes() { _hosts_sum rx_bytes; }
hosts_packets() { _hosts_sum rx_packets; }
