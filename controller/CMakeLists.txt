add_library(trike_controller
  force_rescaling.cpp
  repulsion.cpp
  thesis_controller.cpp
)
target_include_directories(trike_controller PUBLIC ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR})
target_link_libraries(trike_controller PUBLIC trike_model PRIVATE trike_warnings)
