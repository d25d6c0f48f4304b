# core: what every stage shares, and no physics of any stage: the single HDF5 module, GSL root finding and
# interpolation, the scene-key schema (toml11), small statistics (block averages, steady-state test,
# quantiles, the Student quantile, least-squares polynomials), the
# inertial-number definition, atomic files, errors and provenance. It links no stage; every stage links it.
set(BUILD_INFO_CPP ${CMAKE_CURRENT_BINARY_DIR}/build_info.cpp)
add_custom_target(wallforce_build_info
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${BUILD_INFO_CPP}
          -DWALLFORCE_VERSION=${PROJECT_VERSION} -P ${CMAKE_CURRENT_SOURCE_DIR}/build_info.cmake
  BYPRODUCTS ${BUILD_INFO_CPP}
  COMMENT "Recording the git commit for provenance")
add_library(wallforce_core
  atomic_file.cpp folder_lock.cpp hdf5_file.cpp interrupt.cpp interpolation_1d.cpp provenance.cpp root_bracketed.cpp scene_schema.cpp statistics.cpp
  ${BUILD_INFO_CPP})
add_dependencies(wallforce_core wallforce_build_info)
target_include_directories(wallforce_core PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(wallforce_core SYSTEM PRIVATE ${HDF5_INCLUDE_DIRS})
find_package(Threads REQUIRED)
target_link_libraries(wallforce_core PUBLIC fmt::fmt Threads::Threads PRIVATE toml11::toml11 GSL::gsl Eigen3::Eigen ${HDF5_C_LIBRARIES})
