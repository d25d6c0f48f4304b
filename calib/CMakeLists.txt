add_library(wallforce_calib INTERFACE)
target_include_directories(wallforce_calib INTERFACE ${PROJECT_SOURCE_DIR})
