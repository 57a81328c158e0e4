# libFuzzer targets (clang only): one fuzz_<name>.cpp per target, one line each
# below. The committed seeds are in corpus/<name>/ (read only); new inputs go to
# the build tree. ctest runs each target for LEGKIT_FUZZ_SECONDS on its corpus.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "LEGKIT_BUILD_FUZZERS needs clang (libFuzzer): use the 'fuzz' preset")
endif()
set(LEGKIT_FUZZ_SECONDS 20 CACHE STRING "How long ctest runs each fuzz target, s")
set(legkit_fuzz_flags -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)

function(legkit_add_fuzzer name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE legkit::legkit)
  target_compile_options(${name} PRIVATE ${legkit_fuzz_flags} -Wall -Wextra -Wpedantic -Werror)
  target_link_options(${name} PRIVATE ${legkit_fuzz_flags})
  file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/corpus/${name})
  add_test(NAME ${name}
           COMMAND ${name} -max_total_time=${LEGKIT_FUZZ_SECONDS} -timeout=10 -rss_limit_mb=2048 -print_final_stats=1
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
legkit_add_fuzzer(fuzz_ik)
