#!/bin/sh
# Issue 39: `--contacts on|off` on evaluate. The medium preset at the authors'
# radii with contacts on gives MuJoCo 2.2.2's L* on the capsule N15 file
# (0.064408, tests/mujoco/test_contact_mujoco.cpp is the independent evidence;
# the number here is a regression lock), off gives the contact-free 0.120276;
# a bad value exits 2.
set -eu
whip="$1"
p=-1.447,0.368,1.562,0.121,0.833
on=$("$whip" evaluate --task planar --whip medium --node-radius 0.02 --params=$p --contacts on | grep '^L\*')
off=$("$whip" evaluate --task planar --whip medium --node-radius 0.02 --params=$p | grep '^L\*')
echo "$on" | grep -q '0.064408' || { echo "contacts on: $on"; exit 1; }
echo "$off" | grep -q '0.120276' || { echo "contacts off: $off"; exit 1; }
set +e
"$whip" evaluate --task planar --contacts maybe > /dev/null 2>&1
rc=$?
set -e
[ "$rc" = 2 ] || { echo "--contacts maybe: exit $rc, expected 2"; exit 1; }
echo ok
