#!/bin/sh
# netns_run_ephemeral_ports.sh NETNS_RUN: inside netns-run's namespace the ephemeral ports lie below every DDS port
# (1024-7399), so that no socket takes a port a DDS domain binds. Skipped (exit 0, a line saying so) when not root.
set -eu
netns_run=$1
if [ "$(id -u)" -ne 0 ] || ! command -v ip >/dev/null; then echo "not root: netns-run makes no namespace"; exit 0; fi
range=$("$netns_run" cat /proc/sys/net/ipv4/ip_local_port_range | tr -s ' \t' ' ')
if [ "$range" != "1024 7399" ]; then echo "ephemeral ports in the namespace: '$range', not '1024 7399'"; exit 1; fi
echo "ephemeral ports in the namespace: $range"
