# MuJoCo cross-checks of the exported MJCF (built only when MuJoCo was found
# at configure time; tests/CMakeLists.txt registers a skipped test otherwise).
add_library(trike_mujoco_support STATIC mujoco_tricycle.cpp rolling_check.cpp)
target_include_directories(trike_mujoco_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(trike_mujoco_support PUBLIC TRIKE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(trike_mujoco_support PUBLIC trike_mujoco_lib trike_export trike_runner trike_bullet PRIVATE trike_warnings)

# JSON of the rolling checks on every plant, for tools/mujoco_table.py.
add_executable(trike_mujoco_check mujoco_check.cpp)
target_link_libraries(trike_mujoco_check PRIVATE trike_mujoco_support nlohmann_json::nlohmann_json trike_warnings)

trike_add_test(mujoco_test SOURCES mujoco_test.cpp LIBS trike_mujoco_support trike_scene)
add_test(NAME export_mjcf_loads_in_mujoco
         COMMAND bash ${PROJECT_SOURCE_DIR}/tests/export_check.sh mjcf $<TARGET_FILE:trike> $<TARGET_FILE:trike_mujoco_check>)
set_tests_properties(export_mjcf_loads_in_mujoco PROPERTIES TIMEOUT 120)
