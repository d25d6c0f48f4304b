# The cross-validation suite. Labels: unit (fast, also run under ASan/UBSan), cli (the built tool,
# example scenes and their expected figures), long (validation runs, not in the default suite).
include(GoogleTest)

function(wallforce_unit_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE wallforce_src GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE WALLFORCE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
endfunction()

wallforce_unit_test(test_base base/test_scene_schema.cpp base/test_hdf5_file.cpp base/test_numerics.cpp)
wallforce_unit_test(test_calib calib/test_rheology.cpp calib/test_rheology_fits.cpp calib/test_rheology_calibration.cpp
                    calib/test_nonuniform_friction.cpp calib/test_closure_fits.cpp calib/test_closure_file.cpp)
wallforce_unit_test(test_control_volume control_volume/test_geometry.cpp control_volume/test_closure.cpp
                    control_volume/test_wall_force_model.cpp)
wallforce_unit_test(test_scene scene/test_wall_scene.cpp scene/test_closure_scene.cpp)
wallforce_unit_test(test_checkpoint checkpoint/test_chute_checkpoint_file.cpp checkpoint/test_wall_checkpoint_file.cpp)
wallforce_unit_test(test_compare compare/test_comparator.cpp)
wallforce_unit_test(test_report report/test_gnuplot_figure.cpp)

add_executable(test_cli cli/test_cli.cpp cli/test_examples.cpp cli/test_calibrate_closure.cpp)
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
