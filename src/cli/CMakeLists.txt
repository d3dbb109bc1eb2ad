# The `trike` executable. A subcommand is one .cpp here (listed below) plus
# one registration line in main.cpp.
add_executable(trike
  main.cpp
  run_support.cpp
  run_command.cpp
  replay_command.cpp
  batch_command.cpp
  render_command.cpp
  compare_command.cpp
  export_command.cpp
)
target_include_directories(trike PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(trike PRIVATE trike_runner trike_recording trike_batch trike_render trike_export CLI11::CLI11 nlohmann_json::nlohmann_json trike_warnings)
install(TARGETS trike RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
