add_library(trike_model
  tricycle_params.cpp
  kinematics.cpp
  thesis_dynamics.cpp
  thesis_plant.cpp
  reference_dynamics.cpp
  feasible_accel.cpp
  exact_plant.cpp
)
trike_package_library(trike_model model)
target_link_libraries(trike_model PUBLIC Eigen3::Eigen PRIVATE $<BUILD_INTERFACE:trike_warnings>)
