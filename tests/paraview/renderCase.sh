#!/usr/bin/env bash
# ParaView on a short coarse case (issue #10): the tutorials' view opens the output, shows
# the right particle counts, arrays, time steps, outlines and gauges, and renders the last
# step to a PNG (in the test's work folder, not the repository). Skips, saying why, where
# ParaView cannot be had (etc/install-deps installs it).
set -u
bin=$(cd "$1" && pwd); top=$(cd "$2" && pwd); out="$3"
export PATH="$bin:$PATH" NAMI_DIR="$top"
if ! command -v pvbatch3.11 > /dev/null && ! command -v pvbatch > /dev/null; then
    echo "SKIP: ParaView's pvbatch is not installed (apt-get install paraview xvfb)"; exit 0
fi
if ! /usr/bin/python3 -c "import paraview.simple" 2> /dev/null && ! "$top/etc/paraview/install-python" > /dev/null; then
    echo "SKIP: ParaView's Python modules cannot be had (Debian python3-paraview)"; exit 0
fi
rm -rf "$out"; mkdir -p "$out"
case="$out/verticalSeawall"
cp -r "$top/tutorials/verticalSeawall" "$case"
sed -i 's/^dx .*/dx          0.05;/' "$case/constant/geometryDict"
sed -i 's/^endTime .*/endTime         1.5;/' "$case/system/controlDict"
(cd "$case" && particleGen > log.particleGen 2>&1 && waveSPH -quiet > log.waveSPH 2>&1) || { echo "FAIL: the case did not run"; exit 1; }
last=$(ls "$case" | grep -E '^[0-9.]+$' | sort -g | tail -1)
steps=$(ls "$case" | grep -E '^[0-9.]+$' | wc -l)
points=$(grep -o 'NumberOfPoints="[0-9]*"' "$case/$last/particles.vtu" | head -1 | tr -dc 0-9)
fluid=$(sed -n 's/.*Ledger: [0-9]* fluid particles at the start = \([0-9]*\) in the domain.*/\1/p' "$case/log.waveSPH")
gauges=$(grep -c '^# gauge ' "$case/postProcessing/gauges/0/surfaceElevation.dat")
echo "case: $steps time steps, last $last: $points particles ($fluid water), $gauges gauges"
"$top/etc/paraview/pvbatch" "$top/tests/paraview/checkCase.py" "$case" "$out/lastStep.png" \
    "$points" "$fluid" "$steps" "$gauges" 2>&1 | grep -E "passed|FAIL|Error|Traceback|line [0-9]"
exit "${PIPESTATUS[0]}"
