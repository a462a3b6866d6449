#!/usr/bin/env bash
# Installs the dependencies, builds CrawlerLab and runs the whole test suite (CTest, under a
# virtual X display for the window tests). This is the README's test command and CI's.
# Stages: the build without the renderer, the fuzz targets (scripts/fuzz.sh), the whole suite
# under ASan + UBSan and without the x86-64 SIMD kernels, then the Release build with the Python
# tests (pytest), the browser build and its tests in headless Chromium and, last, the Release
# CTest suite, so the log ends with CTest's summary.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh >/tmp/crawlerlab-install.log 2>&1 || { cat /tmp/crawlerlab-install.log; exit 1; }
# First the build without the renderer (engine, learning, and the commands that need no GL),
# and its tests, with no display at all.
cmake -S . -B build-norender -DCMAKE_BUILD_TYPE=Release -DCRAWLERLAB_BUILD_RENDER=OFF
cmake --build build-norender -j"$(nproc)"
(cd build-norender && env -u DISPLAY ctest --output-on-failure --no-label-summary -j"$(nproc)")
# Every parser fuzzed for a bounded time; any crash fails the run.
FUZZ_SECONDS="${FUZZ_SECONDS:-15}" bash scripts/fuzz.sh
# The whole suite built with ASan + UBSan: any memory error, UB or leak (third-party leaks
# aside: tests/sanitizers/lsan.supp) fails its test, and the binary the CLI tests run too.
# Four tests are left to the Release run below, for time alone (each is minutes there and ten
# times that instrumented): they train with the paper's full protocol or run a whole quick
# reproduce, code paths the short-protocol tests cover under the sanitizers. One more, the lab
# window under Xvfb: GLX's driver leaks and is dlclose()d before LeakSanitizer reports, so no
# suppression can name it (the same window headless, through OSMesa, runs here). The MPI cases
# of the sweep and reproduce tests skip here for the same reason (Open MPI's plugins).
# intercept_tls_get_addr=0: LeakSanitizer's tracking of dynamic TLS (the dlopen()ed OSMesa and
# LLVM use it) can take a heap address for an old glibc's TLS header and record a bogus range;
# the leak check at exit then crashes its tracer ("Tracer caught signal 11", DTLS at 0x1c48),
# depending only on where allocations land (google/sanitizers issue 1322). Leaks are still
# checked in every other memory.
# CRAWLERLAB_SIMD=OFF: this build is also the suite's run without the x86-64 SIMD kernels, as a
# non-x86 machine builds it (the scalar steps and loops, the lanes and the yuv converter at the
# baseline width; the vector-against-scalar tests skip), at no extra build. The AVX-512 kernels
# and clones run in the Release suite below, against the scalar paths bit for bit and against
# the same training hashes and golden images; what they no longer get is ASan's check of their
# accesses.
ASAN_LONG='^(Trainer\.HiveLearnsPiHAsItsMostFrequentPolicyForMostSeeds|Trainer\.TwoControlCentresBeatReferenceHive|ReproduceQuick\..*|KillTest\.ReproduceRerunsToTheSameFiles|LabWindow\.ScreenshotUnderXvfbShowsPanelAndCrawler)$'
echo "sanitizers: every test but those matching $ASAN_LONG (run in the Release suite)"
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=Debug -DCRAWLERLAB_SANITIZE=ON -DCRAWLERLAB_SIMD=OFF
cmake --build build-asan -j"$(nproc)"
(cd build-asan &&
  ASAN_OPTIONS=halt_on_error=1:detect_leaks=1:strict_string_checks=1:intercept_tls_get_addr=0 \
  UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
  LSAN_OPTIONS="suppressions=$PWD/../tests/sanitizers/lsan.supp:print_suppressions=0" \
  xvfb-run -a ctest --output-on-failure --no-label-summary -j"$(nproc)" -E "$ASAN_LONG")
# Then the full build.
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$(nproc)"
# The Python module, its environments, rendering to numpy and the notebooks (pytest, with the
# python the module was built for), before CTest so that the log ends with CTest's summary.
python="$(cat build/python/python-executable 2>/dev/null || true)"
if [ -n "$python" ] && [ -e build/python/crawlerlab/__init__.py ]; then
  CRAWLERLAB_BUILD_DIR="$PWD/build" "$python" -m pytest -q -p no:cacheprovider tests/python
else
  echo "pytest: no Python module in this build (pybind11 or Python's development files missing)"
  exit 1
fi
# The lab in a browser: the site built by emscripten (scripts/build-web.sh), then its tests in
# headless Chromium (tests/web), against the native build's numbers; before CTest, too.
bash scripts/build-web.sh
CRAWLERLAB_BUILD_DIR="$PWD/build" CRAWLERLAB_WEB_SITE="$PWD/build-web/site" \
  "$python" -m pytest -q -p no:cacheprovider tests/web
cd build
# No label summary: the run ends with CTest's "N% tests passed" line and its total time.
exec xvfb-run -a ctest --output-on-failure --no-label-summary -j"$(nproc)"
