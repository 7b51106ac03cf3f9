#!/usr/bin/env bash
# Builds the behavior-tree parser fuzzer with clang (libFuzzer + AddressSanitizer) and runs it
# for a few seconds on a seed corpus of the example trees and scripts.
# Usage: run_fuzzer.sh SOURCE_DIR BUILD_DIR [SECONDS]   Exit 77 (skipped) without clang/libFuzzer.
set -euo pipefail
SRC="$1"
OUT="$2"
SECONDS_TO_RUN="${3:-10}"
CXX_FUZZ="${CXX_FUZZ:-}"
if [ -z "$CXX_FUZZ" ]; then
  for c in clang++ clang++-14 clang++-15 clang++-16; do
    if command -v "$c" >/dev/null 2>&1; then CXX_FUZZ="$c"; break; fi
  done
fi
if [ -z "$CXX_FUZZ" ]; then
  echo "bt_parsers_fuzz: SKIPPED: clang++ not found (install clang and libclang-rt-14-dev)"
  exit 77
fi
mkdir -p "$OUT"
probe="$OUT/probe.cc"
echo 'extern "C" int LLVMFuzzerTestOneInput(const unsigned char*, unsigned long) { return 0; }' > "$probe"
if ! "$CXX_FUZZ" -fsanitize=fuzzer,address "$probe" -o "$OUT/probe" >/dev/null 2>&1; then
  echo "bt_parsers_fuzz: SKIPPED: $CXX_FUZZ cannot link libFuzzer (install libclang-rt-14-dev)"
  exit 77
fi

SOURCES=(
  "$SRC/adapters/bt_xml/fuzz/bt_parsers_fuzzer.cc"
  "$SRC/adapters/bt_xml/src/bt_xml.cc"
  "$SRC"/core/src/bt/*.cc
)
BIN="$OUT/bt_parsers_fuzzer"
# Rebuild only when a source or header is newer than the binary.
rebuild=1
if [ -x "$BIN" ]; then
  newer=$(find "$SRC/core/src/bt" "$SRC/core/include/marionette/core/bt" "$SRC/adapters/bt_xml" -newer "$BIN" \
          \( -name '*.cc' -o -name '*.h' \) | head -1)
  [ -z "$newer" ] && rebuild=0
fi
if [ "$rebuild" = 1 ]; then
  echo "bt_parsers_fuzz: building with $CXX_FUZZ"
  "$CXX_FUZZ" -std=c++20 -O1 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined \
    -DEIGEN_RUNTIME_NO_MALLOC -I"$SRC/core/include" -I"$SRC/adapters/bt_xml/include" -I/usr/include/eigen3 \
    "${SOURCES[@]}" -ltinyxml2 -o "$BIN"
fi

CORPUS="$OUT/corpus"
mkdir -p "$CORPUS"
cp "$SRC"/data/trees/*.xml "$CORPUS/" 2>/dev/null || true
printf '%s' "a := 1; b := a + 2 * 3; c := b > 5 ? 'yes' : 'no'" > "$CORPUS/script1"
printf '%s' "x < 1000000 && !(s == 'text') || RED == 1" > "$CORPUS/script2"
printf '%s' "s += 'x'; x *= 2; x /= 2; y := 0x1F & 3 | 4 ^ ~1" > "$CORPUS/script3"
echo "bt_parsers_fuzz: running for ${SECONDS_TO_RUN}s"
"$BIN" "$CORPUS" -artifact_prefix="$OUT/" -max_total_time="$SECONDS_TO_RUN" -max_len=4096 -timeout=10 -rss_limit_mb=2048 \
  -print_final_stats=1 2>&1 | tail -25
echo "bt_parsers_fuzz: no crash"
