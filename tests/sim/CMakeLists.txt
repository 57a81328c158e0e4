# Simulation tests (MuJoCo): one executable per test_sim_*.cpp, linked with the
# harness library legkit_sim. tests/ is configured before examples/, so the
# harness is defined here first if it does not exist yet.
if(NOT TARGET legkit_sim)
  add_subdirectory(${PROJECT_SOURCE_DIR}/examples/mujoco/sim ${CMAKE_BINARY_DIR}/examples/mujoco/sim)
endif()

file(GLOB legkit_sim_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_sim_*.cpp)
foreach(t IN LISTS legkit_sim_tests)
  get_filename_component(name ${t} NAME_WE)
  add_executable(${name} ${t})
  target_link_libraries(${name} PRIVATE legkit_sim legkit_doctest_main)
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES TIMEOUT 300 LABELS sim)
endforeach()
