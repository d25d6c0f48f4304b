# control_volume: the momentum balance of the control volume in front of the wall (Eqs. 9-16) and the
# analytic model built on it with both of the paper's closures (Eqs. 17-24, H != h1). The one place
# where Eqs. 12-16 are written: shallow/ and the comparator call it.
add_library(wallforce_control_volume momentum_balance.cpp wall_force_closure.cpp wall_force_model.cpp
  influence_zone_fit.cpp wall_free_inflow.cpp)
target_include_directories(wallforce_control_volume PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(wallforce_control_volume PUBLIC wallforce_calib wallforce_core PRIVATE fmt::fmt)
