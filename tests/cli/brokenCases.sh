#!/usr/bin/env bash
# The broken-case corpus (tests/data/brokenCases/cases.txt): each bad input is reported
# once on stderr with the expected fragment and exit code, before any time step, and
# leaves every file already in the case unchanged.
set -u
bin=$(cd "$1" && pwd); top=$(cd "$2" && pwd)
export PATH="$bin:$PATH"
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
pass=0; fail=0
trim() { local s="$1"; s="${s#"${s%%[![:space:]]*}"}"; printf '%s' "${s%"${s##*[![:space:]]}"}"; }

# Coarse, generated copies of the base tutorials.
for base in stillWater verticalSeawall waveFromRecord; do
    cp -r "$top/tutorials/$base" "$work/$base"
    sed -i 's/^dx .*/dx          0.05;/' "$work/$base/constant/geometryDict"
    (cd "$work/$base" && particleGen > log.particleGen 2>&1) || { echo "FAIL generating $base"; exit 1; }
done
snapshot() { (cd "$1" && find . -type f ! -name 'log.*' ! -name 'stderr' ! -name 'stdout' | sort | xargs md5sum); }

while IFS='|' read -r name base command code fragment edit; do
    name=$(trim "$name"); case "$name" in '#'*|'') continue ;; esac
    base=$(trim "$base"); command=$(trim "$command"); code=$(trim "$code")
    fragment=$(trim "$fragment"); edit=$(trim "$edit")
    dir="$work/cases/$name"; mkdir -p "$work/cases"; cp -a "$work/$base" "$dir"
    (cd "$dir" && eval "$edit") || { echo "FAIL $name: the edit did not apply"; fail=$((fail+1)); continue; }
    before=$(snapshot "$dir")
    (cd "$dir" && eval "timeout 60 $command" > stdout 2> stderr); rc=$?  # a case that does not fail would run on
    err=$(cat "$dir/stderr")
    problems=""
    [ "$rc" = "$code" ] || problems+=" exit $rc (want $code);"
    [[ "$err" == *"$fragment"* ]] || problems+=" message lacks '$fragment';"
    [ "$(grep -c . "$dir/stderr")" = 1 ] || problems+=" $(grep -c . "$dir/stderr") lines on stderr (want one);"
    grep -q '^Time = ' "$dir/stdout" && problems+=" it failed after time steps had run;"
    [ "$(snapshot "$dir")" = "$before" ] || problems+=" files already in the case changed or appeared;"
    if [ -z "$problems" ]; then pass=$((pass+1))
    else echo "FAIL $name:$problems stderr: $err"; fail=$((fail+1)); fi
done < "$top/tests/data/brokenCases/cases.txt"
echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
