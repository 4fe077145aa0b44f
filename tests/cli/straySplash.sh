#!/usr/bin/env bash
# removeStraySplash (system/controlDict): a fluid particle whose density has left the
# plausible band while it has little water around it (a drop in the air, a film's tip) is
# taken out, logged (id, position, density) and booked in the ledger as 'removed
# otherwise', and the run goes on; off (the default), the same particle stops the run with
# a hint naming the option; a particle with water all round it stops the run either way.
# Still tank at dx 0.05 (0.5 m of water, walls to 0.6 m): one particle of the top row is
# lifted 0.08 m into the air at 0.6 rho0 (no fluid within its kernel: it keeps that
# density), or the whole top row (20) 0.3 m, or one in the middle of the water is set to
# 0.6 rho0. More than 10 (0.1 % of the water, at least 10) removed as drops is a flow going
# unstable: the run stops; splash thrown over the walls is not: it is removed, booked and
# warned about once past the same share, and the run goes on.
set -u
. "$(dirname "$0")/common.sh"
export OMP_NUM_THREADS=1

prepare() { # name where(air|row|inside) removeStraySplash(yes|no)
    local dir="$work/$1"
    coarseCopy stillWater "$dir" 0.05
    sed -i 's/^endTime .*/endTime         0.05;/; s/^writeInterval .*/writeInterval   0.05;/' "$dir/system/controlDict"
    sed -i "s/^endTime .*/&\nremoveStraySplash $3;/" "$dir/system/controlDict"
    (cd "$dir" && particleGen > log.particleGen 2>&1) || { bad "$1: particleGen"; return 1; }
    /usr/bin/python3 - "$dir/0/particles.vtu" "$2" <<'PY' || { bad "$1: could not edit 0/"; return 1; }
import sys, meshio, numpy as np
m = meshio.read(sys.argv[1]); d = m.point_data
fluid = np.where(d["type"] == 0)[0]
z = m.points[fluid, 2]
if sys.argv[2] == "air":
    i = fluid[np.argmax(z)]
    m.points[i, 2] += 0.08
elif sys.argv[2] == "row":
    i = fluid[z > z.max() - 0.01]
    m.points[i, 2] += 0.3
else:
    x = m.points[fluid, 0]
    i = fluid[np.argmin((x - 0.5) ** 2 + (z - 0.25) ** 2)]
d["density"][i] = 600.0
d["pressure"][i] = 0.0
meshio.write(sys.argv[1], m)

PY
}

# A drop, option on: removed, logged, booked; the run ends.
prepare dropOn air yes && (cd "$work/dropOn" && timeout 120 waveSPH > log 2> err); rc=$?
[ "$rc" = 0 ] && ok || bad "dropOn: exit code $rc (want 0): $(cat "$work/dropOn/err")"
grep -q '^Removed a stray splash particle at t = .*rho/rho0 0.6' "$work/dropOn/log" && ok || bad "dropOn: no removal line"
grep -q '^Ledger: 200 fluid particles at the start = 199 in the domain + 0 overtopped + 1 removed otherwise' "$work/dropOn/log" \
    && ok || bad "dropOn: ledger: $(grep '^Ledger' "$work/dropOn/log")"
grep -q '^Stray splash: 1 fluid particles removed' "$work/dropOn/log" && ok || bad "dropOn: no summary line"

# Splash thrown over the walls (a dam break in a tank lower than its run-up, dx 0.05),
# option on: taken out as it passes beyond the walls above their top, logged, booked; the
# run ends (without the option it stops: cli.instabilityStops, overTheTop).
over="$work/overWalls"
coarseCopy damBreak "$over" 0.05
sed -i 's/max     (5 3);/max     (3 2);/' "$over/constant/geometryDict"
sed -i 's/^endTime .*/endTime 3;\nremoveStraySplash yes;/' "$over/system/controlDict"
(cd "$over" && particleGen > log.particleGen 2>&1 && timeout 300 waveSPH -quiet > log 2> err); rc=$?
[ "$rc" = 0 ] && ok || bad "overWalls: exit code $rc (want 0): $(cat "$over/err")"
n=$(grep -c '^Removed a stray splash particle at t = .*thrown over the walls' "$over/log")
[ "$n" -ge 1 ] && ok || bad "overWalls: no removal line for splash over the walls"
all=$(grep -c '^Removed a stray splash particle' "$over/log") # (and at times a drop in the air:
# one, id 239 at t = 2.86 s, where the lanes are four doubles wide, not eight)
grep -q "^Ledger: 800 fluid particles at the start = $((800 - all)) in the domain + 0 overtopped + $all removed otherwise" "$over/log" \
    && ok || bad "overWalls: ledger ($all removed): $(grep '^Ledger' "$over/log")"
# (a handful here: 5 to 11 as round-off moves the splash; warned about past 10)
w=$(grep -c '^Warning: .* thrown over the walls and removed' "$over/err")
[ "$w" = "$((n > 10 ? 1 : 0))" ] && ok || bad "overWalls: $w warnings for $n removed over the walls"
# Twice the water in the same tank: ~50 over the walls, far more than 10: warned once, the run
# goes on to its end, the ledger exact.
many="$work/overWallsMany"
cp -r "$over" "$many" && rm -rf "$many"/[0-9]* "$many"/log* "$many"/err "$many/postProcessing"
sed -i '/^fluid/,$ s/max     (1 2);/max     (2 2);/' "$many/constant/geometryDict"
(cd "$many" && particleGen > log.particleGen 2>&1 && timeout 300 waveSPH -quiet > log 2> err); rc=$?
[ "$rc" = 0 ] && ok || bad "overWallsMany: exit code $rc (want 0): $(cat "$many/err")"
n=$(grep -c '^Removed a stray splash particle at t = .*thrown over the walls' "$many/log")
[ "$n" -gt 20 ] && ok || bad "overWallsMany: only $n over the walls (the case should throw many)"
all=$(grep -c '^Removed a stray splash particle' "$many/log") # (and a few drops in the air)
grep -q "^Ledger: 1600 fluid particles at the start = $((1600 - all)) in the domain + 0 overtopped + $all removed otherwise" "$many/log" \
    && ok || bad "overWallsMany: ledger ($all removed): $(grep '^Ledger' "$many/log")"
[ "$(grep -c '^Warning: .* thrown over the walls and removed by t = .*(more than 10, 0.1 % of the water): the walls are lower' "$many/err")" = 1 ] \
    && ok || bad "overWallsMany: not one warning: $(cat "$many/err")"

# Twenty drops in the air: more than 10 stray drops, the run stops as unstable.
prepare rowOn row yes && (cd "$work/rowOn" && timeout 120 waveSPH > log 2> err); rc=$?
[ "$rc" = 1 ] && ok || bad "rowOn: exit code $rc (want 1): $(cat "$work/rowOn/err")"
grep -q 'unstable .*20 stray splash particles removed (more than 10, 0.1 % of the water; removeStraySplash)' "$work/rowOn/err" \
    && ok || bad "rowOn: message: $(cat "$work/rowOn/err")"

# The same drop, option off: the run stops, naming the option.
prepare dropOff air no && (cd "$work/dropOff" && timeout 120 waveSPH > log 2> err); rc=$?
[ "$rc" = 1 ] && ok || bad "dropOff: exit code $rc (want 1)"
grep -q 'plausible band.*removeStraySplash yes;' "$work/dropOff/err" && ok || bad "dropOff: message: $(cat "$work/dropOff/err")"

# Inside the water, option on: not a splash: the run stops.
prepare insideOn inside yes && (cd "$work/insideOn" && timeout 120 waveSPH > log 2> err); rc=$?
[ "$rc" = 1 ] && ok || bad "insideOn: exit code $rc (want 1)"
grep -q 'plausible band' "$work/insideOn/err" && ok || bad "insideOn: message: $(cat "$work/insideOn/err")"
grep -q '^Removed a stray' "$work/insideOn/log" && bad "insideOn: an interior particle was removed" || ok

finish
