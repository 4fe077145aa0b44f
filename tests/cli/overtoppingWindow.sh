#!/usr/bin/env bash
# A seawall run shortened by hand so that its averaging window (averageFrom) lies past its
# end: the solver warns at the start, naming the file, line and keyword, and its summary,
# its table and countOvertopping's say there is no mean discharge, with no NaN anywhere;
# with the window inside the run, the mean comes out as a number.
set -u
. "$(dirname "$0")/common.sh"
coarseCopy verticalSeawall "$work/short" 0.05
cd "$work/short" || exit 1
sed -i 's/^endTime .*/endTime         1;/' system/controlDict
line=$(grep -n "averageFrom" system/controlDict | head -1 | cut -d: -f1)
particleGen > log.particleGen 2>&1 || bad "particleGen failed: $(tail -2 log.particleGen)"
OMP_NUM_THREADS=1 waveSPH -quiet > log.waveSPH 2> err.waveSPH || bad "waveSPH failed: $(tail -2 err.waveSPH)"
grep -q "^Warning: system/controlDict:$line: keyword 'averageFrom' 10 s is not before endTime 1 s" err.waveSPH &&
    ok || bad "no warning naming controlDict:$line and averageFrom: $(cat err.waveSPH)"
grep -q "^Overtopping 'overtopping': no mean discharge q over 10-1 s: the record holds no" log.waveSPH &&
    ok || bad "the summary does not say the window is empty: $(grep Overtopping log.waveSPH)"
grep -rqiE '(^|[^a-z])nan' log.waveSPH postProcessing && bad "a NaN in the log or the tables" || ok
countOvertopping > log.countOvertopping 2>&1 || bad "countOvertopping failed: $(tail -2 log.countOvertopping)"
grep -q "^# no mean discharge q" log.countOvertopping && ok || bad "countOvertopping: $(tail -1 log.countOvertopping)"
grep -qiE '(^|[^a-z])nan' log.countOvertopping && bad "a NaN in countOvertopping's output" || ok
# The window inside the run: a number, no warning.
sed -i 's/averageFrom .*/averageFrom     0.5;/' system/controlDict
rm -rf postProcessing [1-9]* 0.[0-9]*
OMP_NUM_THREADS=1 waveSPH -quiet > log.waveSPH 2> err.waveSPH || bad "waveSPH (window inside) failed"
grep -q "Warning" err.waveSPH && bad "a warning with the window inside the run: $(cat err.waveSPH)" || ok
grep -qE "^Overtopping 'overtopping': mean discharge q over 0.5-1 s: [0-9.e+-]+ m3/\(m s\)" log.waveSPH &&
    ok || bad "no mean discharge over 0.5-1 s: $(grep Overtopping log.waveSPH)"
finish
