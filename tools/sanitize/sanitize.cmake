# JZ_SANITIZE (tools/jz test --sanitize, tools/jz fuzz): everything built by clang with
# AddressSanitizer + UndefinedBehaviorSanitizer, in build-san/. -O1 as ASan's authors advise;
# -gline-tables-only keeps file:line in reports at less link and disk cost than -g.
# UBSan stops at the first report, except vptr, recoverable only so that
# tools/sanitize/ubsan.supp can name the one report inside CGAL's headers (any other halts:
# UBSAN_OPTIONS=halt_on_error=1); ignorelist.txt keeps that check out of CGAL's headers at
# compile time, where its slow path made CGAL's 2D Booleans 28 times slower. The libraries also carry libFuzzer's coverage
# (fuzzer-no-link) so the fuzz targets link them as they are; code from Debian's headers
# (CGAL, Eigen, the standard library, ...) gets no coverage counters
# (coverage_ignore.txt): they made libFuzzer spend most of each execution scanning them.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "JZ_SANITIZE needs clang (libFuzzer): configure with CC=clang-14 CXX=clang++-14")
endif()
# JZ_SANITIZERS=undefined: UBSan alone, the second fuzzing tree (`tools/jz fuzz --ubsan`,
# build-san-ub/), 5-10 times as many executions per second for the slow targets as under ASan.
set(JZ_SANITIZERS "address,undefined" CACHE STRING "clang -fsanitize= list of the sanitized tree")
set(JZ_SANITIZE_FLAGS -fsanitize=${JZ_SANITIZERS} -fno-sanitize-recover=all -fsanitize-recover=vptr
    -fsanitize-ignorelist=${CMAKE_CURRENT_LIST_DIR}/ignorelist.txt -fno-omit-frame-pointer)
add_compile_options(${JZ_SANITIZE_FLAGS})
add_link_options(-fsanitize=${JZ_SANITIZERS})
set(JZ_COVERAGE_FLAGS -fsanitize=fuzzer-no-link
    -fsanitize-coverage-ignorelist=${CMAKE_CURRENT_LIST_DIR}/coverage_ignore.txt)
