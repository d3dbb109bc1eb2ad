# libFuzzer harnesses of the text inputs (scene, sweep, command file, and the
# run directory that trike render reads).
# Built only with -DTRIKE_FUZZ=ON and clang; the tree is then compiled with
# -fsanitize=fuzzer-no-link,address,undefined (top-level CMakeLists.txt) so
# that libFuzzer sees coverage inside the parsers. Run by tools/fuzz.sh.
# Each harness compiles only the sources of the parser it drives (none of
# the dynamics, Bullet or the renderer's GL code; the planar geometry the
# scene checks use is linked), which keeps CI's fuzz build short.

set(src ${PROJECT_SOURCE_DIR}/src)
function(trike_add_fuzzer name)
  cmake_parse_arguments(F "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${name}.cpp ${F_SOURCES})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ${F_LIBS} Eigen3::Eigen trike_warnings)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_compile_definitions(${name} PRIVATE TRIKE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endfunction()

trike_add_fuzzer(scene_fuzzer
  SOURCES ${src}/scene/scene_loader.cpp ${src}/model/tricycle_params.cpp
  LIBS trike_geometry PkgConfig::TOMLPP)
trike_add_fuzzer(command_fuzzer SOURCES ${src}/runner/command_file.cpp)
# A sweep's runs are planned as scene.toml text, which names each plant's
# table through the plant registry: this one links the libraries.
trike_add_fuzzer(sweep_fuzzer
  SOURCES ${src}/batch/batch_plan.cpp ${src}/batch/random_obstacles.cpp
  LIBS trike_recording trike_scene PkgConfig::TOMLPP)
trike_add_fuzzer(render_fuzzer
  SOURCES ${src}/render/run_data.cpp ${src}/scene/scene_loader.cpp ${src}/model/tricycle_params.cpp
  LIBS trike_geometry PkgConfig::TOMLPP nlohmann_json::nlohmann_json)
