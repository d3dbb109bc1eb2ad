# Scene files: the loader (toml++) and the checks of a scene.
add_library(trike_scene
  scene_loader.cpp
)
trike_package_library(trike_scene scene)
target_link_libraries(trike_scene PUBLIC trike_model PRIVATE PkgConfig::TOMLPP $<BUILD_INTERFACE:trike_warnings>)
