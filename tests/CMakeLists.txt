# The cross-validation suite. Labels: unit (fast, also run under ASan/UBSan), cli (the built tool,
# example scenes and their expected figures), long (validation runs, not in the default suite).
include(GoogleTest)

function(wallforce_unit_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE wallforce_src GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE WALLFORCE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
endfunction()

wallforce_unit_test(test_core core/test_scene_schema.cpp core/test_hdf5_file.cpp core/test_numerics.cpp
                    core/test_parameter_table.cpp core/test_statistics.cpp)
wallforce_unit_test(test_calib calib/test_rheology.cpp calib/test_rheology_fits.cpp calib/test_rheology_calibration.cpp
                    calib/test_nonuniform_friction.cpp calib/test_closure_fits.cpp calib/test_closure_file.cpp)
wallforce_unit_test(test_control_volume control_volume/test_geometry.cpp control_volume/test_closure.cpp
                    control_volume/test_wall_force_model.cpp)
wallforce_unit_test(test_scene scene/test_control_volume_scene.cpp scene/test_closure_scene.cpp scene/test_dem_parameters.cpp)
wallforce_unit_test(test_checkpoint checkpoint/test_chute_checkpoint_file.cpp checkpoint/test_wall_checkpoint_file.cpp)
wallforce_unit_test(test_compare compare/test_comparator.cpp)
wallforce_unit_test(test_report report/test_gnuplot_figure.cpp)

add_executable(test_cli cli/test_cli.cpp cli/test_examples.cpp cli/test_calibrate_closure.cpp cli/test_damaged_files.cpp cli/test_interrupt.cpp)
target_include_directories(test_cli PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(test_cli PRIVATE wallforce_src toml11::toml11 nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(test_cli PRIVATE WALLFORCE_EXE="$<TARGET_FILE:wallforce>"
                           WALLFORCE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_cli wallforce)
gtest_discover_tests(test_cli PROPERTIES LABELS cli DISCOVERY_TIMEOUT 60)
# The LAMMPS path of `calibrate` with a live lmp (skipped without it): minutes, so label long.
add_executable(test_calibrate_lammps_long cli/test_calibrate_lammps_long.cpp)
target_include_directories(test_calibrate_lammps_long PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(test_calibrate_lammps_long PRIVATE wallforce_src nlohmann_json::nlohmann_json fmt::fmt GTest::gtest_main)
target_compile_definitions(test_calibrate_lammps_long PRIVATE WALLFORCE_EXE="$<TARGET_FILE:wallforce>"
                           WALLFORCE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_calibrate_lammps_long wallforce)
gtest_discover_tests(test_calibrate_lammps_long PROPERTIES LABELS long TIMEOUT 1800 DISCOVERY_TIMEOUT 60)

add_subdirectory(dem)
add_subdirectory(shallow)

# Layout: no stage includes or links a later one (docs/architecture.md). The second test runs the same
# check on a small tree with one back-edge of each kind and passes only when both are reported, so the
# check itself is shown able to fail.
set(LAYOUT_CHECK ${CMAKE_CURRENT_SOURCE_DIR}/layout/check_stage_links.cmake)
add_test(NAME Layout.StagesIncludeAndLinkOnlyEarlierStages COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${LAYOUT_CHECK})
set(LAYOUT_BAD_TREE ${CMAKE_CURRENT_BINARY_DIR}/layout_back_edge_tree)
file(WRITE ${LAYOUT_BAD_TREE}/core/ok.hpp "#pragma once\n")
file(WRITE ${LAYOUT_BAD_TREE}/dem/back_edge.cpp "#include \"core/ok.hpp\"\n#include \"calib/rheology.hpp\"\n")
file(WRITE ${LAYOUT_BAD_TREE}/calib/CMakeLists.txt "target_link_libraries(wallforce_calib PUBLIC wallforce_core\n  PRIVATE wallforce_shallow)\n")
add_test(NAME Layout.CheckReportsABackEdge COMMAND ${CMAKE_COMMAND} -DROOT=${LAYOUT_BAD_TREE} -P ${LAYOUT_CHECK})
set_tests_properties(Layout.CheckReportsABackEdge PROPERTIES
  PASS_REGULAR_EXPRESSION "dem/back_edge.cpp includes calib/rheology.hpp.*calib/CMakeLists.txt links wallforce_shallow")
set_tests_properties(Layout.StagesIncludeAndLinkOnlyEarlierStages Layout.CheckReportsABackEdge PROPERTIES LABELS unit)
