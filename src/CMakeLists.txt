# src: the application: scenes, runners, checkpoints, reports, the comparator and the wallforce command.
# The only folder that links every stage.

add_library(wallforce_src
  scene/scene_keys.cpp scene/control_volume_scene.cpp scene/shallow_scene.cpp scene/dem_scene.cpp scene/verification_scene.cpp sweep/slope_sweep.cpp runners/shallow_runner.cpp
  report/prediction_fields.cpp report/prediction_report.cpp report/gnuplot_figure.cpp report/sweep_output.cpp
  report/shallow_output.cpp compare/model_answer.cpp compare/bed_profile.cpp compare/model_comparison.cpp compare/dem_wall_data.cpp
  compare/prediction_band.cpp compare/validation_set.cpp compare/comparison_sweep.cpp scene/compare_scene.cpp
  report/comparison_output.cpp report/cross_validation_report.cpp report/hstop_output.cpp
  report/chute_output.cpp checkpoint/chute_checkpoint_file.cpp runners/chute_runner.cpp
  runners/calibration_sweep.cpp report/calibration_output.cpp report/particle_snapshot.cpp report/wall_output.cpp
  report/wall_sweep_output.cpp checkpoint/wall_checkpoint_file.cpp runners/wall_runner.cpp runners/wall_sweep.cpp runners/text_file.cpp
  compare/closure_force_comparison.cpp report/closure_output.cpp report/bed_profile_figures.cpp)
find_package(Threads REQUIRED)
target_link_libraries(wallforce_src PUBLIC wallforce_core wallforce_dem wallforce_calib wallforce_control_volume wallforce_shallow Threads::Threads PRIVATE nlohmann_json::nlohmann_json)

add_executable(wallforce cli/main.cpp cli/progress_line.cpp cli/predict_command.cpp cli/sweep_command.cpp
  cli/shallow_command.cpp cli/compare_command.cpp cli/dem_command.cpp cli/hstop_command.cpp cli/calibrate_command.cpp
  cli/keys_command.cpp cli/calibrate_closure_command.cpp cli/verify_command.cpp cli/wall_command.cpp)
target_link_libraries(wallforce PRIVATE wallforce_src CLI11::CLI11 nlohmann_json::nlohmann_json)
