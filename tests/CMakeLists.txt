find_package(GTest REQUIRED)
include(GoogleTest)

# trike_add_test(NAME SOURCES... LIBS ...): one GoogleTest executable, its
# tests discovered into ctest. TRIKE_SOURCE_DIR lets tests find scenes/.
function(trike_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest_main trike_warnings)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE TRIKE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             TRIKE_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

# One line per test executable, grouped by area.
trike_add_test(model_test SOURCES model_test.cpp LIBS trike_model)
trike_add_test(controller_test SOURCES controller_test.cpp LIBS trike_controller)
trike_add_test(force_rescaling_test SOURCES force_rescaling_test.cpp LIBS trike_controller)
trike_add_test(thesis_loop_test SOURCES thesis_loop_test.cpp LIBS trike_controller)
trike_add_test(reference_dynamics_test SOURCES reference_dynamics_test.cpp LIBS trike_model)
trike_add_test(feasible_accel_test SOURCES feasible_accel_test.cpp LIBS trike_model)
trike_add_test(exact_plant_test SOURCES exact_plant_test.cpp LIBS trike_controller)
trike_add_test(scene_test SOURCES scene_test.cpp LIBS trike_scene trike_recording)
trike_add_test(runner_test SOURCES runner_test.cpp LIBS trike_recording trike_runner)
# Every registered plant through one contract (advances, finite, typed
# outputs, bit-identical after reset, its scene table read back).
trike_add_test(plant_contract_test SOURCES plant_contract_test.cpp LIBS trike_recording trike_runner trike_scene)

# The layering (ARCHITECTURE.md): no include runs from a lower layer to a
# higher one; the checker first proves itself on planted trees.
find_package(Python3 COMPONENTS Interpreter QUIET)
add_test(NAME layering_check
         COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/check_layers.py --self-test --root ${PROJECT_SOURCE_DIR})

# The installed package consumed by tests/downstream (a separate CMake
# project): cmake --install into a temporary prefix, find_package(trike
# COMPONENTS model controller), the thesis controller on the exact plant in
# the consumer's own loop, checked against `trike run` when the executable
# is built; then every installed component linked into one program.
if(TARGET trike)
  set(trike_downstream_reference $<TARGET_FILE:trike>)
else()
  set(trike_downstream_reference "")
endif()
# Not in a sanitizer or fuzzing build: instrumented libraries need an
# instrumented consumer, and the plain build checks the package.
if(NOT TRIKE_SANITIZE AND NOT TRIKE_FUZZ_ENABLED)
  add_test(NAME downstream_consumer
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/downstream/check.sh ${PROJECT_BINARY_DIR}
                   "${trike_downstream_reference}")
  set_tests_properties(downstream_consumer PROPERTIES TIMEOUT 300)
endif()

# Everything below needs Bullet, the renderer or the trike executable.
if(NOT (TRIKE_WITH_BULLET AND TRIKE_WITH_RENDER))
  message(STATUS "TRIKE_WITH_BULLET or TRIKE_WITH_RENDER is OFF: only the model, controller, scene, runner and "
                 "downstream tests are built, and no benchmarks")
  return()
endif()

trike_add_test(geometry_test SOURCES geometry_test.cpp LIBS trike_geometry PkgConfig::BULLET)
trike_add_test(bullet_test SOURCES bullet_test.cpp LIBS trike_bullet trike_runner)
trike_add_test(bullet_ray_test SOURCES bullet_ray_test.cpp LIBS trike_bullet trike_runner)
trike_add_test(bullet_shapes_test SOURCES bullet_shapes_test.cpp LIBS trike_bullet)
trike_add_test(obstacle_ray_world_test SOURCES obstacle_ray_world_test.cpp LIBS trike_bullet)
trike_add_test(bullet_block_b_test SOURCES bullet_block_b_test.cpp LIBS trike_bullet trike_runner)
trike_add_test(bullet_replay_test SOURCES bullet_replay_test.cpp LIBS trike_recording trike_runner trike_scene)
trike_add_test(render_test SOURCES render_test.cpp LIBS trike_render nlohmann_json::nlohmann_json)
trike_add_test(actuator_limits_test SOURCES actuator_limits_test.cpp LIBS trike_runner trike_scene trike_recording)
trike_add_test(cli_test SOURCES cli_test.cpp LIBS trike_recording trike_runner)
target_compile_definitions(cli_test PRIVATE TRIKE_EXECUTABLE="$<TARGET_FILE:trike>")
add_dependencies(cli_test trike)
trike_add_test(bullet_compare_test SOURCES bullet_compare_test.cpp LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(bullet_compare_test PRIVATE TRIKE_EXECUTABLE="$<TARGET_FILE:trike>")
add_dependencies(bullet_compare_test trike)
trike_add_test(batch_test SOURCES batch_test.cpp LIBS trike_batch)
add_dependencies(batch_test trike)  # its CLI tests run the trike binary
trike_add_test(bad_input_test SOURCES bad_input_test.cpp LIBS PkgConfig::TOMLPP)
target_compile_definitions(bad_input_test PRIVATE TRIKE_EXECUTABLE="$<TARGET_FILE:trike>")
add_dependencies(bad_input_test trike)
# The cases are listed when the binary is built (gtest_discover_tests), so an
# edit of the case file rebuilds it and lists them again.
set_property(SOURCE bad_input_test.cpp APPEND PROPERTY OBJECT_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bad_inputs.toml)
trike_add_test(output_safety_test SOURCES output_safety_test.cpp)
target_compile_definitions(output_safety_test PRIVATE TRIKE_EXECUTABLE="$<TARGET_FILE:trike>")
add_dependencies(output_safety_test trike)
trike_add_test(numerical_fault_test SOURCES numerical_fault_test.cpp LIBS trike_recording trike_runner)
trike_add_test(thesis_scenes_test SOURCES thesis_scenes_test.cpp LIBS trike_recording trike_runner trike_scene)
trike_add_test(export_test SOURCES export_test.cpp LIBS trike_export trike_bullet trike_runner trike_scene)

# Every scene exported by the binary and read by an independent reader:
# check_urdf (Debian's liburdfdom-tools) for the URDF, MuJoCo for the MJCF
# (below). A reader absent at configure time makes the test "Skipped", with
# the reason in its output.
find_program(TRIKE_CHECK_URDF check_urdf)
if(NOT TRIKE_CHECK_URDF)
  message(WARNING "check_urdf (liburdfdom-tools) not found: the URDF check is skipped (tools/install-deps.sh installs it)")
  set(TRIKE_CHECK_URDF "")
endif()
add_test(NAME export_urdf_check_urdf
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/export_check.sh urdf $<TARGET_FILE:trike> "${TRIKE_CHECK_URDF}")
set_tests_properties(export_urdf_check_urdf PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120)

# MuJoCo (libmujoco-dev) is a test-only dependency: the exported MJCF is
# loaded and driven there. Without it the checks are a skipped test that
# says why, never a silent pass. Found by header and library rather than by
# Debian's mujocoConfig.cmake, whose target names a libqhull_r include
# directory that libmujoco-dev does not install.
find_path(TRIKE_MUJOCO_INCLUDE_DIR mujoco/mujoco.h)
find_library(TRIKE_MUJOCO_LIBRARY mujoco)
if(TRIKE_MUJOCO_INCLUDE_DIR AND TRIKE_MUJOCO_LIBRARY)
  file(STRINGS "${TRIKE_MUJOCO_INCLUDE_DIR}/mujoco/mujoco.h" mujoco_version_line REGEX "#define mjVERSION_HEADER")
  string(REGEX MATCH "[0-9]+" TRIKE_MUJOCO_VERSION "${mujoco_version_line}")
  add_library(trike_mujoco_lib INTERFACE)
  target_include_directories(trike_mujoco_lib SYSTEM INTERFACE ${TRIKE_MUJOCO_INCLUDE_DIR})
  target_link_libraries(trike_mujoco_lib INTERFACE ${TRIKE_MUJOCO_LIBRARY})
  message(STATUS "MuJoCo (header version ${TRIKE_MUJOCO_VERSION}) found: building the MuJoCo cross-checks (tests/mujoco)")
  add_subdirectory(mujoco)
else()
  message(WARNING "MuJoCo (libmujoco-dev) not found: the MuJoCo cross-checks are skipped (tools/install-deps.sh installs it)")
  add_test(NAME mujoco_cross_checks COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/export_check.sh mjcf $<TARGET_FILE:trike> "")
  set_tests_properties(mujoco_cross_checks PROPERTIES SKIP_RETURN_CODE 77)
endif()

# After MuJoCo's detection: the Bullet benchmark steps the exported MJCF too.
if(TRIKE_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

# The Python module's tests (tests/python, pytest): against the trike binary's
# runs of the same scenes. Skipped, saying why, when the interpreter lacks
# pytest or NumPy.
if(TRIKE_PYTHON_ENABLED)
  add_test(NAME python_tests COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/python/run_pytest.py)
  set_tests_properties(python_tests PROPERTIES
    SKIP_RETURN_CODE 77 TIMEOUT 300
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;TRIKE_EXECUTABLE=$<TARGET_FILE:trike>;TRIKE_SOURCE_DIR=${PROJECT_SOURCE_DIR};PYTHONDONTWRITEBYTECODE=1")
  # The package installed into a fresh venv by cmake --install (about 3 s).
  add_test(NAME python_install_venv
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/python/install_check.sh ${Python3_EXECUTABLE} ${PROJECT_BINARY_DIR}
                   ${PROJECT_SOURCE_DIR}/scenes/fig5_1a.toml)
  set_tests_properties(python_install_venv PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120)
endif()
