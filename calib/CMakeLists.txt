# calib: rheology laws (Eqs. 1-3, 6, h_stop), the rheology a continuum model consumes, and its file.
add_library(wallforce_calib rheology.cpp rheology_file.cpp rheology_uncertainty.cpp nonuniform_friction.cpp
  least_squares_fit.cpp rheology_fits.cpp rheology_calibration.cpp fit_file.cpp wall_sweep_file.cpp closure_fits.cpp
  closure_file.cpp)
target_include_directories(wallforce_calib PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(wallforce_calib PUBLIC wallforce_core fmt::fmt Eigen3::Eigen PRIVATE GSL::gsl)
