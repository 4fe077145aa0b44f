#!/usr/bin/env bash
# A user copies a tutorial under a name of their own, beside the original: the copy's
# Allrun and Allclean write and remove only sibling folders named after the copy
# (../<copy>_standard, _off, _record...), never the original tutorial's results.
set -u
. "$(dirname "$0")/common.sh"
. "$top/etc/bashrc"
for dir in "$top"/tutorials/*/; do
    t=$(basename "$dir")
    # No script names a sibling folder by the tutorial's own name.
    for s in Allrun Allclean; do
        [ -f "$dir/$s" ] || continue
        if grep -n "\.\./${t}_" "$dir/$s" | grep -v '^[0-9]*: *#'; then
            bad "tutorials/$t/$s names ../${t}_... (a copy's run would write into the original's)"
        else ok; fi
    done
    # The original's sibling results survive the copy's Allclean.
    rm -rf "$work"/*
    cp -r "$dir" "$work/myCase"
    for suffix in _standard _off _record _record_calibration; do
        mkdir -p "$work/$t$suffix" && touch "$work/$t$suffix/keep"
        mkdir -p "$work/myCase$suffix"
    done
    (cd "$work/myCase" && ./Allclean > /dev/null 2>&1) || { bad "tutorials/$t: the copy's Allclean failed"; continue; }
    kept=yes
    for suffix in _standard _off _record _record_calibration; do
        [ -e "$work/$t$suffix/keep" ] || { bad "tutorials/$t: a copy's Allclean removed ../$t$suffix"; kept=""; }
    done
    [ -z "$kept" ] || ok
done
finish
