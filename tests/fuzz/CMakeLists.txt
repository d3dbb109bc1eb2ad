# libFuzzer harnesses of the three text inputs (scene, sweep, command file).
# Built only with -DTRIKE_FUZZ=ON and clang; the whole tree is then compiled
# with -fsanitize=fuzzer-no-link,address,undefined (top-level CMakeLists.txt)
# so that libFuzzer sees coverage inside the parsers. Run by tools/fuzz.sh.
# Each harness compiles only the parser it drives and what that needs, so
# that the fuzz build does not pull in Bullet.

function(trike_add_fuzzer name)
  cmake_parse_arguments(F "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${name}.cpp ${F_SOURCES})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ${F_LIBS} trike_warnings)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_compile_definitions(${name} PRIVATE TRIKE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endfunction()

trike_add_fuzzer(scene_fuzzer LIBS trike_scene)
trike_add_fuzzer(command_fuzzer SOURCES ${PROJECT_SOURCE_DIR}/src/runner/command_file.cpp LIBS Eigen3::Eigen)
trike_add_fuzzer(sweep_fuzzer
  SOURCES ${PROJECT_SOURCE_DIR}/src/batch/batch_plan.cpp ${PROJECT_SOURCE_DIR}/src/batch/random_obstacles.cpp
  LIBS trike_scene trike_recording PkgConfig::TOMLPP)
