#!/usr/bin/env bash
# Lockstep determinism: one scenario and seed give the same trace digest in-process, on Cyclone DDS, on Fast DDS
# and on a mixed fleet.
#   same_trace.sh ROW DOMAIN VENDOR...
set -u
row=$1 domain=$2
shift 2
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
digests=()
for vendor in inproc "$@"; do
  out="$dir/$vendor.txt"
  timeout 240 "$row" fleet --quiet --until 10 --seed 4 --vendor "$vendor" --domain "$domain" \
    --trace "$dir/$vendor.trace" >"$out" 2>&1
  rc=$?
  digest=$(sed -n 's/^Trace: .*digest \([0-9a-f]*\))$/\1/p' "$out")
  echo "$vendor: exit $rc, digest ${digest:-none}"
  [ "$rc" -eq 0 ] && [ -n "$digest" ] || { cat "$out"; exit 1; }
  digests+=("$digest")
done
for d in "${digests[@]}"; do
  [ "$d" = "${digests[0]}" ] || { echo "FAIL: the digests differ"; exit 1; }
done
echo "same trace digest ${digests[0]} on inproc $*"
