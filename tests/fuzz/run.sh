#!/usr/bin/env bash
# Builds (if needed) and runs the dictionary fuzzer for a number of seconds, from a seed
# corpus of every dictionary in the repository. Prints the executions; exit 0 if no crash,
# hang (>10 s per input) or sanitizer report. Skips, saying so, where clang's libFuzzer is
# not installed (Debian: clang, libclang-rt-14-dev).
#   tests/fuzz/run.sh BUILD_DIR SECONDS
set -u
top=$(cd "$(dirname "$0")/../.." && pwd)
build="$1"; seconds="${2:-60}"
if ! command -v clang++ > /dev/null || ! echo 'extern "C" int LLVMFuzzerTestOneInput(const char*, unsigned long){return 0;}' \
        | clang++ -x c++ -fsanitize=fuzzer - -o /dev/null 2> /dev/null; then
    echo "SKIP: clang++ with libFuzzer not installed (apt-get install clang libclang-rt-14-dev)"
    exit 0
fi
if [ ! -f "$build/CMakeCache.txt" ]; then
    cmake -S "$top" -B "$build" -G Ninja -DCMAKE_CXX_COMPILER=clang++ -DNAMI_FUZZ=ON > "$build.log" 2>&1 \
        || { cat "$build.log"; echo "FAIL: fuzzer configure"; exit 1; }
fi
cmake --build "$build" >> "$build.log" 2>&1 || { tail -30 "$build.log"; echo "FAIL: fuzzer build"; exit 1; }
corpus="$build/corpus"; mkdir -p "$corpus"
# Seeds: every dictionary we have, and inputs that once failed (tests/fuzz/regressions).
find "$top/tutorials" "$top/etc/caseDicts" "$top/tests/data" "$top/tests/fuzz/regressions" -type f ! -name '*.vtu' ! -name '*.csv' \
    -size -64k -exec cp -t "$corpus" {} + 2>/dev/null
cd "$build" || exit 1
"$build/tests/fuzz/fuzzDictionary" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
    -print_final_stats=1 "$corpus" > fuzz.log 2>&1; rc=$?
grep -E "stat::number_of_executed_units|stat::new_units_added" fuzz.log
if [ "$rc" -ne 0 ]; then tail -40 fuzz.log; echo "FAIL: the fuzzer found a crash, hang or sanitizer report (exit $rc)"; exit 1; fi
echo "1 passed, 0 failed"
