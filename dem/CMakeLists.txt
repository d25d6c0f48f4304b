add_library(wallforce_dem
  contact_parameters.cpp
  neighbor_list.cpp
  dem_state_check.cpp
  dem_engine.cpp
  slab_decomposition.cpp
  binary_collision.cpp
  rough_base.cpp
  depth_profiles.cpp
  chute_scene.cpp
  lammps_deck.cpp
  lammps_dump.cpp
  hstop_scene.cpp
  grain_exchange.cpp
  wall/wall_config.cpp
  wall/wall_parameters.cpp
  wall/wall_runner.cpp
  wall/feed_periodic_cell.cpp
  wall/feed_reservoir.cpp
  wall/wall_replay.cpp
  wall/lammps_wall_frames.cpp
  wall/lammps_wall_deck.cpp
  wall/wall_measures.cpp
  wall/momentum_budget.cpp
  grid_fields.cpp
)
# The engine's hot loops (the pair kernels, the kick-drift, the list build) compiled for the build machine's
# vector units: about 15 % more throughput on one thread (docs/dem.md, Benchmark). -ffp-contract=off forbids
# fused multiply-adds, so every result stays bitwise that of the generic build (checked by the committed-data
# tests, which regenerate a wall run bit for bit). Only these two files, so that nothing else (Eigen's
# reductions with wider packets) can change its rounding.
if(WALLFORCE_NATIVE_ARCH)
  include(CheckCXXCompilerFlag)
  check_cxx_compiler_flag("-march=native" WALLFORCE_COMPILER_HAS_MARCH_NATIVE)
  if(WALLFORCE_COMPILER_HAS_MARCH_NATIVE)
    set_source_files_properties(dem_engine.cpp neighbor_list.cpp PROPERTIES
      COMPILE_OPTIONS "-march=native;-ffp-contract=off")
  endif()
endif()
target_include_directories(wallforce_dem PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(wallforce_dem PUBLIC Eigen3::Eigen wallforce_core PRIVATE fmt::fmt)
if(OpenMP_CXX_FOUND)
  target_link_libraries(wallforce_dem PUBLIC OpenMP::OpenMP_CXX)
endif()

add_executable(dem_benchmark bench/dem_benchmark.cpp)
target_link_libraries(dem_benchmark PRIVATE wallforce_dem CLI11::CLI11 fmt::fmt)
