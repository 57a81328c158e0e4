# One executable per test file (tests/test_*.cpp), so the two cores build them
# in parallel; tests/sim/test_*.cpp additionally link MuJoCo.
if(LEGKIT_HEADER_TESTS_ONLY)
  # Cross builds: doctest is header-only; stage its header so that the host's
  # /usr/include (x86 glibc) never enters the target's include path.
  find_path(LEGKIT_DOCTEST_DIR doctest/doctest.h PATHS /usr/include NO_CMAKE_FIND_ROOT_PATH REQUIRED)
  file(COPY ${LEGKIT_DOCTEST_DIR}/doctest DESTINATION ${CMAKE_CURRENT_BINARY_DIR}/doctest-include)
  add_library(legkit_doctest_headers INTERFACE)
  target_include_directories(legkit_doctest_headers SYSTEM INTERFACE ${CMAKE_CURRENT_BINARY_DIR}/doctest-include)
  add_library(doctest::doctest ALIAS legkit_doctest_headers)
else()
  find_package(doctest REQUIRED)
  find_package(orocos_kdl REQUIRED)
endif()

add_library(legkit_doctest_main STATIC doctest_main.cpp)
target_link_libraries(legkit_doctest_main PUBLIC doctest::doctest legkit::legkit legkit_warnings)
target_include_directories(legkit_doctest_main PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

function(legkit_add_test file)
  get_filename_component(name ${file} NAME_WE)
  add_executable(${name} ${file} ${ARGN})
  target_link_libraries(${name} PRIVATE legkit_doctest_main)
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES TIMEOUT 900)
endfunction()

file(GLOB legkit_unit_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(t IN LISTS legkit_unit_tests)
  file(STRINGS ${t} uses_kdl REGEX "kdl")
  if(LEGKIT_HEADER_TESTS_ONLY AND uses_kdl)
    continue()  # KDL is a host library: its cross-checks run in the host build only
  endif()
  legkit_add_test(${t})
  get_filename_component(name ${t} NAME_WE)
  if(NOT LEGKIT_HEADER_TESTS_ONLY)
    target_include_directories(${name} PRIVATE ${orocos_kdl_INCLUDE_DIRS})
    target_link_libraries(${name} PRIVATE ${orocos_kdl_LIBRARIES})
  endif()
endforeach()

# The frame-cost program (tests/embedded/): one user-assembled walker frame,
# run under the emulator in the ARM build to count instructions.
add_executable(legkit_frame_cost embedded/frame_cost.cpp)
target_link_libraries(legkit_frame_cost PRIVATE legkit::legkit legkit_warnings)
target_include_directories(legkit_frame_cost PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
add_test(NAME frame_cost COMMAND legkit_frame_cost 100)
add_test(NAME frame_cost_walker COMMAND legkit_frame_cost 300 walker)

# ThreadSanitizer: shared const objects used from several threads (the 'tsan' preset builds it alone).
find_package(Threads REQUIRED)
target_link_libraries(test_thread_safety PRIVATE Threads::Threads)

if(LEGKIT_HEADER_TESTS_ONLY)
  return()  # no simulation, umbrella or packaging checks in a cross build
endif()

if(LEGKIT_BUILD_SIMULATION AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/sim/CMakeLists.txt)
  add_subdirectory(sim)
endif()

# The robustness workflows of CI, reachable from `cmake --workflow --preset test`:
# unit tests under ASan+UBSan (g++), every fuzz target for LEGKIT_FUZZ_SECONDS on
# its corpus (clang), the shared-const ThreadSanitizer test, and the header-only
# unit tests cross-compiled for Cortex-A8 NEON and run under qemu-arm. Each is a
# preset of its own (build/<preset>); one at a time (they build with both cores).
if(LEGKIT_ROBUSTNESS_CHECKS)
  foreach(check asan fuzz tsan arm)
    add_test(NAME robustness_${check} COMMAND ${CMAKE_COMMAND} --workflow --preset ${check}
             WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(robustness_${check} PROPERTIES LABELS robustness RESOURCE_LOCK legkit_nested_build
                         TIMEOUT 3600)  # the ASan build of every unit test takes ~30 min on 2 cores
  endforeach()
endif()

# The umbrella header includes every public header.
add_test(NAME umbrella_header_complete
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_umbrella.cmake)

# A leg outside every LegIk family does not compile, and the message names solve_ik.
add_test(NAME leg_ik_refuses_unsupported_chain
         COMMAND ${CMAKE_CXX_COMPILER} -std=c++20 -fsyntax-only -I${PROJECT_SOURCE_DIR}/include
                 "-I$<JOIN:$<TARGET_PROPERTY:Eigen3::Eigen,INTERFACE_INCLUDE_DIRECTORIES>,;-I>"
                 ${CMAKE_CURRENT_SOURCE_DIR}/compile_fail/leg_ik_unsupported_chain.cpp
         COMMAND_EXPAND_LISTS)
set_tests_properties(leg_ik_refuses_unsupported_chain PROPERTIES PASS_REGULAR_EXPRESSION "Use solve_ik")

# Packaging: the headers-only install, find_package(legkit), add_subdirectory
# and FetchContent all work for a user and leak none of legkit's test targets;
# with the simulation, the user also gets MuJoCo through legkit_find_mujoco().
add_test(NAME packaging_consumer
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DBINARY_DIR=${PROJECT_BINARY_DIR}
                 -DWITH_MUJOCO=${LEGKIT_BUILD_SIMULATION} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_consumer.cmake)
set_tests_properties(packaging_consumer PROPERTIES TIMEOUT 300)
