add_library(trike_controller
  force_rescaling.cpp
  repulsion.cpp
  thesis_controller.cpp
)
trike_package_library(trike_controller controller)
target_link_libraries(trike_controller PUBLIC trike_model PRIVATE $<BUILD_INTERFACE:trike_warnings>)
