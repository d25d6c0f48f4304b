# src: the foundation shared by every stage (base), the control-volume model, scenes, reports and the
# wallforce command.

# base: no physics. The single HDF5 module, GSL root finding and interpolation, the scene-key schema
# (toml11), atomic files and provenance.
set(BUILD_INFO_CPP ${CMAKE_CURRENT_BINARY_DIR}/build_info.cpp)
add_custom_target(wallforce_build_info
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${BUILD_INFO_CPP}
          -DWALLFORCE_VERSION=${PROJECT_VERSION} -P ${CMAKE_CURRENT_SOURCE_DIR}/base/build_info.cmake
  BYPRODUCTS ${BUILD_INFO_CPP}
  COMMENT "Recording the git commit for provenance")
add_library(wallforce_base
  base/atomic_file.cpp base/hdf5_file.cpp base/interpolation_1d.cpp base/provenance.cpp
  base/root_bracketed.cpp base/scene_schema.cpp ${BUILD_INFO_CPP})
add_dependencies(wallforce_base wallforce_build_info)
target_include_directories(wallforce_base PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(wallforce_base SYSTEM PRIVATE ${HDF5_INCLUDE_DIRS})
target_link_libraries(wallforce_base PUBLIC fmt::fmt PRIVATE toml11::toml11 GSL::gsl ${HDF5_C_LIBRARIES})

# The src stage: control-volume model, scenes, sweeps and reports.
add_library(wallforce_src
  control_volume/wall_force_closure.cpp control_volume/wall_force_model.cpp
  scene/scene_keys.cpp scene/wall_scene.cpp scene/shallow_scene.cpp scene/dem_scene.cpp scene/verification_scene.cpp sweep/slope_sweep.cpp runners/shallow_runner.cpp
  report/prediction_fields.cpp report/prediction_report.cpp report/gnuplot_figure.cpp report/sweep_output.cpp
  report/shallow_output.cpp compare/model_answer.cpp compare/model_comparison.cpp compare/dem_wall_data.cpp
  compare/prediction_band.cpp compare/validation_set.cpp compare/comparison_sweep.cpp scene/compare_scene.cpp
  report/comparison_output.cpp report/cross_validation_report.cpp report/hstop_output.cpp
  report/chute_output.cpp checkpoint/chute_checkpoint_file.cpp runners/chute_runner.cpp
  runners/calibration_sweep.cpp report/calibration_output.cpp report/particle_snapshot.cpp report/wall_output.cpp
  report/wall_sweep_output.cpp checkpoint/wall_checkpoint_file.cpp runners/wall_runner.cpp runners/wall_sweep.cpp
  compare/closure_force_comparison.cpp report/closure_output.cpp)
find_package(Threads REQUIRED)
target_link_libraries(wallforce_src PUBLIC wallforce_base wallforce_calib wallforce_shallow wallforce_dem Threads::Threads PRIVATE nlohmann_json::nlohmann_json)

add_executable(wallforce cli/main.cpp cli/progress_line.cpp cli/predict_command.cpp cli/sweep_command.cpp
  cli/shallow_command.cpp cli/compare_command.cpp cli/dem_command.cpp cli/hstop_command.cpp cli/calibrate_command.cpp
  cli/keys_command.cpp cli/calibrate_closure_command.cpp cli/verify_command.cpp cli/wall_command.cpp)
target_link_libraries(wallforce PRIVATE wallforce_src CLI11::CLI11 nlohmann_json::nlohmann_json)
