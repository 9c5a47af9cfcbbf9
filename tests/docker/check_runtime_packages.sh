#!/usr/bin/env bash
# Checks, without a container engine, that the runtime stage of docker/Dockerfile can start `row`:
#  1. every package the Dockerfile installs has a candidate in this machine's Debian (apt-cache policy): the words of
#     each `apt-get install`, with `$(... setup --runtime)` read as `SETUP --runtime` prints it, and `SETUP --all` for
#     a stage that runs the set-up script itself;
#  2. the runtime stage (the last FROM) starts from this machine's own release (debian:12 here), the archive whose
#     package lists the other checks read;
#  3. every shared library `ldd ROW_BINARY` lists, and each program row starts (gnuplot for trace plot and
#     experiment, openssl for security init), belongs (dpkg -S) to a package of the runtime stage, to one of their
#     dependencies (apt-cache depends --recurse), or to the base image.
# The base image: debian:12 is built by debuerreotype, whose debuerreotype-init runs debootstrap --variant=minbase:
# the archive's packages that are Essential: yes or Priority: required, with their dependencies. This script takes
# those packages from this machine's apt lists (apt-cache dumpavail) and closes them the same way. Both closures count
# every alternative of a dependency, so they can only be larger than what apt installs. Libraries that only a
# dlopen() loads (Cyclone DDS's security plugins, in libddsc0debian) are not in ldd's list. The binary checked is
# the one built here (build/bin/row); the image builds its own with the default options, both vendors on, as here.
# Usage: check_runtime_packages.sh ROW_BINARY DOCKERFILE SETUP. Exit 0 when every check passes, else 1 with one line
# per failure on stderr.
set -uo pipefail

row=${1:?usage: check_runtime_packages.sh ROW_BINARY DOCKERFILE SETUP}
dockerfile=${2:?usage: check_runtime_packages.sh ROW_BINARY DOCKERFILE SETUP}
setup=${3:?usage: check_runtime_packages.sh ROW_BINARY DOCKERFILE SETUP}
failures=0
fail() { echo "check_runtime_packages: $*" >&2; failures=$((failures + 1)); }
closure_options=(--recurse --no-recommends --no-suggests --no-conflicts --no-breaks --no-replaces --no-enhances)

runtime_list=$("$setup" --runtime) || { fail "$setup --runtime failed"; exit 1; }
all_list=$("$setup" --all) || { fail "$setup --all failed"; exit 1; }

# --- the Dockerfile: per stage, its base image and the packages it installs -------------------------------------
stage_from=()      # stage index -> image
stage_packages=()  # stage index -> space-separated packages
setup_run='(^|[[:space:]])[^[:space:]]*scripts/setup[[:space:]]*($|&&|;)'
# One instruction a line: continuation lines joined, comments dropped.
instructions=$(sed -e '/^[[:space:]]*#/d' "$dockerfile" | sed -e ':a' -e '/\\$/{N;s/\\\n/ /;ba' -e '}')
while read -r keyword rest; do
  case "${keyword^^}" in
    FROM)
      read -r image _ <<<"$rest"
      stage_from+=("$image")
      stage_packages+=("")
      ;;
    RUN)
      [ ${#stage_from[@]} -gt 0 ] || { fail "$dockerfile: RUN before FROM"; continue; }
      last=$((${#stage_from[@]} - 1))
      command=$(sed -E "s|\\\$\\([^)]*setup --runtime\\)|$runtime_list|g" <<<"$rest")
      # The set-up script run with no argument installs every package it lists.
      if [[ "$command " =~ $setup_run ]]; then
        stage_packages[last]+=" $all_list"
      fi
      # Each `apt-get install`: its words up to the end of that command, options left out.
      while [[ $command == *"apt-get install"* ]]; do
        command=${command#*apt-get install}
        words=${command%%[&;|]*}
        for w in $words; do
          case "$w" in
            -*) ;;
            *[\$\`\(\)]*) fail "$dockerfile: cannot read the package list at '$w'" ;;
            *) stage_packages[last]+=" $w" ;;
          esac
        done
      done
      ;;
  esac
done <<<"$instructions"
[ ${#stage_from[@]} -gt 0 ] || { fail "$dockerfile: no FROM"; exit 1; }
runtime_stage=$((${#stage_from[@]} - 1))
read -r -a runtime_packages <<<"${stage_packages[runtime_stage]}"
read -r -a installed_anywhere <<<"${stage_packages[*]}"
[ ${#runtime_packages[@]} -gt 0 ] || fail "$dockerfile: the runtime stage installs no package"

# --- 1. every package has a candidate in this Debian ---------------------------------------------------------------
candidates() {  # the packages among "$@" that apt-cache policy knows a candidate for, one a line
  apt-cache policy "$@" 2>/dev/null | awk '/^[^ ].*:$/ {p = substr($0, 1, length($0) - 1)}
                                           /^  Candidate:/ && $2 != "(none)" {print p}'
}
wanted=$(printf '%s\n' "${installed_anywhere[@]}" | sort -u)
known=$(candidates libc6 $wanted)
grep -qxF libc6 <<<"$known" ||
  { fail "apt-cache knows no candidate for libc6: this machine's apt lists are empty (apt-get update)"; exit 1; }
for p in $wanted; do
  grep -qxF "$p" <<<"$known" ||
    fail "$dockerfile installs '$p', which this Debian does not have (apt-cache policy: no candidate)"
done

# --- 2. the runtime stage's base image is this machine's release ---------------------------------------------------
. /etc/os-release
[ "${stage_from[runtime_stage]}" = "$ID:$VERSION_ID" ] ||
  fail "$dockerfile: the runtime stage is FROM ${stage_from[runtime_stage]}," \
       "the package lists here are $ID:$VERSION_ID's"

# --- 3. every library and program of row comes with the runtime stage ----------------------------------------------
closure() {  # the packages "$@" and their dependencies, one a line (virtual packages left out)
  [ $# -gt 0 ] || return 0
  apt-cache depends "${closure_options[@]}" "$@" 2>/dev/null | grep -v '^[[:space:]<]' | sort -u
}
runtime_known=$(printf '%s\n' "${runtime_packages[@]}" | grep -xF -f <(echo "$known"))
provided=$(closure $runtime_known)
base=""  # read when a file's package is not in $provided (it takes a second or two)
base_image() {
  closure $(apt-cache dumpavail |
              awk '/^Package:/ {p = $2} /^(Essential: yes|Priority: required)$/ {print p}' | sort -u)
}

# The files to own: each library ldd resolves (or the program), with its realpath and the /lib <-> /usr/lib twin of
# both (merged /usr: dpkg knows a file under one of the two names only).
twins() {
  local p
  for p in "$1" "$(realpath -m "$1")"; do
    echo "$p"
    case "$p" in
      /usr/lib/*|/usr/lib64/*|/usr/bin/*|/usr/sbin/*) echo "${p#/usr}" ;;
      /lib/*|/lib64/*|/bin/*|/sbin/*) echo "/usr$p" ;;
    esac
  done
}
ldd_out=$(ldd "$row" 2>&1) || { fail "ldd $row failed: $ldd_out"; exit 1; }
files=()
while read -r line; do
  case "$line" in
    *"not found"*) fail "ldd $row: ${line%% *} not found here" ;;
    *" => /"*) f=${line#* => }; files+=("${f%% (*}") ;;
    /*) files+=("${line%% (*}") ;;  # the dynamic loader
  esac
done <<<"$ldd_out"
for program in gnuplot openssl; do
  path=$(command -v "$program") || { fail "$program (row starts it) is not installed here to check"; continue; }
  files+=("$path")
done
all_twins=()
for f in "${files[@]}"; do mapfile -t -O ${#all_twins[@]} all_twins < <(twins "$f"); done
declare -A owner  # file -> "pkg:arch, pkg:arch"
while IFS= read -r line; do
  case "$line" in diversion*) continue ;; esac
  owner["/${line#*: /}"]=${line%%: /*}
done < <(dpkg -S "${all_twins[@]}" 2>/dev/null)
for f in "${files[@]}"; do
  pkgs=""
  for t in $(twins "$f"); do
    [ -n "${owner[$t]:-}" ] && { pkgs=${owner[$t]}; break; }
  done
  [ -n "$pkgs" ] || { fail "no package owns $f (dpkg -S)"; continue; }
  ok=0
  names=""
  for p in ${pkgs//,/ }; do
    p=${p%%:*}  # without its architecture
    names+="${names:+, }$p"
    grep -qxF "$p" <<<"$provided" && { ok=1; break; }
    [ -n "$base" ] || base=$(base_image)
    grep -qxF "$p" <<<"$base" && { ok=1; break; }
  done
  [ $ok -eq 1 ] || fail "$f is in package $names, which neither the runtime stage" \
                        "(${runtime_packages[*]}) nor ${stage_from[runtime_stage]} brings"
done

[ $failures -eq 0 ] || exit 1
echo "check_runtime_packages: ok: ${#runtime_packages[@]} runtime packages bring the ${#files[@]} libraries and" \
     "programs of $(basename "$row")"
