#!/usr/bin/env bash
# One scenario with expectations (`expect { }`), run in-process and, when a vendor is given, as a lockstep fleet of
# processes over that vendor: every run must meet the scenario's expectations (row fleet exits 0, 5 when not), and
# the fleet's trace must have the in-process run's digest.
#   run_scenario.sh ROW SCENARIO [VENDOR DOMAIN]
set -u
row=$1 scenario=$2 vendor=${3:-} domain=${4:-0}
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
run() {  # run VENDOR: prints the digest, or fails with the run's output
  local v=$1 out="$dir/$1.txt"
  timeout 300 "$row" fleet "$scenario" --quiet --vendor "$v" --domain "$domain" --trace "$dir/$v.trace" >"$out" 2>&1
  local rc=$?
  local digest
  digest=$(sed -n 's/^Trace: .*digest \([0-9a-f]*\))$/\1/p' "$out")
  if [ "$rc" -ne 0 ] || [ -z "$digest" ]; then
    cat "$out" >&2
    echo "FAIL: $scenario on $v: exit $rc" >&2
    return 1
  fi
  echo "$digest"
}
inproc=$(run inproc) || exit 1
echo "inproc: expectations met, digest $inproc"
[ -z "$vendor" ] && exit 0
fleet=$(run "$vendor") || exit 1
echo "$vendor: expectations met, digest $fleet"
[ "$fleet" = "$inproc" ] || { echo "FAIL: the $vendor fleet's trace differs from the in-process run's"; exit 1; }
