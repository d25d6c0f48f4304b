add_library(wallforce_shallow
  solver.cpp
  numerics_parameters.cpp
  steady_profile_cvode.cpp
  steady_profile_jump.cpp
  hydraulic_jump.cpp
  wall_force.cpp
  imex_arkode.cpp
  scene.cpp
  verification.cpp
)
target_include_directories(wallforce_shallow PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(wallforce_shallow
  PUBLIC wallforce_calib wallforce_control_volume wallforce_core
  PRIVATE SUNDIALS::cvode_shared SUNDIALS::arkode_shared SUNDIALS::sunlinsolspgmr_shared SUNDIALS::nvecserial_shared SUNDIALS::sunmatrixdense_shared
          SUNDIALS::sunlinsoldense_shared)

# Throughput / work-precision figures (plain timers, no Google Benchmark needed; prints markdown). Not a test.
if(WALLFORCE_BENCHMARKS)
  add_executable(shallow_benchmark bench/shallow_benchmark.cpp)
  target_link_libraries(shallow_benchmark PRIVATE wallforce_shallow)
endif()
