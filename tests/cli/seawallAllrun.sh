#!/usr/bin/env bash
# A user copies a seawall tutorial and edits it: Allrun without quick/paper runs the case
# as its dictionaries say (the user's dx and times kept), and prints the paper's H and q
# beside ours only while the geometry, waves and gauge 6 are still the paper's set-up.
set -u
. "$(dirname "$0")/common.sh"
. "$top/etc/bashrc"
for t in verticalSeawall flareSeawall; do
    # A coarse, short copy: its own dx and times, the paper's set-up otherwise.
    cp -r "$top/tutorials/$t" "$work/$t-mine"
    cd "$work/$t-mine" || exit 1
    sed -i 's/^dx .*/dx          0.05;   \/\/ coarse/' constant/geometryDict
    sed -i 's/^endTime .*/endTime         3;/; s/averageFrom .*/averageFrom     1;/' system/controlDict
    ./Allrun > out.log 2>&1 || bad "$t: the copy's Allrun failed: $(tail -3 out.log)"
    grep -q "^dx          0.05;" constant/geometryDict && grep -q "^endTime         3;" system/controlDict &&
        ok || bad "$t: Allrun changed the copy's own dx or endTime"
    grep -q "dx 0.05 m, .*average 1-3 s" out.log && ok || bad "$t: the report does not name the case's dx and times"
    [ "$(grep -c '(paper: computed' out.log)" = 2 ] && ok || bad "$t: the paper's values not printed for its own set-up at another dx"
    # The wall 5 cm higher: no longer the paper's set-up.
    sed -i 's/crestHeight *0.62;/crestHeight 0.67;/' constant/geometryDict
    grep -q "crestHeight 0.67;" constant/geometryDict || bad "$t: test set-up: no crestHeight 0.62 to change"
    ./Allclean > /dev/null; ./Allrun > out.log 2>&1 || bad "$t: the changed copy's Allrun failed: $(tail -3 out.log)"
    grep -q "(paper: computed" out.log && bad "$t: the paper's values printed for another geometry" || ok
    grep -q "no paper values: constant/geometryDict differ" out.log && ok || bad "$t: the report does not say why no paper values"
    # A word that is no option is refused with the usage line.
    ./Allrun bogus > out.log 2>&1 && bad "$t: Allrun bogus succeeded" || ok
    grep -q "usage: ./Allrun \[quick|paper\]" out.log && ok || bad "$t: Allrun bogus gave no usage line"
    # An averaging window past the end: refused before the run, naming the line and keyword.
    sed -i 's/averageFrom .*/averageFrom     5;/' system/controlDict
    ./Allclean > /dev/null; ./Allrun > out.log 2>&1 && bad "$t: Allrun ran with averageFrom after endTime" || ok
    grep -q "system/controlDict:[0-9]*: keyword 'averageFrom' 5 s is not before endTime 3 s" out.log && ok ||
        bad "$t: no message naming averageFrom after endTime: $(tail -2 out.log)"
    [ -e log.waveSPH ] && bad "$t: the solver ran for an empty window" || ok
    sed -i '/averageFrom/d' system/controlDict
    ./Allclean > /dev/null; ./Allrun > out.log 2>&1 && bad "$t: Allrun ran without averageFrom" || ok
    grep -q "no 'averageFrom' in system/controlDict" out.log && ok || bad "$t: no message naming averageFrom"
done
finish
