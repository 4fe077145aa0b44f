#!/usr/bin/env bash
# plotCase (issue #10) on a short coarse verticalSeawall run: the four plots are written
# and listed on stdout, they are not blank, a measured record is accepted, and bad input
# gets one message and exit 1.
set -u
. "$(dirname "$0")/common.sh"
case="$work/case"
coarseCopy verticalSeawall "$case" 0.05
sed -i 's/^endTime .*/endTime         12;/' "$case/system/controlDict"
(cd "$case" && particleGen > log.particleGen 2>&1 && waveSPH -quiet > log.waveSPH 2>&1) || { echo "FAIL run"; exit 1; }

out=$(plotCase -case "$case" -from 4 -to 12 -measured "$case/postProcessing/gauges/0/surfaceElevation.dat" 2> "$work/err"); rc=$?
[ "$rc" = 0 ] && ok || bad "plotCase exit $rc: $(cat "$work/err")"
for plot in gauges waveHeight overtopping energy; do
    f="$case/plots/$plot.png"
    if grep -qx "$f" <<< "$out" && [ -s "$f" ] && /usr/bin/python3 -c "
import sys, matplotlib.image as m, numpy as np
a = m.imread(sys.argv[1]); sys.exit(0 if len(np.unique(a.reshape(-1, a.shape[-1]), axis=0)) > 10 else 1)" "$f"
    then ok; else bad "$plot.png not listed, missing or blank"; fi
done
[ ! -s "$work/err" ] && ok || bad "stderr not empty: $(cat "$work/err")"

expect() { # message fragment, then the command
    local frag="$1"; shift
    local err; err=$("$@" 2>&1 >/dev/null); local rc=$?
    [ "$rc" = 1 ] && [[ "$err" == *"$frag"* ]] && [ "$(grep -c . <<< "$err")" = 1 ] && ok \
        || bad "'$*': exit $rc, '$err' (want exit 1 and '$frag')"
}
expect "case folder 'nowhere' not found" plotCase -case nowhere
# argparse's own errors (usage and exit 2) in the tools' form: one line, exit 1.
expect "plotCase: argument -from: invalid finite value: 'nan' (see plotCase -help)" plotCase -case "$case" -from nan
expect "plotCase: unrecognized arguments: -bogus (see plotCase -help)" plotCase -case "$case" -bogus
expect "-from 5 is not before -to 2" plotCase -case "$case" -from 5 -to 2
printf '# time G1\n0 0.1\n0.1 abc\n' > "$work/broken.dat"
expect "broken.dat:3: not a row of numbers" plotCase -case "$case" -measured "$work/broken.dat"
finish
