#!/usr/bin/env bash
# Writing a time folder does not change the run (issue #6's memory work: the neighbour list
# and the last good state are freed while a folder is written, the list rebuilt from the
# same build positions): a coarse dam break with a fixed time step, written once at its
# end or every 0.03 s, must end in byte-identical files.
set -u
. "$(dirname "$0")/common.sh"
export OMP_NUM_THREADS=2

base="$work/base"
coarseCopy damBreak "$base" 0.04
sed -i 's/^endTime .*/endTime         0.3;/; s/^adjustTimeStep .*/adjustTimeStep  no;/' "$base/system/controlDict"
grep -q '^deltaT' "$base/system/controlDict" && sed -i 's/^deltaT .*/deltaT          3e-4;/' "$base/system/controlDict" \
    || sed -i 's/^adjustTimeStep .*/&\ndeltaT          3e-4;/' "$base/system/controlDict"
(cd "$base" && particleGen > log.particleGen 2>&1) || { echo "FAIL particleGen"; exit 1; }
for run in once often; do
    cp -r "$base" "$work/$run"
    interval=0.3; [ "$run" = often ] && interval=0.03
    sed -i "s/^writeInterval .*/writeInterval   $interval;/" "$work/$run/system/controlDict"
    (cd "$work/$run" && waveSPH > log 2>&1) || { cat "$work/$run/log"; bad "$run: run failed"; }
done
[ "$(ls -d "$work"/often/0.* | wc -l)" -ge 9 ] && ok || bad "the frequent writer wrote $(ls -d "$work"/often/0.* | wc -l) folders"
for f in particles.vtu uniform/neighbourOrigin; do
    cmp -s "$work/once/0.3/$f" "$work/often/0.3/$f" && ok || bad "0.3/$f differs between one write and ten"
done
finish
