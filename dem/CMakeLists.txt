add_library(wallforce_dem
  contact_parameters.cpp
  neighbor_list.cpp
  dem_engine.cpp
  binary_collision.cpp
)
target_include_directories(wallforce_dem PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(wallforce_dem PUBLIC Eigen3::Eigen wallforce_calib PRIVATE fmt::fmt)
if(OpenMP_CXX_FOUND)
  target_link_libraries(wallforce_dem PUBLIC OpenMP::OpenMP_CXX)
endif()
