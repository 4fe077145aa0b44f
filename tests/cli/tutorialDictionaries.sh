#!/usr/bin/env bash
# Every tutorial dictionary and every annotated default reads cleanly with our reader,
# and with OpenFOAM's foamDictionary where Debian's openfoam package is installed.
set -u
bin="$1"; top="$2"
fail=0; n=0
# (constant/*.dat are tables: records, paddle motions, not dictionaries)
files=$(ls "$top"/tutorials/*/system/* "$top"/tutorials/*/constant/* "$top"/etc/caseDicts/* 2>/dev/null | grep -v "\.dat$")
for f in $files; do
    n=$((n+1))
    out=$("$bin/dictCheck" "$f" 2>&1) || { echo "FAIL dictCheck $f: $out"; fail=$((fail+1)); }
done
foam=$(command -v foamDictionary || ls /usr/bin/openfoam*/foamDictionary /usr/lib/openfoam/*/platforms/*/bin/foamDictionary 2>/dev/null | head -n1)
if [ -n "$foam" ]; then
    # Debian's package needs to be told where OpenFOAM's own etc/ is.
    if [ -d /usr/share/openfoam/etc ]; then
        export FOAM_ETC="${FOAM_ETC:-/usr/share/openfoam/etc}" WM_PROJECT_DIR="${WM_PROJECT_DIR:-/usr/share/openfoam}"
    fi
    echo "cross-checking with $foam"
    for f in $files; do
        n=$((n+1))
        "$foam" "$f" > /dev/null 2>&1 || { echo "FAIL foamDictionary $f"; fail=$((fail+1)); }
    done
else
    echo "foamDictionary not installed (Debian package openfoam): OpenFOAM cross-check skipped"
fi
echo "$((n-fail)) passed, $fail failed"
[ "$fail" -eq 0 ]
