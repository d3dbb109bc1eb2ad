add_library(trike_model
  tricycle_params.cpp
  kinematics.cpp
  thesis_dynamics.cpp
  thesis_plant.cpp
  reference_dynamics.cpp
  feasible_accel.cpp
  exact_plant.cpp
)
target_include_directories(trike_model PUBLIC ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR})
target_link_libraries(trike_model PUBLIC Eigen3::Eigen PRIVATE trike_warnings)
