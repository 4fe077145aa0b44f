#!/usr/bin/env bash
# A gauge the paddle's face comes within a kernel radius of (by its stroke here; in a long
# run by the volume compensation's forward drift) is named in a warning, once, and its record
# goes on; a gauge the face never comes that near is not named. Coarse verticalSeawall
# (dx 0.04: kernel radius 4 dx = 0.16 m; the face's rest x is -dx/2, its stroke's
# amplitude 37.5 mm, reached after the 2-period ramp), 4 s: gauge N at 0.17 m (0.19 m from
# the face at rest), gauge F at 0.25 m (never nearer than 0.23 m), G1 at 0.8 m.
set -u
. "$(dirname "$0")/common.sh"
export OMP_NUM_THREADS=1

dir="$work/near"
coarseCopy verticalSeawall "$dir" 0.04
sed -i 's/^endTime .*/endTime         4;/; s/^writeInterval .*/writeInterval   4;/' "$dir/system/controlDict"
sed -i 's/^\( *\)G1      0.8; .*/\1N       0.17;\n\1F       0.25;\n&/' "$dir/system/controlDict"
grep -q '^ *N       0.17;' "$dir/system/controlDict" && ok || bad "could not add the gauges"
(cd "$dir" && particleGen > log.particleGen 2>&1) || bad "particleGen"
(cd "$dir" && waveSPH > log 2> err) && ok || bad "waveSPH failed: $(tail -2 "$dir/err")"
[ "$(grep -c "Warning: function object 'gauges'" "$dir/err")" = 1 ] && ok \
    || bad "want one gauge warning, stderr: $(cat "$dir/err")"
grep -q "within the kernel radius 0.16 m of gauge 'N' (x = 0.17 m)" "$dir/err" && ok \
    || bad "the warning does not name gauge N: $(cat "$dir/err")"
table="$dir/postProcessing/gauges/0/surfaceElevation.dat"
last=$(grep -v '^#' "$table" | tail -1 | awk '{ print $1 }')
awk -v t="$last" 'BEGIN { exit !(t > 3.99) }' && ok || bad "the gauge record stops at $last s"
finish
