#!/usr/bin/env bash
# Progress and logs (issue #10): the solver's header names version, case, threads,
# particle counts and the scheme with all its settings; its progress lines give time,
# percent, steps/s, particle-steps/s, elapsed and remaining time, vmax and dt; -quiet drops
# them, -verbose adds the energy budget. Long utilities show progress on stderr only when
# it is a terminal (run under a pseudo-terminal here), never on stdout or in a pipe.
set -u
. "$(dirname "$0")/common.sh"
case="$work/case"
coarseCopy stillWater "$case" 0.05
sed -i 's/^endTime .*/endTime         1;/; s/^writeInterval .*/writeInterval   0.1;/' "$case/system/controlDict"
cd "$case" && particleGen > log.particleGen 2>&1 || { echo "FAIL particleGen"; exit 1; }

waveSPH > log.normal 2>&1 || bad "waveSPH failed"
for field in "NamiSPH " "Case      : " "Date      : " "Threads   : " "Particles : " "fluid" \
             "kernel wendlandC2" "momentum energyConserving" "integrator symplecticEuler" \
             "artificialViscosity alpha" "densityDiffusion delta" "maxCourant" "writeInterval"; do
    head -12 log.normal | grep -q -- "$field" && ok || bad "header lacks '$field'"
done
# The pair loops' lanes never wider than the CPU's registers (eight doubles on a CPU without
# AVX-512 ran one lane at a time: 4.3x slower; bench/README, sixteenth round).
lanes=$(sed -n 's/^Threads   : [0-9]*, pair loops \([0-9]*\) doubles a block (.*)$/\1/p' log.normal)
widest=4; grep -qw avx512f /proc/cpuinfo && widest=8
grep -qw avx /proc/cpuinfo || widest=2
[ -n "$lanes" ] && [ "$lanes" -ge 2 ] && [ "$lanes" -le "$widest" ] && ok \
    || bad "pair loops' lanes '$lanes' (want 2 to $widest on this CPU): $(grep '^Threads' log.normal)"
line=$(grep -m1 '^Time = ' log.normal)
for field in " / 1 s (" "%)" "step " "dt " "vmax " "steps/s" "particle-steps/s" "elapsed 00:" "left 00:"; do
    [[ "$line" == *"$field"* ]] && ok || bad "progress line lacks '$field': $line"
done
[ "$(grep -c '^Time = ' log.normal)" -ge 10 ] && ok || bad "fewer than 10 progress lines"
waveSPH -quiet > log.quiet 2>&1 || bad "waveSPH -quiet failed"
! grep -q '^Time = \|^Case ' log.quiet && grep -q '^End: ' log.quiet && ok || bad "-quiet still prints progress or lacks the summary"
waveSPH -verbose > log.verbose 2>&1 || bad "waveSPH -verbose failed"
grep -q '^    energy: kinetic' log.verbose && ok || bad "-verbose lacks the energy lines"
# Two slips the solver tells of on stderr (and runs on): dx changed in the geometry without
# particleGen run again (it would go on at the old spacing without a word), and a restart
# whose endTime is not after the newest time folder (it ran no step and said nothing).
cp constant/geometryDict geometryDict.kept
sed -i 's/^dx .*/dx          0.02;/' constant/geometryDict
waveSPH -quiet > log.dx 2> err.dx && ok || bad "waveSPH with another dx in the geometry failed"
grep -q "^Warning: constant/geometryDict:15: keyword 'dx' is 0.02 m, but the particles of ./0/particles.vtu are 0.05 m apart (from their mass): the run goes on at 0.05 m; run particleGen again for 0.02 m$" err.dx &&
    [ "$(grep -c . err.dx)" = 1 ] && ok || bad "no warning of the geometry's other dx: $(cat err.dx)"
cp geometryDict.kept constant/geometryDict
sed -i 's/^startFrom .*/startFrom latestTime;/; s/^endTime .*/endTime         0.5;/' system/controlDict
waveSPH -quiet > log.done 2> err.done && ok || bad "waveSPH past its endTime failed"
grep -q "^Warning: system/controlDict:17: keyword 'endTime' 0.5 s is not after the time the run starts from, 1 s (./1, startFrom latestTime): nothing to run; raise endTime to go on$" err.done &&
    grep -q '^End: 0 steps' log.done && ok || bad "no word of nothing to run: $(cat err.done; grep '^End' log.done)"
sed -i 's/^startFrom .*/startFrom       startTime;/' system/controlDict
# A shorter run from the start over an earlier one's folders: those it does not reach stay.
waveSPH -quiet > log.short 2> err.short && ok || bad "the shorter run failed"
grep -q "^Warning: time folders of an earlier run lie after endTime 0.5 s (up to 1/): this run does not reach them" err.short &&
    [ "$(grep -c . err.short)" = 1 ] && ok || bad "no word of the earlier run's folders: $(cat err.short)"
sed -i 's/^endTime .*/endTime         1;/' system/controlDict
waveSPH -quiet > log.again 2> err.again && [ ! -s err.again ] && ok || bad "a rerun over the same times warns: $(cat err.again)"

for app in sampleGauges countOvertopping; do
    args=""; [ $app = countOvertopping ] && args="-line 0.9"
    $app $args > table.$app 2> err.$app || bad "$app failed: $(cat err.$app)"
    [ ! -s err.$app ] && ok || bad "$app wrote to stderr in a pipe: $(cat err.$app)"
    /usr/bin/python3 -c 'import pty, sys; pty.spawn(sys.argv[1:])' bash -c "$app $args > tty.$app" > pty.$app 2>&1
    grep -q "$app: 11/11 time folders (100 %)" pty.$app && ok || bad "$app shows no progress on a terminal: $(cat pty.$app)"
    cmp -s table.$app tty.$app && ok || bad "$app's table differs on a terminal (progress on stdout?)"
done
# "-" names stdin, as for other Unix filters: the same table as with no file named.
sampleGauges > gauges.tsv 2> /dev/null
waveStats < gauges.tsv > stats.none && waveStats - < gauges.tsv > stats.dash && cmp -s stats.none stats.dash &&
    [ "$(grep -vc '^#' stats.dash)" -ge 1 ] && ok || bad "waveStats - does not read stdin: $(head -3 stats.dash)"
# A window that holds no stretch of the record: one line naming the options, exit 1, no table.
waveStats -from 5 -to 2 gauges.tsv > stats.bad 2> err.bad && bad "waveStats -from 5 -to 2 succeeded" || ok
grep -q "waveStats: -to 2 s is not after -from 5 s" err.bad && [ ! -s stats.bad ] && ok ||
    bad "waveStats -from 5 -to 2: $(cat err.bad stats.bad | head -3)"
waveStats -from 1000 gauges.tsv > stats.bad 2> err.bad && bad "waveStats -from 1000 succeeded" || ok
grep -q "waveStats: gauges.tsv holds fewer than two samples in t >= 1000 s (its times run 0 s to" err.bad &&
    [ ! -s stats.bad ] && ok || bad "waveStats -from 1000: $(cat err.bad stats.bad | head -3)"
g=$(sed -n 's/^# gauge \([^ ]*\) .*/\1/p' gauges.tsv | head -2 | tr '\n' ' ')
reflectionAnalysis -pair $g -depth 0.5 < gauges.tsv > refl.none 2>&1; reflectionAnalysis - -pair $g -depth 0.5 < gauges.tsv > refl.dash 2>&1
cmp -s refl.none refl.dash && ok || bad "reflectionAnalysis - differs from stdin: $(head -3 refl.dash)"
# Its header names the window only where one was given (it ended in a stray " s" without).
awk 'BEGIN { print "# gauge A x 0"; print "# gauge B x 0.3"; print "# time\tA\tB"
             for (i = 0; i <= 2000; ++i) { t = 0.01 * i; printf "%g\t%g\t%g\n", t, 0.05 * sin(2 * 3.14159265 * (t / 1.5)), 0.05 * sin(2 * 3.14159265 * (t / 1.5 - 0.1)) } }' > twoGauges.tsv
reflectionAnalysis -pair A B -depth 0.5 twoGauges.tsv > refl.head 2>&1
head -1 refl.head | grep -q "spacing 0.3 m, depth 0.5 m$" && ok || bad "reflectionAnalysis's header with no window: $(head -2 refl.head)"
reflectionAnalysis -pair A B -depth 0.5 -from 2 twoGauges.tsv > refl.head 2>&1
head -1 refl.head | grep -q "depth 0.5 m, t >= 2 s$" && ok || bad "reflectionAnalysis's header with -from: $(head -2 refl.head)"
# A number out of its range (nan or inf anywhere; a depth, length, frequency, taper or
# target that must be positive): one line naming the option and its value, exit 1, no table.
refuses() { # refuses MESSAGE COMMAND...
    local want="$1"; shift
    "$@" > out.range 2> err.range && bad "$* succeeded" || ok
    grep -qF -- "$want" err.range && [ "$(wc -l < err.range)" = 1 ] && [ ! -s out.range ] && ok ||
        bad "$*: $(cat err.range out.range | head -3)"
}
refuses "countOvertopping: -line nan is not a finite number (see countOvertopping -help)" countOvertopping -line nan
refuses "waveStats: -from inf is not a finite number" waveStats -from inf gauges.tsv
refuses "reflectionAnalysis: -depth -0.5 must be > 0" reflectionAnalysis -pair $g -depth -0.5 gauges.tsv
refuses "reflectionAnalysis: -fLow -1 must be >= 0" reflectionAnalysis -pair $g -depth 0.5 -fLow -1 gauges.tsv
refuses "oscillation: -length -1 must be > 0" oscillation -file gauges.tsv -length -1 -depth 0.5
refuses "oscillation: -mode 0 must be > 0" oscillation -file gauges.tsv -mode 0 -length 1 -depth 0.5
refuses "oscillation: linear theory's period needs both -length and -depth" oscillation -file gauges.tsv -length 1
refuses "fitWavemaker: -fLow 0 must be > 0" fitWavemaker -target gauges.tsv -fLow 0
refuses "fitWavemaker: -taper -2 must be >= 0" fitWavemaker -target gauges.tsv -taper -2
refuses "fitWavemaker: -rmsTarget 0 must be > 0" fitWavemaker -target gauges.tsv -rmsTarget 0
# A table holding a non-finite value, or times out of order: its file and line, exit 1.
printf '# time\tA\n0\t0.1\n0.1\tnan\n0.2\t-0.1\n' > nan.tsv
refuses "nan.tsv:3: 'nan' is not a finite number" waveStats nan.tsv
printf '# time\tA\n0\t0.1\n0.2\t0.3\n0.1\t-0.1\n0.3\t0.1\n0.4\t0\n' > unordered.tsv
refuses "unordered.tsv:4: times must increase (0.1 after 0.2)" waveStats unordered.tsv
refuses "unordered.tsv:4: times must increase (0.1 after 0.2)" oscillation -file unordered.tsv
printf '# time\tA\n0\t0.1\n0.1\t-0.2\n0.2\t0.2\n0.3\t0.1\n0.4\t-0.2\n' > oneCrossing.tsv
refuses "oneCrossing.tsv: column 1 crosses its mean upwards 1 time(s) in the window: no period to measure (needs 2)" oscillation -file oneCrossing.tsv
# Every application answers -help (and -version) with exit 0, even those with required
# options (they used to refuse -help for the missing option).
for app in waveSPH particleGen sampleGauges countOvertopping waveStats damBreakErrors oscillation \
           fitWavemaker reflectionAnalysis dictCheck plotCase; do
    $app -help > help.$app 2>&1 && head -1 help.$app | grep -q "^Usage: $app" && ok || bad "$app -help: $(head -2 help.$app)"
    $app -version 2>&1 | grep -q "^$app (NamiSPH)" && ok || bad "$app -version fails"
done
finish
