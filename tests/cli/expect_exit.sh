#!/bin/sh
# expect_exit.sh CODE LINES REGEX COMMAND [ARG...]: runs COMMAND and passes when its exit code is CODE, its stderr
# has exactly LINES lines ("-": any number) and matches the extended regular expression REGEX ("" : anything).
# An argument @EMPTY@ is passed as the empty string (CMake drops empty list elements).
# The row CLI tests (tests/cli/CMakeLists.txt) use it for usage errors: exit 2 and one line that says why.
set -u
code=$1 lines=$2 regex=$3
shift 3
n=$#
for a in "$@"; do
  [ "$a" = "@EMPTY@" ] && a=""
  set -- "$@" "$a"
done
shift "$n"
err=$(mktemp "${TMPDIR:-/tmp}/row-cli-err.XXXXXX") || exit 90
trap 'rm -f "$err"' EXIT
"$@" >/dev/null 2>"$err" </dev/null
rc=$?
n=$(wc -l <"$err")
fail=0
if [ "$rc" != "$code" ]; then echo "exit code $rc, expected $code"; fail=1; fi
if [ "$lines" != "-" ] && [ "$n" -ne "$lines" ]; then echo "stderr has $n lines, expected $lines"; fail=1; fi
if [ -n "$regex" ] && ! grep -Eq -- "$regex" "$err"; then echo "stderr does not match: $regex"; fail=1; fi
if [ "$fail" != 0 ]; then
  echo "command: $*"
  echo "stderr (first 20 lines):"
  head -n 20 "$err" | cut -c 1-300
  exit 1
fi
exit 0
