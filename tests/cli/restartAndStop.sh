#!/usr/bin/env bash
# Restart and crash safety (issue #7), on a coarse dam break that also overtops a control
# line (so the overtopping counter's state and the removal of counted water are exercised):
#   1. stop at an endTime on the write schedule, restart with startFrom latestTime;
#   2. SIGINT and SIGTERM during the run: exit 130/143 after writing a complete time folder;
#   3. 'stopAt writeNow;' edited into the controlDict: exit 0 after writing;
#   4. SIGKILL at random moments, repeated, each time restarted from the latest time;
#   5. a moving wavemaker, 6. the verlet integrator, each stopped and restarted;
# each time the run then goes on to endTime, and every time folder written after the stop
# (particles.vtu and uniform/time) must be byte-identical to an uninterrupted run's, the
# function-object tables (merged across restart folders) identical row for row, and the
# particle ledger exact.
set -u
. "$(dirname "$0")/common.sh"
kills="${3:-6}"
export OMP_NUM_THREADS=2

# The case: the damBreak tutorial at dx 0.025, 0.5 s, writing every 0.05 s, with an
# overtopping line at x = 2 m and collection beyond 2.5 m.
base="$work/base"
coarseCopy damBreak "$base" 0.025
sed -i 's/^endTime .*/endTime         0.5;/; s/^writeInterval .*/writeInterval   0.05;/' "$base/system/controlDict"
sed -i '/^functions$/{n;s/^{$/{\n    overtopping { type overtopping; interval 0.01; line 2.0; collectBeyond 2.5; }/}' "$base/system/controlDict"
(cd "$base" && particleGen > log.particleGen 2>&1) || { echo "FAIL particleGen"; exit 1; }

ref="$work/reference"
cp -r "$base" "$ref"
(cd "$ref" && waveSPH > log 2>&1) || { cat "$ref/log"; echo "FAIL reference run"; exit 1; }
grep -q "overtopped" "$ref/log" || bad "reference run has no overtopping"
refLedger=$(grep '^Ledger:' "$ref/log")
case "$refLedger" in *"+ 0 removed otherwise"*) ok ;; *) bad "reference ledger: $refLedger" ;; esac

# Rows of postProcessing/<fo>/*/<file>, each folder's rows up to the next folder's start.
merged() {
    local dir="$1" fo="$2" file="$3" starts s next
    starts=$(ls "$dir/postProcessing/$fo" | sort -g)
    set -- $starts
    while [ $# -gt 0 ]; do
        s="$1"; shift; next="${1:-1e300}"
        awk -v n="$next" '!/^#/ && $1 <= n + 1e-9' "$dir/postProcessing/$fo/$s/$file"
    done
}

# Compares a run with the reference: time folders after 'from', tables, ledger.
compare() {
    local run="$1" from="$2" what="$3" t n=0 diffs=0
    for t in $(ls "$ref" | grep -E '^[0-9.]+$' | sort -g); do
        awk -v a="$t" -v b="$from" 'BEGIN{exit !(a > b + 1e-9)}' || continue
        n=$((n+1))
        cmp -s "$ref/$t/particles.vtu" "$run/$t/particles.vtu" || { diffs=$((diffs+1)); echo "  $what: $t/particles.vtu differs"; }
        cmp -s "$ref/$t/uniform/time" "$run/$t/uniform/time" || { diffs=$((diffs+1)); echo "  $what: $t/uniform/time differs"; }
        cmp -s "$ref/$t/uniform/neighbourOrigin" "$run/$t/uniform/neighbourOrigin" || { diffs=$((diffs+1)); echo "  $what: $t/uniform/neighbourOrigin differs"; }
    done
    [ "$n" -gt 0 ] && [ "$diffs" -eq 0 ] && ok || bad "$what: $diffs of $n time folders after t = $from differ from the uninterrupted run"
    local fo file
    for fo in overtopping front energy; do
        file=$(ls "$ref/postProcessing/$fo/0")
        if cmp -s <(merged "$ref" "$fo" "$file") <(merged "$run" "$fo" "$file"); then ok
        else bad "$what: postProcessing/$fo/*/$file rows differ from the uninterrupted run"; fi
    done
    [ "$(grep '^Ledger:' "$run/log" | tail -1)" = "$refLedger" ] && ok || bad "$what: ledger '$(grep '^Ledger:' "$run/log" | tail -1)'"
}

restartToEnd() { # run dir: restart from the latest time until the run reaches endTime
    sed -i 's/^startFrom .*/startFrom       latestTime;/; s/^stopAt .*//' "$1/system/controlDict"
    (cd "$1" && waveSPH >> log 2>&1)
}

complete() { # a time folder at the stop: both files there, the particle file readable
    [ -s "$1/particles.vtu" ] && [ -s "$1/uniform/time" ] && grep -q "^index" "$1/uniform/time"
}

# 1. Stop at an endTime on the schedule, restart.
run="$work/endTime"; cp -r "$base" "$run"
sed -i 's/^endTime .*/endTime         0.25;/' "$run/system/controlDict"
(cd "$run" && waveSPH > log 2>&1) || bad "first half"
sed -i 's/^endTime .*/endTime         0.5;/' "$run/system/controlDict"
restartToEnd "$run" || bad "restart from 0.25"
compare "$run" 0.25 "restart at endTime 0.25"

# 1b. A damaged uniform/neighbourOrigin (where the restart rebuilds its neighbour list from)
#     stops the restart with the file's name; the folder is left as it was.
run="$work/badOrigin"; cp -r "$base" "$run"
sed -i 's/^endTime .*/endTime         0.1;/' "$run/system/controlDict"
(cd "$run" && waveSPH > log 2>&1) || bad "badOrigin: first run"
origin="$run/0.1/uniform/neighbourOrigin"
[ -s "$origin" ] && ok || bad "badOrigin: no 0.1/uniform/neighbourOrigin written"
truncate -s -7 "$origin"; before=$(md5sum "$run/0.1/particles.vtu" "$origin")
sed -i 's/^endTime .*/endTime         0.2;/; s/^startFrom .*/startFrom       latestTime;/' "$run/system/controlDict"
(cd "$run" && waveSPH > log.bad 2> err.bad); rc=$?
[ "$rc" != 0 ] && grep -q "0.1/uniform/neighbourOrigin: .*damaged" "$run/err.bad" && ok \
    || bad "badOrigin: exit $rc, stderr: $(cat "$run/err.bad")"
[ "$(md5sum "$run/0.1/particles.vtu" "$origin")" = "$before" ] && [ ! -d "$run/0.2" ] && ok \
    || bad "badOrigin: the failed restart changed the case"

# Waits until the run's progress lines have passed t = 0.1 s of its 0.5 (a fixed sleep of
# 0.8 s lost the race once the whole run took 0.75 s on an idle machine).
pastFirstTenth() { # log pid
    local k
    for k in $(seq 1 600); do
        grep -qE '^Time = 0\.[1-4]' "$1" 2>/dev/null && return 0
        kill -0 "$2" 2>/dev/null || return 1
        sleep 0.05
    done
    return 1
}

# 2. Signals: stop mid-run, complete folder, exit code; then restart.
for sig in INT TERM; do
    run="$work/sig$sig"; cp -r "$base" "$run"
    (cd "$run" && exec waveSPH > log 2>&1) & pid=$!
    pastFirstTenth "$run/log" $pid; kill -$sig $pid; wait $pid; rc=$?
    want=$([ $sig = INT ] && echo 130 || echo 143)
    [ "$rc" = "$want" ] && ok || bad "SIG$sig: exit code $rc, want $want"
    last=$(ls "$run" | grep -E '^[0-9.]+$' | sort -g | tail -1)
    grep -q "Signal" "$run/log" && complete "$run/$last" && ok || bad "SIG$sig: no complete time folder written at the stop ($last)"
    restartToEnd "$run" || bad "SIG$sig: restart"
    compare "$run" "$last" "SIG$sig at t = $last"
done

# 3. stopAt writeNow edited in.
run="$work/writeNow"; cp -r "$base" "$run"
(cd "$run" && exec waveSPH > log 2>&1) & pid=$!
pastFirstTenth "$run/log" $pid; sed -i 's/^stopAt .*/stopAt          writeNow;/' "$run/system/controlDict"
grep -q '^stopAt' "$run/system/controlDict" || sed -i 's/^endTime /stopAt          writeNow;\nendTime /' "$run/system/controlDict"
wait $pid; rc=$?
last=$(ls "$run" | grep -E '^[0-9.]+$' | sort -g | tail -1)
[ "$rc" = 0 ] && grep -q "Stopped at t = .* (stopAt writeNow)" "$run/log" && complete "$run/$last" && ok \
    || bad "writeNow: exit $rc, log: $(tail -2 "$run/log")"
awk -v a="$last" 'BEGIN{exit !(a < 0.5)}' && ok || bad "writeNow: the run was not stopped early (last time $last)"
restartToEnd "$run" || bad "writeNow: restart"
compare "$run" "$last" "writeNow at t = $last"

# 4. SIGKILL at random moments, restart after each.
run="$work/kill"; cp -r "$base" "$run"; : > "$run/log"
killed=0; first=1
for k in $(seq 1 "$kills"); do
    [ -n "$first" ] || sed -i 's/^startFrom .*/startFrom       latestTime;/' "$run/system/controlDict"
    first=
    (cd "$run" && exec waveSPH >> log 2>&1) & pid=$!
    sleep "$(awk -v s=$RANDOM 'BEGIN{printf "%.2f", 0.15 + (s % 100) / 100 * 0.6}')"
    if kill -KILL $pid 2>/dev/null; then killed=$((killed+1)); fi
    wait $pid 2>/dev/null
done
restartToEnd "$run" || bad "restart after SIGKILL"
echo "  SIGKILL: $killed kills, restarts from $(grep -c '^Restart' "$run/log") time folders"
compare "$run" 0 "after $killed SIGKILLs"

# splitRun LABEL CASE MID END TIMES...: CASE (generated) run to END in one go, and a copy
# run to MID then restarted to END; the particle files at TIMES must be byte-identical.
splitRun() {
    local label="$1" dir="$2" mid="$3" end="$4" t; shift 4
    cp -r "$dir" "$dir.restarted"
    sed -i "s/^endTime .*/endTime         $end;/" "$dir/system/controlDict"
    (cd "$dir" && waveSPH > log 2>&1) || bad "$label: uninterrupted run"
    sed -i "s/^endTime .*/endTime         $mid;/" "$dir.restarted/system/controlDict"
    (cd "$dir.restarted" && waveSPH > log 2>&1) || bad "$label: first part"
    sed -i "s/^endTime .*/endTime         $end;/" "$dir.restarted/system/controlDict"
    restartToEnd "$dir.restarted" || bad "$label: restart"
    for t in "$@"; do
        cmp -s "$dir/$t/particles.vtu" "$dir.restarted/$t/particles.vtu" && ok \
            || bad "$label: $t/particles.vtu differs after the restart at $mid s"
    done
}

# 5. The wavemaker: a coarse verticalSeawall (moving paddle with active absorption and volume
#    compensation, gauges, overtopping; dx 0.04, the coarsest that overtops once the walls
#    hold their water; its first particle over at 9.5 s), stopped at 10 s, after water has
#    overtopped and been removed, and restarted, against its uninterrupted 11 s run: the paddle, whose absorption
#    correction and compensating drift are state (uniform/time's 'wavemaker'), must pick up
#    exactly.
wave="$work/wave"; coarseCopy verticalSeawall "$wave" 0.04
grep -q '^ *activeAbsorption yes;' "$wave/constant/waveProperties" && ok || bad "wave: the tutorial no longer uses active absorption"
grep -q '^ *volumeCompensation yes;' "$wave/constant/waveProperties" && ok || bad "wave: the tutorial no longer uses volume compensation"
(cd "$wave" && particleGen > log.particleGen 2>&1) || bad "wave: particleGen"
splitRun wave "$wave" 10 11 10.5 11
grep -q '^wavemaker' "$wave.restarted/10/uniform/time" && ok || bad "wave: no wavemaker state in 10/uniform/time"
awk '/^ *volumeCompensation/{c=1} c && $1=="volume"{v=$2+0; exit} END{exit !(v > 0)}' "$wave.restarted/10/uniform/time" \
    && ok || bad "wave: no overtopped volume in 10/uniform/time's volume compensation (the split tests nothing)"
cmp -s <(merged "$wave" gauges surfaceElevation.dat) <(merged "$wave.restarted" gauges surfaceElevation.dat) \
    && ok || bad "wave: gauge records differ after the restart"

# 6. The verlet integrator (it keeps v and rho of the step before; at each write it restarts
#    its sequence with an Euler step, as a restart must): a coarse dam break.
vt="$work/verlet"; coarseCopy damBreak "$vt" 0.05
echo "integrator verlet;" >> "$vt/system/sphSchemes"
sed -i 's/^writeInterval .*/writeInterval   0.1;/' "$vt/system/controlDict"
(cd "$vt" && particleGen > log.particleGen 2>&1) || bad "verlet: particleGen"
splitRun verlet "$vt" 0.3 0.6 0.4 0.5 0.6
grep -q "integrator verlet" "$vt/log" && ok || bad "verlet: the run did not use the verlet integrator"

finish
