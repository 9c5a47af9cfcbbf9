#!/bin/sh
# security_init.sh ROW CASE: one case of `row security init` as a user meets it, in a scratch directory of its own
# (removed on exit). No DDS; needs openssl (scripts/setup installs it).
#   traversal   --fleet-id ../x is refused (exit 2, one line) and nothing is written, inside DIR or beside it
#   duplicate   --vehicles a,a and --vehicles fleet,a (the default --fleet-id) are refused
#   openssl     an openssl that fails (a stand-in on PATH) leaves no directory, not even a partial one
#   scenario    --scenario FILE makes an identity for every vehicle of the file, generated traffic included
#   not_empty   a DIR that exists and is not empty is refused and left as it was
set -u
row=$1 case=$2
work=$(mktemp -d "${TMPDIR:-/tmp}/row-security-init.XXXXXX") || exit 90
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; ls -laR "$work" | head -n 40; exit 1; }
# refused EXPECTED_REGEX ARGS...: exit 2 and one line on stderr that matches.
refused() {
  regex=$1
  shift
  timeout -k 5 240 "$row" security init "$@" >"$work/out" 2>"$work/err" </dev/null
  rc=$?
  [ "$rc" = 2 ] || fail "exit $rc (expected 2): $* ($(head -c 300 "$work/err"))"
  [ "$(wc -l <"$work/err")" -eq 1 ] || fail "stderr is not one line: $(cat "$work/err")"
  grep -Eq -- "$regex" "$work/err" || fail "stderr does not match $regex: $(cat "$work/err")"
}
# nothing_but NAME...: the scratch directory holds exactly these entries (and the test's own out, err).
nothing_but() {
  got=$(ls -A "$work" | grep -v -x -e out -e err -e bin | sort | tr '\n' ' ')
  want=$(printf '%s\n' "$@" | grep -v '^$' | sort | tr '\n' ' ')
  [ "$got" = "$want" ] || fail "the scratch directory holds '$got', expected '$want'"
}
case $case in
  traversal)
    mkdir -p "$work/sec"
    refused "--fleet-id '\.\./x' is not a vehicle id" "$work/sec/k8" --vehicles a --fleet-id ../x
    [ -z "$(ls -A "$work/sec")" ] || fail "something was written in sec/"
    refused "--vehicles: '\.\./y' is not a vehicle id" "$work/sec/k9" --vehicles a,../y
    [ -z "$(ls -A "$work/sec")" ] || fail "something was written in sec/"
    ;;
  duplicate)
    refused "'a' is named twice" "$work/k" --vehicles a,a
    refused "'fleet' is named twice \(it is also --fleet-id\)" "$work/k" --vehicles fleet,a
    nothing_but
    ;;
  openssl)
    mkdir "$work/bin"
    printf '#!/bin/sh\necho "stand-in openssl fails" >&2\nexit 1\n' >"$work/bin/openssl"
    chmod +x "$work/bin/openssl"
    PATH="$work/bin:$PATH" timeout -k 5 240 "$row" security init "$work/deep/k" --vehicles a,b >"$work/out" 2>"$work/err" </dev/null
    rc=$?
    [ "$rc" = 2 ] || fail "exit $rc with a failing openssl (expected 2)"
    grep -q "openssl genpkey failed" "$work/err" || fail "no reason given: $(cat "$work/err")"
    nothing_but  # neither deep/ (created by this run) nor deep/k nor a partial sibling remains
    ;;
  scenario)
    timeout -k 5 60 "$row" scenario default >"$work/fig2.textproto" || fail "row scenario default"
    timeout -k 5 240 "$row" security init "$work/k" --scenario "$work/fig2.textproto" >"$work/out" 2>"$work/err" </dev/null ||
      fail "exit $? ($(cat "$work/err"))"
    for id in ego l1 t0 t18 fleet; do
      [ -f "$work/k/$id/cert.pem" ] && [ -f "$work/k/$id/permissions.p7s" ] || fail "no identity for $id"
    done
    grep -q "CA, governance and 22 identities" "$work/out" || fail "unexpected summary: $(cat "$work/out")"
    nothing_but fig2.textproto k
    refused "already holds a CA" "$work/k" --vehicles a
    refused "--vehicles and --scenario|excludes" "$work/k2" --vehicles a --scenario "$work/fig2.textproto"
    ;;
  not_empty)
    mkdir "$work/k"
    echo keep >"$work/k/notes.txt"
    refused "exists and is not an empty directory" "$work/k" --vehicles a
    [ "$(ls -A "$work/k")" = notes.txt ] || fail "DIR was changed"
    nothing_but k
    ;;
  *)
    echo "unknown case $case"
    exit 2
    ;;
esac
exit 0
