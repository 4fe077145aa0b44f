#!/usr/bin/env bash
# A wavemaker the run would carry out wrongly without a word is named in a warning at the
# start, its file, line and keyword, and the run goes on: a 'depth' that is not the water's
# at the paddle (the piston's motion is made for that depth), regular waves shorter than
# 10 dx, a height below one dx, a recorded motion that ends before endTime. The tutorial as
# it is warns of nothing. Coarse
# verticalSeawall (dx 0.05 m, 0.5 m of water at the paddle), 0.1 s each.
set -u
. "$(dirname "$0")/common.sh"
export OMP_NUM_THREADS=1

dir="$work/paddle"
coarseCopy verticalSeawall "$dir" 0.05
sed -i 's/^endTime .*/endTime         0.1;/; s/^writeInterval .*/writeInterval   0.1;/; s/^\( *averageFrom *\)10;/\10;/' "$dir/system/controlDict"
(cd "$dir" && particleGen > log.particleGen 2>&1) || bad "particleGen"
cp "$dir/constant/waveProperties" "$work/waveProperties"
warns() { # edit (sed on constant/waveProperties), then the warning's text ('' for none)
    cp "$work/waveProperties" "$dir/constant/waveProperties"
    [ -z "$1" ] || sed -i "$1" "$dir/constant/waveProperties"
    (cd "$dir" && rm -rf 0.[0-9]* postProcessing && waveSPH -quiet > log 2> err) || { bad "waveSPH failed ($1): $(head -2 "$dir/err")"; return; }
    if [ -z "$2" ]; then [ ! -s "$dir/err" ] && ok || bad "the tutorial's wavemaker warns: $(cat "$dir/err")"
    else grep -qF -- "$2" "$dir/err" && [ "$(grep -c . "$dir/err")" = 1 ] && ok || bad "want '$2', stderr: $(cat "$dir/err")"; fi
}
warns "" ""
warns 's/depth       0.5;/depth       0.3;/' "Warning: constant/waveProperties:21: keyword 'depth' 0.3 m is not the water's depth at the paddle, 0.5 m (its fluid particles): the paddle's motion is made for 0.3 m"
warns 's/wavePeriod  1.6;/wavePeriod  0.2;/' "Warning: constant/waveProperties:20: keyword 'wavePeriod' 0.2 s makes waves 0.0625 m long, 1.2 dx: too short for the particles to carry (10 dx at the very least)"
warns 's/waveHeight  0.15;/waveHeight  0.03;/' "Warning: constant/waveProperties:19: keyword 'waveHeight' 0.03 m is 0.6 dx, less than one particle spacing"
# A recorded motion that ends before endTime: from then on the paddle stands still.
awk 'BEGIN { for (i = 0; i <= 5; ++i) { t = 0.01 * i; printf "%g %.9g\n", t, 0.01 * sin(2 * 3.14159265 * t / 1.6) } }' > "$dir/constant/paddle.dat"
warns 's/type        regular;/type timeSeries; file paddle.dat;/; /waveHeight/d; /wavePeriod/d; /rampPeriods/d; /secondOrder/d' \
    "Warning: constant/waveProperties:18: keyword 'file' names a record that ends at 0.05 s, before endTime 0.1 s: the paddle stands still from then on (at 0.03"
finish
