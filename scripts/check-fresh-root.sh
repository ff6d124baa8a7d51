#!/usr/bin/env bash
# Checks the README's two set-up commands on a fresh Debian 12 machine that has
# only git and sudo: debootstraps a minbase bookworm root (ROOT, default
# /var/tmp/whip-fresh-root), adds an unprivileged user with sudo, clones this
# repository's HEAD into it (as `git clone` would from GitHub), and runs, timed:
#   ./scripts/run-default.sh    (the main job)
#   ./scripts/test.sh           (the tests; must not rebuild the main job's objects)
# Needs root (debootstrap, chroot, mounts) and network access to the Debian
# mirror. Prints the times, the load and ctest's summary line; the full logs
# are in ROOT/home/whip/*.log. WHIP_FRESH_KEEP=1 keeps an existing ROOT (the
# packages it already has); by default the root is made anew.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

root="${1:-/var/tmp/whip-fresh-root}"
mirror="${WHIP_DEBIAN_MIRROR:-http://deb.debian.org/debian}"
[ "$(id -u)" -eq 0 ] || { echo "check-fresh-root: run as root (debootstrap and chroot)" >&2; exit 2; }
command -v debootstrap >/dev/null || { echo "check-fresh-root: install debootstrap first" >&2; exit 2; }

cleanup() {
  for m in dev/pts dev proc sys; do
    mountpoint -q "$root/$m" && umount -l "$root/$m" || true
  done
}
trap cleanup EXIT

if [ "${WHIP_FRESH_KEEP:-0}" != 1 ] || [ ! -x "$root/bin/bash" ]; then
  cleanup
  rm -rf "$root"
  echo "check-fresh-root: debootstrap bookworm (minbase + git, sudo) into $root"
  debootstrap --variant=minbase --include=git,sudo,ca-certificates bookworm "$root" "$mirror" > "$root.debootstrap.log" 2>&1
fi
cp /etc/resolv.conf "$root/etc/resolv.conf"
mount -t proc proc "$root/proc"
mount --bind /sys "$root/sys"
mount --bind /dev "$root/dev"
mount --bind /dev/pts "$root/dev/pts"

chroot "$root" id whip >/dev/null 2>&1 || chroot "$root" useradd -m -s /bin/bash whip
echo 'whip ALL=(ALL) NOPASSWD:ALL' > "$root/etc/sudoers.d/whip"
rm -rf "$root/srv/whip.git" "$root/home/whip/whip"
git clone -q --bare . "$root/srv/whip.git"
chroot "$root" chown -R whip:whip /srv/whip.git

run() {  # run NAME COMMAND: as the user, in a login shell, timed
  local name=$1 cmd=$2 start end
  start=$(date +%s)
  if chroot "$root" su - whip -c "$cmd" > "$root/home/whip/$name.log" 2>&1; then rc=0; else rc=$?; fi
  end=$(date +%s)
  echo "check-fresh-root: $name: exit $rc in $((end - start)) s (load $(cut -d' ' -f1-3 /proc/loadavg))"
  return $rc
}
run clone-and-main-job 'git clone -q /srv/whip.git whip && cd whip && ./scripts/run-default.sh'
tail -n 3 "$root/home/whip/clone-and-main-job.log"
run tests 'cd whip && ./scripts/test.sh'
grep -E "tests passed|tests failed|Building CXX object CMakeFiles/whip.dir" "$root/home/whip/tests.log" | tail -n 5
echo "check-fresh-root: main-job objects rebuilt by test.sh: $(grep -c 'Building CXX object CMakeFiles/whip\(_lib\)\?\.dir' "$root/home/whip/tests.log" || true)"
