# libFuzzer targets (clang only): one fuzz_<name>.cpp per target, one line each
# below. The committed seeds are in corpus/<name>/ (read only); new inputs go to
# the build tree. ctest runs each target on its corpus and fixed-seed mutations (below).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "LEGKIT_BUILD_FUZZERS needs clang (libFuzzer): use the 'fuzz' preset")
endif()
# ctest runs each target deterministically: its corpus, then mutations from a
# fixed seed up to LEGKIT_FUZZ_RUNS inputs in all (fuzz_ik: 2000) (a CI result is reproducible;
# a random 20 s run once failed CI on a weakness nobody had changed). Long
# random runs are by hand (README: the >= 10-minute runs). The time is a cap.
set(LEGKIT_FUZZ_RUNS 20000 CACHE STRING "Inputs per fuzz target in ctest (corpus included)")
set(LEGKIT_FUZZ_SEED 1 CACHE STRING "libFuzzer's seed in ctest")
set(LEGKIT_FUZZ_SECONDS 120 CACHE STRING "Longest ctest run of one fuzz target, s")
set(legkit_fuzz_flags -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)

# legkit_add_fuzzer(name [runs]): runs, the ctest inputs of this target (default LEGKIT_FUZZ_RUNS).
function(legkit_add_fuzzer name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE legkit::legkit)
  target_compile_options(${name} PRIVATE ${legkit_fuzz_flags} -Wall -Wextra -Wpedantic -Werror)
  target_link_options(${name} PRIVATE ${legkit_fuzz_flags})
  file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/corpus/${name})
  set(_runs ${LEGKIT_FUZZ_RUNS})
  if(ARGC GREATER 1)
    set(_runs ${ARGV1})
  endif()
  add_test(NAME ${name}
           COMMAND ${name} -seed=${LEGKIT_FUZZ_SEED} -runs=${_runs} -max_total_time=${LEGKIT_FUZZ_SECONDS}
                   -timeout=10 -rss_limit_mb=2048 -print_final_stats=1
                   ${CMAKE_CURRENT_BINARY_DIR}/corpus/${name} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  set_tests_properties(${name} PROPERTIES LABELS fuzz TIMEOUT 600)
endfunction()

legkit_add_fuzzer(fuzz_servo)
legkit_add_fuzzer(fuzz_controllers)
legkit_add_fuzzer(fuzz_filters)
legkit_add_fuzzer(fuzz_limiters)
legkit_add_fuzzer(fuzz_sensors)
legkit_add_fuzzer(fuzz_stabilizers)
legkit_add_fuzzer(fuzz_zmp)
legkit_add_fuzzer(fuzz_chain)
legkit_add_fuzzer(fuzz_walker)
legkit_add_fuzzer(fuzz_ik 2000)  # about 9 ms an input (every fallback of an unreachable target)
