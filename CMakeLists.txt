cmake_minimum_required(VERSION 3.20)
project(wallforce VERSION 0.1.0 LANGUAGES C CXX)

# One library per stage; data flows one way: core -> dem -> calib -> control_volume -> shallow -> src
# (the application). core holds no physics: the single HDF5 module, scene-key schema, statistics,
# provenance and errors that every stage shares. tests/layout checks that no stage reaches a later one.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(WALLFORCE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(WALLFORCE_BENCHMARKS "Build the benchmarks (Google Benchmark)" ON)
option(WALLFORCE_NATIVE_ARCH "Compile the DEM engine's hot loops for this machine (-march=native)" ON)

add_compile_options(-Wall -Wextra)
if(WALLFORCE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(GSL REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(SUNDIALS REQUIRED)
find_package(toml11 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(OpenMP)
find_package(GTest REQUIRED)
if(WALLFORCE_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()

add_subdirectory(core)
add_subdirectory(dem)
add_subdirectory(calib)
add_subdirectory(control_volume)
add_subdirectory(shallow)
add_subdirectory(src)

enable_testing()
add_subdirectory(tests)
