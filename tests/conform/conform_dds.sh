#!/usr/bin/env bash
# conform_dds.sh ROW KIT_VENDOR IUT_VENDOR DOMAIN ROLE CASES [FAULT EXPECTED_TEXT]
# Runs `row conform` (kit on KIT_VENDOR) against `row vehicle` processes (on IUT_VENDOR) for the cases of ROLE
# matching CASES. Without FAULT every case must pass (exit 0, a JUnit report without failures). With FAULT the
# vehicle runs that fault agent (faulty_vehicle.sh) and the kit must fail (exit 1) with EXPECTED_TEXT in its output
# and a <failure> in the report. The kit starts, bounds and ends each vehicle by its pid (SIGTERM, then SIGKILL);
# the kit itself is bounded by timeout(1). Any DDS file left in /dev/shm is removed. The vehicle joins the kit
# (`--start join`): each case starts once it has heard the kit's vehicles, however slow discovery is.
set -u
row=$1 kit_vendor=$2 iut_vendor=$3 domain=$4 role=$5 cases=$6 fault=${7:-} expected=${8:-}
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d /tmp/row-conform-test-XXXXXX)
shm_before=$(ls /dev/shm 2>/dev/null | sort)
cleanup() {
  comm -13 <(echo "$shm_before") <(ls /dev/shm 2>/dev/null | sort) | while read -r f; do
    case "$f" in iceoryx*|iox*|cyclonedds*|fastrtps*) rm -f "/dev/shm/$f" ;; esac
  done
  rm -rf "$work"
}
trap cleanup EXIT
if [ -z "$fault" ]; then
  iut="$row vehicle --scenario {scene} --id {peer} --join"
else
  iut="$here/faulty_vehicle.sh $row '$fault' {scene} {peer} --join"
fi
timeout -k 5 200 "$row" conform --role "$role" --peer car1 --start join --startup-bound 60 --vendor "$kit_vendor" --iut-vendor "$iut_vendor" \
  --domain "$domain" --cases "$cases" --junit "$work/report.xml" --iut "$iut" >"$work/out.txt" 2>&1
code=$?
cat "$work/out.txt"
if [ -z "$fault" ]; then
  [ "$code" -eq 0 ] || { echo "expected exit 0, got $code"; exit 1; }
  grep -q 'failures="0"' "$work/report.xml" || { echo "the JUnit report has failures"; exit 1; }
else
  [ "$code" -eq 1 ] || { echo "expected exit 1 (a case failed), got $code"; exit 1; }
  grep -qF -- "$expected" "$work/out.txt" || { echo "expected the text: $expected"; exit 1; }
  grep -q '<failure message=' "$work/report.xml" || { echo "the JUnit report has no <failure>"; exit 1; }
fi
echo "conform_dds: ok"
