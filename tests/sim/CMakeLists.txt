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

# The model-file importer (tools/import), end to end: each model imported, the
# header compiled into legkit_import's check, FK and CoM against MuJoCo.
if(TARGET legkit_import)
  set(_models ${PROJECT_SOURCE_DIR}/examples/mujoco/models)
  set(_imported ${CMAKE_CURRENT_BINARY_DIR}/imported)
  file(MAKE_DIRECTORY ${_imported} ${_imported}/build)
  add_test(NAME import_op3 COMMAND legkit_import ${_models}/op3_nomesh.xml --ns op3_check --out ${_imported}/op3_check.hpp)
  add_test(NAME import_unitree_g1
           COMMAND legkit_import ${_models}/unitree_g1_nomesh.xml --ns unitree_g1 --notice-file ${_models}/unitree_g1.notice
                   --out ${_imported}/unitree_g1.hpp)
  add_test(NAME import_urdf COMMAND legkit_import ${CMAKE_CURRENT_SOURCE_DIR}/models/test_biped.urdf --ns test_biped
                                    --out ${_imported}/test_biped.hpp)
  add_test(NAME import_named_legs
           COMMAND legkit_import ${_models}/unitree_g1_nomesh.xml --ns g1_named --out ${_imported}/g1_named.hpp --trials 200
                   --left-leg left_hip_pitch_link:left_ankle_roll_link --right-leg right_hip_pitch_link:right_ankle_roll_link)
  # The committed G1 header is the importer's output, byte for byte.
  add_test(NAME import_unitree_g1_is_the_committed_header
           COMMAND ${CMAKE_COMMAND} -E compare_files ${_imported}/unitree_g1.hpp
                   ${PROJECT_SOURCE_DIR}/include/legkit/robots/unitree_g1.hpp)
  set_tests_properties(import_unitree_g1 PROPERTIES FIXTURES_SETUP g1_header)
  set_tests_properties(import_unitree_g1_is_the_committed_header PROPERTIES FIXTURES_REQUIRED g1_header)
  # Models legkit cannot express are refused, with the reason.
  foreach(_case ball coupled not_mirrored hand)
    add_test(NAME import_refuses_${_case}
             COMMAND legkit_import ${CMAKE_CURRENT_SOURCE_DIR}/models/refuse_${_case}.xml --ns refused --no-check
                     --out ${_imported}/refused_${_case}.hpp)
  endforeach()
  set_tests_properties(import_refuses_ball PROPERTIES PASS_REGULAR_EXPRESSION "refused: joint 'l_hip_pitch' is a ball")
  set_tests_properties(import_refuses_coupled PROPERTIES PASS_REGULAR_EXPRESSION "refused: joint equality")
  set_tests_properties(import_refuses_not_mirrored PROPERTIES PASS_REGULAR_EXPRESSION "refused: the legs are not mirror")
  set_tests_properties(import_refuses_hand PROPERTIES PASS_REGULAR_EXPRESSION "refused: limb 'l_arm' branches")
  # Robots nobody wrote by hand: seeded random bipeds (random_biped_mjcf.cpp),
  # one per leg family of ik/leg_ik.hpp (seed 5: hip X-Y-Z, ankle X-Y; 7:
  # X-Y-Z, Y-X; 9: Y-X-Z, Y-X; 17: Y-X-Z, X-Y; 6: Z-X-Y, Y-X; 11: Z-X-Y, X-Y),
  # with waists of 3, 0, 3, 2, 2, 3 joints, arms and heads; each written,
  # imported and checked: FK and CoM of every joint against MuJoCo, and the
  # generated LegIk, which must be recognised and meet 99.9 % of the targets.
  add_executable(random_biped_mjcf random_biped_mjcf.cpp)
  target_link_libraries(random_biped_mjcf PRIVATE Eigen3::Eigen legkit_warnings)
  target_compile_features(random_biped_mjcf PRIVATE cxx_std_20)
  set(_random_bipeds)
  foreach(_seed 5 7 9 17 6 11)
    add_test(NAME write_random_biped_${_seed} COMMAND random_biped_mjcf ${_seed} ${_imported}/random_biped_${_seed}.xml)
    add_test(NAME import_random_biped_${_seed}
             COMMAND legkit_import ${_imported}/random_biped_${_seed}.xml --ns random_biped_${_seed}
                     --out ${_imported}/random_biped_${_seed}.hpp)
    set_tests_properties(write_random_biped_${_seed} PROPERTIES FIXTURES_SETUP random_biped_${_seed})
    set_tests_properties(import_random_biped_${_seed} PROPERTIES FIXTURES_REQUIRED random_biped_${_seed}
                         FAIL_REGULAR_EXPRESSION "no closed-form family;fewer than 99.9 %")
    list(APPEND _random_bipeds write_random_biped_${_seed} import_random_biped_${_seed})
  endforeach()
  set_tests_properties(${_random_bipeds} import_op3 import_unitree_g1 import_urdf import_named_legs import_unitree_g1_is_the_committed_header
                       import_refuses_ball import_refuses_coupled import_refuses_not_mirrored import_refuses_hand
                       PROPERTIES LABELS sim TIMEOUT 300)

  # The OP3 imported at build time, for test_sim_import's comparison with robots/op3.hpp.
  add_custom_command(OUTPUT ${_imported}/build/op3_import.hpp
                     COMMAND legkit_import ${_models}/op3_nomesh.xml --ns op3_import --out ${_imported}/build/op3_import.hpp --no-check
                     DEPENDS legkit_import ${_models}/op3_nomesh.xml VERBATIM)
  target_sources(test_sim_import PRIVATE ${_imported}/build/op3_import.hpp)
  target_include_directories(test_sim_import PRIVATE ${_imported}/build)
endif()

# The offscreen recorder (issue 15), label `render`: exits 77 (skipped, with
# the reason) when no GL context can be made or the recorder was not built.
add_executable(test_render test_render.cpp)
target_link_libraries(test_render PRIVATE legkit_sim doctest::doctest legkit_warnings)
add_test(NAME test_render COMMAND test_render)
set_tests_properties(test_render PROPERTIES TIMEOUT 300 LABELS render SKIP_RETURN_CODE 77)
# A GL that cannot make a context (here: Mesa told to load a driver that does
# not exist) gives the skip with its reason, not a crash.
add_test(NAME test_render_without_gl COMMAND test_render)
set_tests_properties(test_render_without_gl PROPERTIES TIMEOUT 60 LABELS render ENVIRONMENT GALLIUM_DRIVER=legkit_no_such_driver
                     PASS_REGULAR_EXPRESSION "SKIPPED: no frame can be rendered here: ")
