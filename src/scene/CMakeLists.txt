# Scene files: the loader (toml++) and the checks of a scene.
add_library(trike_scene
  scene_loader.cpp
)
target_include_directories(trike_scene PUBLIC ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR})
target_link_libraries(trike_scene PUBLIC trike_model PRIVATE PkgConfig::TOMLPP trike_warnings)
