# One benchmark binary: every bench/*.cpp, with KDL linked so peers run in the
# same process and the figures are ratios from one run.
find_package(benchmark REQUIRED)
find_package(orocos_kdl REQUIRED)
file(GLOB legkit_bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(legkit_bench ${legkit_bench_sources})
# tests/support holds the KDL bridge and the test chains, shared with the tests.
target_include_directories(legkit_bench PRIVATE ${orocos_kdl_INCLUDE_DIRS} ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(legkit_bench PRIVATE legkit::legkit legkit_warnings
  benchmark::benchmark benchmark::benchmark_main ${orocos_kdl_LIBRARIES})

# A smoke run so the benchmarks cannot rot: every benchmark once, briefly.
# (Figures come from a real run, see the README; this only checks they run.)
if(LEGKIT_BUILD_TESTS)
  add_test(NAME bench_smoke COMMAND legkit_bench --benchmark_min_time=0.0001)
  set_tests_properties(bench_smoke PROPERTIES TIMEOUT 300)
  # scripts/bench-report end to end on a copy of the README (every table and
  # marker pair written; figures meaningless at this run length).
  find_package(Python3 COMPONENTS Interpreter)
  if(Python3_FOUND)
    set(bench_report_readme ${CMAKE_CURRENT_BINARY_DIR}/bench_report_README.md)
    add_test(NAME bench_report_readme_copy
      COMMAND ${CMAKE_COMMAND} -E copy ${PROJECT_SOURCE_DIR}/README.md ${bench_report_readme})
    add_test(NAME bench_report_smoke
      COMMAND ${Python3_EXECUTABLE} scripts/bench-report --binary $<TARGET_FILE:legkit_bench> --repetitions 2
              --min-time 0.0001 --no-compile --readme ${bench_report_readme}
      WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(bench_report_readme_copy PROPERTIES FIXTURES_SETUP bench_report_readme)
    set_tests_properties(bench_report_smoke PROPERTIES TIMEOUT 300 FIXTURES_REQUIRED bench_report_readme)
  endif()
endif()

# One kinematics operation N times, for instruction counts under valgrind
# (scripts/bench-report --instructions).
add_executable(legkit_kinematics_ops tools/kinematics_ops.cpp)
target_include_directories(legkit_kinematics_ops PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(legkit_kinematics_ops PRIVATE legkit::legkit legkit_warnings)

# One whole-robot operation (or one of its chains) N times, for the
# whole-robot instruction counts (scripts/bench-report --instructions).
add_executable(legkit_robot_ops tools/robot_ops.cpp)
target_include_directories(legkit_robot_ops PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(legkit_robot_ops PRIVATE legkit::legkit legkit_warnings)
