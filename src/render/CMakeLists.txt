# trike_render: offscreen figures and videos of recorded runs.
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)

add_library(trike_render
  offscreen_context.cpp
  osmesa_context.cpp
  gl_resources.cpp
  image.cpp
  font_atlas.cpp
  canvas2d.cpp
  painter2d.cpp
  run_data.cpp
  top_view.cpp
  chase_view.cpp
  video_writer.cpp
  renderer.cpp
)
trike_package_library(trike_render render)
target_link_libraries(trike_render
  PUBLIC Eigen3::Eigen trike_geometry
  PRIVATE trike_output_files PkgConfig::OSMESA PkgConfig::STB PNG::PNG nlohmann_json::nlohmann_json Threads::Threads
          $<BUILD_INTERFACE:trike_warnings>)
if(EGL_FOUND)
  target_sources(trike_render PRIVATE egl_context.cpp)
  target_compile_definitions(trike_render PUBLIC TRIKE_HAVE_EGL=1)
  target_link_libraries(trike_render PRIVATE PkgConfig::EGL)
endif()
