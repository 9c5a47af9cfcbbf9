#!/usr/bin/env bash
# iut_descriptors.sh ROW DOMAIN: the implementation under test that `row conform` starts holds no descriptor of the
# kit (issue 18). The IUT here is a shell script that lists which of its descriptors from 3 up refer to an open
# file of its parent, the kit (a socket or pipe inherited across exec keeps its inode; devices are left out: each
# process opens its own), then waits to be ended. The kit fails the case (this IUT is no vehicle); the list must
# be empty. Bounded by timeout(1); the work folder and any DDS file left in /dev/shm are removed.
set -u
row=$1 domain=$2
work=$(mktemp -d /tmp/row-conform-fd-XXXXXX)
shm_before=$(ls /dev/shm 2>/dev/null | sort)
cleanup() {
  comm -13 <(echo "$shm_before") <(ls /dev/shm 2>/dev/null | sort) | while read -r f; do
    case "$f" in iceoryx*|iox*|cyclonedds*|fastrtps*) rm -f "/dev/shm/$f" ;; esac
  done
  rm -rf "$work"
}
trap cleanup EXIT
cat >"$work/iut.sh" <<'IUT'
#!/bin/sh
out=$1
: >"$out.tmp"
for fd in /proc/$$/fd/*; do
  n=${fd##*/}
  [ "$n" -ge 3 ] || continue
  t=$(readlink "$fd") || continue
  case $t in /dev/*|"$0") continue ;; esac
  for p in /proc/$PPID/fd/*; do
    [ "$(readlink "$p")" = "$t" ] && echo "descriptor $n: $t" >>"$out.tmp"
  done
done
ls /proc/$PPID/fd | wc -l >"$out.kit"
mv "$out.tmp" "$out"
exec sleep 60
IUT
chmod +x "$work/iut.sh"
timeout -k 5 60 "$row" conform --role responder --peer car1 --startup-ms 500 --domain "$domain" \
  --cases responder.answers_within_window --iut "$work/iut.sh $work/shared.txt" >"$work/out.txt" 2>&1
[ -f "$work/shared.txt" ] || { cat "$work/out.txt"; echo "the IUT did not run"; exit 1; }
kit_fds=$(cat "$work/shared.txt.kit")
[ "$kit_fds" -gt 3 ] || { echo "the kit held only $kit_fds descriptors: the test would prove nothing"; exit 1; }
if [ -s "$work/shared.txt" ]; then
  echo "the IUT holds descriptors of the kit:"
  cat "$work/shared.txt"
  exit 1
fi
echo "iut_descriptors: the IUT holds none of the kit's $kit_fds descriptors"
