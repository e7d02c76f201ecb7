#!/usr/bin/env bash
# `make check-fresh`: the README's `make demo` and `make test` on a minimal Debian 12, as a new user
# would run them. Needs root and the Debian package archive (the host's mirror).
#
# A minimal root (debootstrap --variant=minbase bookworm with build-essential, cmake and git: what the
# README assumes) is built once and cached in $FRESH_CACHE (default /var/cache/autopath). Each run copies
# it to a throwaway folder, clones the committed HEAD of this repository into /root/autopath there, puts
# ../shared beside it read-only, and runs `make demo` then `make test` in a chroot with a clean
# environment (no ccache: the root has none and no host variable gets in). It prints each command's exit
# status and wall time; the full logs are in build/check-fresh/. Exit status 0 when both exit 0.
#
# The chroot's mounts live in a mount namespace of their own and its processes in a PID namespace of
# their own, so both end with the run; on exit, even when interrupted, whatever still runs in the root is
# killed and the throwaway folder removed.
set -euo pipefail

repo=$(cd "$(dirname "$0")/.." && pwd)
cache=${FRESH_CACHE:-/var/cache/autopath}
shared=${FRESH_SHARED:-$repo/../shared}
logs=$repo/build/check-fresh
suite=bookworm

if [ "$(id -u)" -ne 0 ]; then
  echo "check-fresh: needs root (debootstrap, chroot, mounts)" >&2
  exit 2
fi
if [ ! -d "$shared" ]; then
  echo "check-fresh: no shared folder at $shared (the tests read ../shared); set FRESH_SHARED" >&2
  exit 2
fi
head=$(git -C "$repo" rev-parse HEAD)
if [ -n "$(git -C "$repo" status --porcelain --untracked-files=no)" ]; then
  echo "check-fresh: note: uncommitted changes are not tested, only the committed HEAD $head"
fi

# The host's Debian archive: its URIs and suites as apt sees them (sources.list or deb822 files alike).
sources=$(apt-get indextargets --format '$(REPO_URI) $(RELEASE) $(COMPONENT)' 'Identifier: Packages' |
  awk -v s="$suite" '$2 ~ "^" s "(-updates|-security)?$"' | sort -u |
  awk '{ c[$1 " " $2] = c[$1 " " $2] " " $3 } END { for (k in c) print "deb " k c[k] }' | sort)
mirror=$(awk -v s="$suite" '$3 == s { print $2; exit }' <<<"$sources")
if [ -z "$mirror" ]; then
  echo "check-fresh: the host's apt sources name no $suite archive" >&2
  exit 2
fi

if ! command -v debootstrap >/dev/null; then
  echo "check-fresh: installing debootstrap"
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends debootstrap
fi

# Each step runs in a mount and a PID namespace of its own: its mounts and processes end with it.
# Killing the step's `unshare` (cleanup does, with SIGKILL) kills the namespace's first process
# (--kill-child), and with it every process in the namespace. `env --default-signal` undoes the SIGINT
# that bash ignores in background commands, so the step's programs see signals as usual.
step_pid=
in_namespaces() {
  env --default-signal unshare --mount --propagation private --pid --fork --kill-child "$@" &
  step_pid=$!
  local rc=0
  wait "$step_pid" || rc=$?
  step_pid=
  return "$rc"
}

# Where this run's processes may have their root (the root it builds, the throwaway copy), and what it
# removes on exit.
roots=()
scratch=()
# Kills whatever still runs with its root in one of those, then removes the scratch folders.
# --one-file-system keeps rm out of any mount, though none outlives its namespace.
cleanup() {
  trap - EXIT INT TERM
  if [ -n "$step_pid" ]; then kill -KILL "$step_pid" 2>/dev/null || true; fi
  local sig pid r
  for sig in TERM KILL; do
    for pid in $(ls /proc | grep -E '^[0-9]+$'); do
      r=$(readlink "/proc/$pid/root" 2>/dev/null) || continue
      if printf '%s\n' "${roots[@]}" | grep -qxF -- "$r"; then kill -"$sig" "$pid" 2>/dev/null || true; fi
    done
    sleep 1
  done
  wait 2>/dev/null || true
  for r in "${scratch[@]}"; do rm -rf --one-file-system "$r"; done
}
trap cleanup EXIT
trap 'exit 130' INT
trap 'exit 143' TERM

# The cached root, built once; a lock keeps two runs from building it at the same time.
mkdir -p "$cache"
exec 9>"$cache/lock"
flock 9
if [ ! -d "$cache/root" ]; then
  echo "check-fresh: building the minimal $suite root in $cache/root (once) from $mirror"
  roots+=("$cache/root.partial")
  scratch+=("$cache/root.partial")
  rm -rf --one-file-system "$cache/root.partial"
  t0=$SECONDS
  in_namespaces debootstrap --variant=minbase --include=build-essential,cmake,git \
    "$suite" "$cache/root.partial" "$mirror" >"$cache/debootstrap.log" 2>&1 ||
    { echo "check-fresh: debootstrap failed, see $cache/debootstrap.log" >&2; exit 1; }
  mv "$cache/root.partial" "$cache/root"
  echo "check-fresh: root built in $((SECONDS - t0)) s"
fi
flock -u 9

work=$(mktemp -d /var/tmp/autopath-fresh.XXXXXX)
root=$work/root
roots+=("$root")
scratch+=("$work")

echo "check-fresh: copying the root to $root"
cp -a "$cache/root" "$root"
printf '%s\n' "$sources" >"$root/etc/apt/sources.list"
cp /etc/resolv.conf "$root/etc/resolv.conf"
# The chroot shares the host's clock, so it takes the host's apt settings about dates.
eval "$(apt-config shell valid_until Acquire::Check-Valid-Until check_date Acquire::Check-Date)"
for kv in "Check-Valid-Until=${valid_until:-}" "Check-Date=${check_date:-}"; do
  if [ -n "${kv#*=}" ]; then echo "Acquire::${kv%%=*} \"${kv#*=}\";" >>"$root/etc/apt/apt.conf.d/99host-clock"; fi
done
git clone --quiet "$repo" "$root/root/autopath"
if [ "$(git -C "$root/root/autopath" rev-parse HEAD)" != "$head" ]; then
  echo "check-fresh: the clone's HEAD is not $head" >&2
  exit 1
fi
mkdir -p "$root/root/shared"
echo "check-fresh: cloned $head"

rm -rf "$logs"
mkdir -p "$logs"

# Runs in the step's namespaces: mounts, then each command in the chroot, timed.
inside() {
  set -euo pipefail
  local root=$1 shared=$2 logs=$3
  # The root a mount point of its own: `ip netns exec` (the DBW netns test) remounts / as a slave.
  mount --bind "$root" "$root"
  mount -t proc proc "$root/proc"
  mount --rbind /sys "$root/sys"
  mount --rbind /dev "$root/dev"
  mount --bind "$shared" "$root/root/shared"
  mount -o remount,bind,ro "$root/root/shared"
  local name rc t0 status=0
  for name in demo test; do
    echo "check-fresh: make $name ..."
    t0=$SECONDS
    rc=0
    chroot "$root" /usr/bin/env -i HOME=/root USER=root LOGNAME=root LANG=C.UTF-8 TERM=dumb \
      PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin \
      bash -c "cd /root/autopath && make $name" >"$logs/make-$name.log" 2>&1 || rc=$?
    # With ctest's closing line, for `make test`.
    echo "make $name: exit $rc, $((SECONDS - t0)) s $(grep -E '^[0-9]+% tests passed' "$logs/make-$name.log" | tail -n 1)" |
      tee -a "$logs/summary.txt"
    if [ "$rc" -ne 0 ]; then
      status=1
      tail -n 30 "$logs/make-$name.log" | sed 's/^/    /'
    fi
  done
  exit "$status"
}
export -f inside

rc=0
in_namespaces bash -c 'inside "$@"' inside "$root" "$shared" "$logs" || rc=$?
echo "check-fresh: $([ "$rc" -eq 0 ] && echo passed || echo FAILED) (logs in $logs)"
exit "$rc"
