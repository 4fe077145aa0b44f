# Sourced by the command-line tests: "script BIN_DIR SOURCE_DIR ...".
# Puts the executables on PATH, makes a scratch folder (kept if KEEP is set), counts
# checks: ok, bad "message", finish (prints 'N passed, M failed', fails if any failed).
bin=$(cd "$1" && pwd); top=$(cd "$2" && pwd)
export PATH="$bin:$PATH"
work=$(mktemp -d); trap '[ -n "${KEEP:-}" ] || rm -rf "$work"' EXIT
pass=0; fail=0
ok() { pass=$((pass+1)); }
bad() { echo "FAIL $*"; fail=$((fail+1)); }
finish() { echo "$pass passed, $fail failed"; [ "$fail" -eq 0 ]; }
# coarseCopy TUTORIAL DEST DX: a copy of a tutorial at particle spacing DX.
coarseCopy() {
    cp -r "$top/tutorials/$1" "$2" && sed -i "s/^dx .*/dx          $3;/" "$2/constant/geometryDict"
}
