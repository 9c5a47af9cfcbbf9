#!/usr/bin/env bash
# faulty_vehicle.sh ROW FAULT SCENE ID [ARGS...]: `row vehicle` on the kit's scene with fault agent FAULT (a
# scenario.proto FaultKind name, e.g. CONTRADICTORY_ANSWERS, or "IMPERSONATE forge: true") on vehicle ID, with
# ARGS (`--join`, or `--epoch-ns N`). The faulted scene is written beside the kit's (the kit removes its folder).
# exec: the kit's pid is the vehicle's.
set -eu
row=$1 fault=$2 scene=$3 id=$4
shift 4
faulted="${scene%.textproto}.fault.textproto"
sed "s/^vehicles { id: \"$id\" \(.*\) }\$/vehicles { id: \"$id\" \1 fault { kind: $fault } }/" "$scene" >"$faulted"
grep -q "fault { kind: $fault }" "$faulted" || { echo "faulty_vehicle.sh: no vehicle $id in $scene" >&2; exit 2; }
exec "$row" vehicle --scenario "$faulted" --id "$id" "$@"
