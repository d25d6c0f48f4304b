add_library(wallforce_shallow
  solver.cpp
)
target_include_directories(wallforce_shallow PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(wallforce_shallow PUBLIC wallforce_calib)
