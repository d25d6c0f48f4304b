# Default tests (short) and long tests (LABELS long) of the shallow stage.
add_executable(shallow_tests
  test_flux.cpp
  test_well_balanced.cpp
  test_dam_break.cpp
  test_friction.cpp
  test_convergence.cpp
  test_similarity.cpp
  test_uniform_flow.cpp
  test_obstacle.cpp
  test_hard_cases.cpp
  test_imex.cpp
  test_scene.cpp
)
target_link_libraries(shallow_tests PRIVATE wallforce_shallow GTest::gtest_main)
gtest_discover_tests(shallow_tests TEST_FILTER "-*Long*" PROPERTIES LABELS shallow)
