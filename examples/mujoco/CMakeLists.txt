# MuJoCo examples: the harness library (shared with tests/sim), the model
# generator and the stand/sway demo.
if(NOT TARGET legkit_sim)
  add_subdirectory(sim ${CMAKE_CURRENT_BINARY_DIR}/sim)
endif()

foreach(name fumanoid_mjcf stand_sway_demo walk_demo walk_experiments motion_experiments push_experiments)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE legkit_sim legkit_warnings)
endforeach()
