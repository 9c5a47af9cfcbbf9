#!/usr/bin/env bash
# docker/compose.yaml is what `row scenario compose docker/scenario.textproto` prints, byte for byte.
# Usage: check_compose.sh ROW_BINARY SOURCE_DIR. On a difference: the diff, and how to regenerate the file.
set -uo pipefail
row=${1:?usage: check_compose.sh ROW_BINARY SOURCE_DIR}
cd "${2:?usage: check_compose.sh ROW_BINARY SOURCE_DIR}" || exit 1
if ! diff -u docker/compose.yaml <(timeout -k 5 60 "$row" scenario compose docker/scenario.textproto); then
  echo "check_compose: docker/compose.yaml differs from the command's output (above); regenerate it with" \
       "row scenario compose docker/scenario.textproto > docker/compose.yaml" >&2
  exit 1
fi
echo "check_compose: docker/compose.yaml is row scenario compose docker/scenario.textproto"
