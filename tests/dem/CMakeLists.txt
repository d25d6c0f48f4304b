# Default-suite DEM tests are short (seconds); long validations carry the ctest label "long".
# Run the default suite with `ctest -LE long`, the long validations with `ctest -L long`.
# OMP_WAIT_POLICY=PASSIVE: on a machine shared with other jobs, spinning OpenMP barriers lose whole scheduler
# time slices (the 2-thread tests ran 10x slower with the default active wait).
function(wallforce_dem_test name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE wallforce_dem GTest::gtest_main)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300 LABELS unit
                       ENVIRONMENT OMP_WAIT_POLICY=PASSIVE)
endfunction()

function(wallforce_dem_long_test name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE wallforce_dem fmt::fmt GTest::gtest_main)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 1800 LABELS long
                       ENVIRONMENT OMP_WAIT_POLICY=PASSIVE)
endfunction()

wallforce_dem_test(test_dem_contact_parameters)
wallforce_dem_test(test_dem_contact_law)
wallforce_dem_test(test_dem_neighbor_list)
wallforce_dem_test(test_dem_binary_collision)
wallforce_dem_test(test_dem_incline)
wallforce_dem_test(test_dem_energy)
wallforce_dem_test(test_dem_chute)
wallforce_dem_test(test_dem_slab_decomposition)
wallforce_dem_test(test_dem_rough_base)
wallforce_dem_long_test(test_dem_chute_long)
wallforce_dem_test(test_dem_lammps_import)
wallforce_dem_test(test_dem_lammps_wall_import)
# The LAMMPS cross-check and the script that stores its LAMMPS side for machines without LAMMPS.
add_library(lammps_cross_case STATIC lammps_cross_case.cpp)
target_include_directories(lammps_cross_case PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(lammps_cross_case PUBLIC wallforce_dem wallforce_core PRIVATE fmt::fmt)
add_executable(make_lammps_reference make_lammps_reference.cpp)
target_link_libraries(make_lammps_reference PRIVATE lammps_cross_case)
add_executable(test_dem_lammps_cross test_dem_lammps_cross.cpp)
target_link_libraries(test_dem_lammps_cross PRIVATE lammps_cross_case GTest::gtest_main)
target_compile_definitions(test_dem_lammps_cross PRIVATE WALLFORCE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_dem_lammps_cross DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 1800 LABELS long
                     ENVIRONMENT OMP_WAIT_POLICY=PASSIVE)
wallforce_dem_test(test_dem_hstop)
wallforce_dem_test(test_dem_wall)
wallforce_dem_test(test_dem_wall_measures)
wallforce_dem_test(test_dem_grid_fields)
wallforce_dem_long_test(test_dem_wall_long)
wallforce_dem_test(test_dem_wall_lammps_deck)
target_link_libraries(test_dem_wall_lammps_deck PRIVATE fmt::fmt)
wallforce_dem_long_test(test_dem_wall_lammps_long)
