#!/usr/bin/env bash
# A run that goes bad stops with a message saying what, where (particle id, position,
# time) and what to try, writes the last good state as a complete time folder, exits 1,
# and no file it wrote holds a NaN (issue #7). Three ways to go bad on a coarse still tank:
# a fixed step 10x the stable one (blow-up), a tank without its right wall (water escapes
# the domain), and a minimum step above the stable one (time-step collapse); and a dam break
# in a tank lower than its run-up (the splash goes over the walls: told so, not "through");
# and a strong density diffusion that the step's own limit keeps from blowing up.
set -u
. "$(dirname "$0")/common.sh"

noNaN() { # every table and particle file of the case is finite
    ! grep -rqiE '(^|[[:space:]])-?(nan|inf)' "$1/postProcessing" && /usr/bin/python3 - "$1" <<'PY'
import glob, sys, meshio, numpy as np
bad = [f for f in glob.glob(sys.argv[1] + "/[0-9]*/particles.vtu")
       if not (np.isfinite(meshio.read(f).points).all() and
               all(np.isfinite(v).all() for v in meshio.read(f).point_data.values()))]
sys.exit(1 if bad else 0)
PY
}

attempt() { # name edit expected-fragment [tutorial [expected-hint]]
    local dir="$work/$1"
    coarseCopy "${4:-stillWater}" "$dir" 0.05
    (cd "$dir" && eval "$2" && particleGen > log.particleGen 2>&1) || { echo "FAIL $1: set-up"; fail=$((fail+1)); return; }
    (cd "$dir" && timeout 120 waveSPH > log 2> err); local rc=$?
    local msg; msg=$(cat "$dir/err")
    [ "$rc" = 1 ] && ok || bad "$1: exit code $rc (want 1)"
    [[ "$msg" == *"$3"* ]] && ok || bad "$1: message lacks '$3': $msg"
    [[ "$msg" == *"particle id"* && "$msg" == *"Last good state (t = "* && "$msg" == *"${5:-ry a smaller maxCourant}"* ]] \
        && ok || bad "$1: message lacks where and what to try: $msg"
    # The last good state: written as a complete time folder, or the start state on disk.
    local good; good=$(sed -n 's/.*Last good state (t = [^ ]* s) written to \([^ ]*\)\/.*/\1/p' "$dir/err")
    if [ -n "$good" ]; then
        [ -s "$dir/$good/particles.vtu" ] && [ -s "$dir/$good/uniform/time" ] \
            && ok || bad "$1: last good state '$good/' incomplete"
    else
        good=$(sed -n 's/.*Last good state (t = [^ ]* s) is the start state in \([^ ]*\)\/.*/\1/p' "$dir/err")
        [ -n "$good" ] && [ -s "$dir/$good/particles.vtu" ] && [ ! -e "$dir/$good/uniform" ] \
            && ok || bad "$1: no last good state named, or the start folder '$good/' was rewritten"
    fi
    noNaN "$dir" && ok || bad "$1: NaN or Inf in the files written"
}

attempt blowUp "sed -i 's/^adjustTimeStep .*/adjustTimeStep no;\ndeltaT 0.01;/' system/controlDict" "unstable at t = "
attempt escape "sed -i 's/walls   (left right bottom);/walls (left bottom);/' constant/geometryDict" "escaped the domain through a wall"
attempt overTheTop "sed -i 's/max     (5 3);/max     (3 2);/; s/^endTime .*/endTime 3;/' constant/geometryDict system/controlDict" \
    "escaped the domain over the top of the walls" damBreak "Raise the walls"
attempt collapse "sed -i 's/^maxCourant .*/maxCourant 0.2;\nminDeltaT 0.01;/' system/controlDict" "the time step collapsed"

# A strong density diffusion is an explicit diffusion of rho (coefficient delta h c0): the
# step keeps to 0.25 h / (delta c0) as well. The dam break at dx 0.04 with delta 3 blew up at
# step 10-21 (density below 0.7 rho0) when only the acoustic step held it; it runs now, the
# header naming the limit: 0.25 x 0.08 m / (3 x 10 sqrt(9.81 x 2) m/s) = 1.51e-4 s.
dir="$work/strongDiffusion"
coarseCopy damBreak "$dir" 0.04
sed -i 's/^endTime .*/endTime 0.4;/' "$dir/system/controlDict"
echo 'densityDiffusion { delta 3; }' >> "$dir/system/sphSchemes"
(cd "$dir" && particleGen > log.particleGen 2>&1 && timeout 120 waveSPH > log 2> err); rc=$?
[ "$rc" = 0 ] && [ ! -s "$dir/err" ] && grep -q '^End: ' "$dir/log" && ok || bad "delta 3: exit $rc: $(head -c 300 "$dir/err")"
limit=$(awk 'BEGIN { printf "%.3g", 0.25 * 0.08 / (3 * 10 * sqrt(9.81 * 2)) }')
grep -q "^Time .*density diffusion at most $limit s" "$dir/log" && ok || bad "delta 3: header lacks the limit $limit s: $(grep '^Time  ' "$dir/log")"
steps=$(sed -n 's/^End: \([0-9]*\) steps.*/\1/p' "$dir/log")
awk -v n="$steps" -v l="$limit" 'BEGIN { exit !(n >= 0.4 / l) }' && ok || bad "delta 3: $steps steps, fewer than 0.4 s / $limit s"
noNaN "$dir" && ok || bad "delta 3: NaN or Inf in the files written"

finish
