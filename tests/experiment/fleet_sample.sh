#!/usr/bin/env bash
# A sample of Fig 9's trials run twice: in-process (row experiment trial) and as a lockstep fleet of one process per
# vehicle over Cyclone DDS (row fleet on the trial's scenario, row experiment trial-scenario). Each trial must end
# the same way: completed or not, and at the same time.
#   fleet_sample.sh ROW DOMAIN N [FLOW [SEED [ARMS]]]     (FIRST=k in the environment: start at trial k)
# ARMS: space-separated strategy:consent pairs, trial k uses arm k mod |ARMS| (default "new:0.5 new:0.25 new:1 rss:0").
# DROP_BACK in the environment: the search speed, m/s (default 3, the uncalibrated model: the experiments' calibrated
# 12.27 m/s generates 60-80 vehicles a trial at 1200 veh/h instead of 18-30, each a process of the fleet).
set -u
row=$1 domain=$2 n=$3 flow=${4:-1200} seed=${5:-1} drop_back=${DROP_BACK:-3}
read -r -a arms <<<"${6:-new:0.5 new:0.25 new:1 rss:0}"
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
same=0
started=$(date +%s)
for ((k = ${FIRST:-0}; k < n; k++)); do
  arm=${arms[$((k % ${#arms[@]}))]}
  strategy=${arm%%:*} consent=${arm##*:}
  args=(--strategy "$strategy" --consent "$consent" --flow "$flow" --seed "$seed" --index "$k" --drop-back "$drop_back")
  line=$(timeout -k 5 300 "$row" experiment trial "${args[@]}") || { echo "FAIL: in-process trial $k: $line"; exit 1; }
  outcome=$(sed -n 's/^trial [0-9]* seed [0-9]*: \([a-z]*\) time_s \([0-9.]*\) .*/\1/p' <<<"$line")
  time_s=$(sed -n 's/^trial [0-9]* seed [0-9]*: \([a-z]*\) time_s \([0-9.]*\) .*/\2/p' <<<"$line")
  timeout -k 5 60 "$row" experiment trial-scenario "${args[@]}" >"$dir/$k.textproto" || { echo "FAIL: trial-scenario $k"; exit 1; }
  # The outcome is decided once the ego has completed: run the fleet just past that (or to the cap).
  until=$(awk -v o="$outcome" -v t="$time_s" 'BEGIN { if (o == "completed") printf "%.1f", t + 0.5; else print "" }')
  until_args=()
  [ -n "$until" ] && until_args=(--until "$until")
  out="$dir/$k.fleet.txt"
  # --startup-bound: a hang bound of the join (the flake hunt saw 17 of 21 vehicles not ready within 20 s under load)
  timeout 900 "$row" fleet "$dir/$k.textproto" --vendor cyclonedds --domain "$domain" --quiet --startup-bound 120 \
    "${until_args[@]}" \
    --trace "$dir/$k.trace" >"$out" 2>&1
  rc=$?
  fleet_line=$(awk '$1 == "ego" { print; exit }' "$out")
  # vehicle strategy outcome... time_s requests consented rejected timed_out returns ("no move" is two words)
  fleet_outcome=$(awk '{ o = $3; for (i = 4; i <= NF - 6; i++) o = o " " $i; print o }' <<<"$fleet_line")
  fleet_time=$(awk '{ print $(NF - 5) }' <<<"$fleet_line")
  expected_outcome=$([ "$outcome" = completed ] && echo completed || echo "not completed")
  got_outcome=$([ "$fleet_outcome" = completed ] && echo completed || echo "not completed")
  expected_time=$([ "$outcome" = completed ] && echo "$time_s" || echo "-")
  vehicles=$(grep -c '^vehicles {' "$dir/$k.textproto")
  printf 'trial %2d %-8s in-process: %-9s %6s s | cyclonedds (%d processes, exit %d): %-10s %6s s\n' "$k" "$arm" \
    "$outcome" "$time_s" "$vehicles" "$rc" "$fleet_outcome" "$fleet_time"
  if [ "$rc" -ne 0 ] || [ "$expected_outcome" != "$got_outcome" ] || [ "$expected_time" != "$fleet_time" ]; then
    echo "FAIL: trial $k differs (or the fleet failed)"
    cat "$out"
    exit 1
  fi
  same=$((same + 1))
done
echo "$same/$((n - ${FIRST:-0})) trials: same outcome in-process and over cyclonedds (flow $flow veh/h, seed $seed, $(($(date +%s) - started)) s)"
