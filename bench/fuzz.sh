#!/usr/bin/env bash
# bench/fuzz.sh SECONDS [BUILD] [TARGET...]: fuzzes what reads untrusted input (fuzz/*.cpp), each
# target for SECONDS, one after the other, with libFuzzer + AddressSanitizer + UBSan (clang).
#   - builds the targets in build-fuzz/ (-DLAB_FUZZ_ENGINE=ON, every library instrumented);
#   - seeds them with fuzz/make_corpus.py (the chapter programs of BUILD, default build/, render
#     the real screenshots), kept in build-fuzz/corpus/<target>/ and grown by each run;
#   - a crash, leak, sanitizer report or timeout leaves build-fuzz/crash-* (or leak-*, timeout-*)
#     and makes the script exit 1: add the file to fuzz/corpus/<target>/ once it is fixed.
# Not a test: README ("Fuzzing") says how long each target ran clean. Replaying the corpus is
# the test (ctest -L fuzz).
set -euo pipefail
seconds="${1:?usage: bench/fuzz.sh SECONDS [BUILD] [TARGET...]}"
root="$(cd "$(dirname "$0")/.." && pwd)"
build="$(cd "${2:-$root/build}" && pwd)"
shift $(( $# >= 2 ? 2 : 1 ))
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(fuzz_image fuzz_compare fuzz_assignment fuzz_set fuzz_metadata)
command -v clang++ >/dev/null || { echo "fuzz.sh: error: clang++ not found (Debian: clang, libclang-rt-14-dev)" >&2; exit 2; }
out="$root/build-fuzz"
flags="-O1 -g -fsanitize=address,undefined,fuzzer-no-link -fno-omit-frame-pointer -fno-sanitize-recover=undefined"
cmake -S "$root" -B "$out" -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE= \
  -DCMAKE_C_FLAGS="$flags" -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
  -DLAB_FUZZ_ENGINE=ON -DLAB_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build "$out" -j"$(nproc)" --target "${targets[@]}" >/dev/null
python3 "$root/fuzz/make_corpus.py" "$build/bin" "$out/seeds" >/dev/null
status=0
cd "$out"
for t in "${targets[@]}"; do
  mkdir -p "corpus/$t"
  start=$(date +%s)
  if "bin/$t" -max_total_time="$seconds" -timeout=20 -rss_limit_mb=3072 -max_len=65536 -print_final_stats=1 \
       "corpus/$t" "seeds/$t" > "$t.log" 2>&1; then
    runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$t.log" | grep -o '[0-9]*$' || echo "?")
    echo "fuzz.sh: $t ran clean for $(( $(date +%s) - start )) s: $runs inputs, corpus $(ls "corpus/$t" | wc -l) files"
  else
    echo "fuzz.sh: $t FAILED after $(( $(date +%s) - start )) s (build-fuzz/$t.log):"
    grep -m3 -E "ERROR|SUMMARY|Test unit written" "$t.log" || tail -5 "$t.log"
    status=1
  fi
done
exit $status
