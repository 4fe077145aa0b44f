#!/usr/bin/env bash
# bench/damBreak's DualSPHysics path (issue #6) against a stand-in install: GenCase,
# DualSPHysics<version>CPU and PartVTK scripts that write what the real ones write (Run.out's
# summary lines, Part files, PartVTK's ';'-separated CSV with a 'Pos.x [m]' header) for a
# fluid whose front and column height are known functions of time. Checked: the solver is
# called with the thread count, the particle count, steps and runtime are read from Run.out
# (thousands' commas and all), front.dat holds the known front and height at each part's
# time, and bench/damBreak puts a DualSPHysics row and its comparison into its tables.
# (It checks our plumbing and parsing, not DualSPHysics.)
set -u
. "$(dirname "$0")/common.sh"
check() { if eval "$1"; then ok; else bad "$2"; fi; }
dsphBin="$work/dsph/bin/linux"; mkdir -p "$dsphBin"
cat > "$dsphBin/GenCase_linux64" <<'SH'
#!/usr/bin/env bash
[ -f "$1.xml" ] || { echo "no $1.xml" >&2; exit 1; }
mkdir -p "$(dirname "$2")" && cp "$1.xml" "$2.xml" && touch "$2.bi4"
SH
cat > "$dsphBin/DualSPHysics5.4CPU_linux64" <<'SH'
#!/usr/bin/env bash
echo "$@" > args.DualSPHysics
out=$4; mkdir -p "$out/data"
tmax=$(sed -n 's/.*key="TimeMax" value="\([^"]*\)".*/\1/p' "$3.xml")
tout=$(sed -n 's/.*key="TimeOut" value="\([^"]*\)".*/\1/p' "$3.xml")
parts=$(awk -v a="$tmax" -v b="$tout" 'BEGIN { printf "%d", a / b + 0.5 }')
for k in $(seq 0 "$parts"); do touch "$out/data/Part_$(printf %04d "$k").bi4"; done
cat > "$out/Run.out" <<RUN
DualSPHysics5 v5.4.355 (stand-in)
[Simulation finished  21-12-2026 10:00:00]
Particles of simulation (initial): 7,603
DTs adjusted to DtMin............: 0
Excluded particles...............: 0
Total Runtime....................: 12.500000 sec.
Simulation Runtime...............: 12.000000 sec.
Time per second of simulation....: 15.000000 sec.
Steps per second.................: 500.000000
Steps of simulation..............: 6,000
PART files.......................: $parts
Finished execution (code=0).
RUN
SH
cat > "$dsphBin/PartVTK_linux64" <<'SH'
#!/usr/bin/env bash
# -dirin DIR -savecsv PREFIX ...: per Part_k a CSV, the fluid's front at 1 + t^2, the
# column at the back wall 2 - t high, t = k x 0.01 s.
dir=$2 prefix=$4; mkdir -p "$(dirname "$prefix")"
for f in "$dir"/Part_*.bi4; do
    k=$(basename "$f" .bi4); k=${k#Part_}
    awk -v k="$((10#$k))" 'BEGIN { t = k * 0.01; dx = 0.04
        print "Pos.x [m];Pos.y [m];Pos.z [m];Idp"
        printf "%.6f;0;%.6f;1\n", 1 + t * t, dx
        printf "%.6f;0;%.6f;2\n", dx, 2 - t
        printf "0.5;0;0.5;3\n" }' > "${prefix}_$k.csv"
done
SH
chmod +x "$dsphBin"/*
export DUALSPHYSICS_DIR="$work/dsph"
line=$("$top/bench/dualsphysicsDamBreak" "$work/run" 0.04 2 0.8 2> "$work/err")
check '[ "$(echo "$line" | cut -d" " -f1-3)" = "7603 6000 12.500000" ]' "the run's particles, steps, runtime: got '$line' ($(cat "$work/err"))"
check 'grep -q -- "-ompthreads:2" "$work/run/args.DualSPHysics"' "the solver was not given the thread count"
check 'grep -q "dp=\"0.04\"" "$work/run/DamBreak_Def.xml"' "the case's dp is not dx"
check '[ "$(grep -vc "^#" "$work/run/front.dat")" = 81 ]' "front.dat should hold the 81 parts 0-0.8 s"
check 'awk "!/^#/ { t = \$1; e = \$2 - (1 + t * t); h = \$3 - (2 - t); if (e < -1e-6 || e > 1e-6 || h < -1e-6 || h > 1e-6) bad = 1 } END { exit bad }" "$work/run/front.dat"' \
    "front.dat's front / height differ from 1 + t^2 / 2 - t: $(sed -n 2,4p "$work/run/front.dat" | tr '\n' ' ')"
check '! DUALSPHYSICS_DIR="$work/none" "$top/bench/dualsphysicsDamBreak" "$work/run2" 0.04 1 0.8 2> "$work/err2" && grep -q "lacks GenCase_linux64" "$work/err2"' \
    "a missing install must stop with a message naming what is missing"
# The whole benchmark at its smallest, ours beside the stand-in.
"$top/bench/damBreak" -dx 0.04 -threads 1 -hdx 2 -peers dualsphysics -work "$work/bench" > "$work/table" 2> "$work/benchErr"
check 'grep -q "^| DualSPHysics | 0.04 | 1 | 7603 | 6000 | 12.50 |" "$work/table"' "no DualSPHysics row in bench/damBreak's table: $(grep DualSPHysics "$work/table"; tail -3 "$work/benchErr")"
check 'grep -q "^| DualSPHysics dx 0.04, 1 threads |" "$work/table"' "no comparison row for the DualSPHysics run"
unset DUALSPHYSICS_DIR
"$top/bench/damBreak" -dx 0.04 -threads 1 -hdx 2 -peers dualsphysics -work "$work/bench2" > "$work/table2" 2> "$work/benchErr2"
check 'grep -q "set DUALSPHYSICS_DIR" "$work/benchErr2" && ! grep -q "^| DualSPHysics |" "$work/table2"' "without an install it must be skipped with a note"
finish
