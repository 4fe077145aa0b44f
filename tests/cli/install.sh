#!/usr/bin/env bash
# 'cmake --install build --prefix P' gives a working installation (issue #10): P/etc/bashrc
# sets NAMI_DIR and PATH in a clean shell, the executables find their library, and a
# tutorial copied out of P/tutorials generates, runs and plots.
set -u
build=$(cd "$1" && pwd); top=$(cd "$2" && pwd)
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
prefix="$work/NamiSPH"
cmake --install "$build" --prefix "$prefix" > "$work/install.log" 2>&1 || { cat "$work/install.log"; echo "FAIL cmake --install"; exit 1; }
env -i HOME="$work" PATH=/usr/bin:/bin bash -c '
    set -u; pass=0; fail=0
    ok() { pass=$((pass+1)); }; bad() { echo "FAIL $*"; fail=$((fail+1)); }
    . "$1/etc/bashrc"
    [ "$NAMI_DIR" = "$1" ] && ok || bad "NAMI_DIR=$NAMI_DIR"
    for app in waveSPH particleGen sampleGauges countOvertopping waveStats plotCase dictCheck; do
        [ "$(command -v $app)" = "$1/bin/$app" ] && ok || bad "$app is $(command -v $app), want $1/bin/$app"
    done
    lib=$(ldd "$1/bin/waveSPH" | awk "/libnami/ {print \$3}")
    [ -n "$lib" ] && [ "$(realpath "$lib")" = "$(realpath "$1/lib/libnami.so")" ] && ok || bad "waveSPH loads libnami from \"$lib\", not $1/lib"
    cp -r "$1/tutorials/stillWater" "$2/case" && cd "$2/case"
    sed -i "s/^dx .*/dx 0.05;/" constant/geometryDict
    sed -i "s/^endTime .*/endTime 0.5;/; s/^writeInterval .*/writeInterval 0.25;/" system/controlDict
    particleGen > log.particleGen 2>&1 && waveSPH -quiet > log.waveSPH 2>&1 && ok || bad "the tutorial did not run: $(tail -2 log.waveSPH)"
    plotCase > log.plotCase 2>&1 && [ -s plots/energy.png ] && ok || bad "plotCase: $(cat log.plotCase)"
    [ -x "$1/etc/paraview/pvbatch" ] && [ -s "$1/etc/paraview/namiView.py" ] && [ -s "$1/tutorials/damBreak/paraviewState.py" ] && ok || bad "ParaView files not installed"
    echo "$pass passed, $fail failed"; [ "$fail" -eq 0 ]
' bash "$prefix" "$work"
