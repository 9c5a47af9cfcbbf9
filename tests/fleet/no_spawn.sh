#!/usr/bin/env bash
# `row fleet --no-spawn` with its vehicles started separately, as docker/compose.yaml does, on loopback.
#   no_spawn.sh ROW SCENARIO DOMAIN
# Every process it starts is killed by its pid on exit; every wait is bounded.
set -u
row=$1 scenario=$2 domain=$3
out=$(mktemp)
pids=()
# SIGTERM first (timeout(1) passes it on to its row), SIGKILL for what is left after 10 s, each by its pid.
cleanup() {
  for p in "${pids[@]}"; do kill -TERM "$p" 2>/dev/null; done
  for _ in $(seq 1 100); do
    alive=0
    for p in "${pids[@]}"; do kill -0 "$p" 2>/dev/null && alive=1; done
    [ "$alive" -eq 0 ] && break
    sleep 0.1
  done
  for p in "${pids[@]}"; do kill -KILL "$p" 2>/dev/null; wait "$p" 2>/dev/null; done
  rm -f "$out"
}
trap cleanup EXIT
timeout -k 5 90 "$row" fleet "$scenario" --no-spawn --quiet --domain "$domain" --until 30 >"$out" 2>&1 &
fleet=$!
pids+=("$fleet")
for id in ego t0 t1 t2 t3 t4; do
  timeout -k 5 90 "$row" vehicle --scenario "$scenario" --id "$id" --domain "$domain" --until 30 >/dev/null 2>&1 &
  pids+=("$!")
done
for _ in $(seq 1 600); do kill -0 "$fleet" 2>/dev/null || break; sleep 0.1; done  # at most 60 s
if kill -0 "$fleet" 2>/dev/null; then echo "fleet did not finish within 60 s"; cat "$out"; exit 1; fi
wait "$fleet"; rc=$?
cat "$out"
[ "$rc" -eq 0 ] || { echo "fleet exit code $rc"; exit 1; }
grep -q "Run: completed after 300 steps" "$out"
