find_package(benchmark REQUIRED)

# Exact analytic plant and reference dynamics: cost per control period and per evaluation.
# Beside them, the thesis loop in C, single precision, with the printed
# loop's arithmetic (thesis_loop_c_baseline.c): the baseline of the thesis
# loop's ratio, compiled at -O2 whatever the build type.
add_library(trike_bench_thesis_loop_c STATIC thesis_loop_c_baseline.c)
target_compile_options(trike_bench_thesis_loop_c PRIVATE -O2)
target_link_libraries(trike_bench_thesis_loop_c PRIVATE trike_warnings m)
# The same source with double variables: the cost of precision alone.
add_library(trike_bench_thesis_loop_c_double STATIC thesis_loop_c_baseline.c)
target_compile_definitions(trike_bench_thesis_loop_c_double PRIVATE THESIS_C_LOOP_DOUBLE=1)
target_compile_options(trike_bench_thesis_loop_c_double PRIVATE -O2)
target_link_libraries(trike_bench_thesis_loop_c_double PRIVATE trike_warnings m)
add_executable(trike_bench_model model_bench.cpp)
target_link_libraries(trike_bench_model PRIVATE trike_controller trike_bench_thesis_loop_c
                      trike_bench_thesis_loop_c_double benchmark::benchmark trike_warnings)

# Bullet plant: bare physics step vs closed loop, cost per ray; and one
# MuJoCo step of the exported MJCF beside Bullet's (skipped, saying why,
# when MuJoCo was not found).
add_executable(trike_bench_bullet bullet_bench.cpp)
target_link_libraries(trike_bench_bullet PRIVATE trike_bullet trike_runner trike_recording benchmark::benchmark trike_warnings)
if(TARGET trike_mujoco_support)
  target_link_libraries(trike_bench_bullet PRIVATE trike_mujoco_support)
  target_compile_definitions(trike_bench_bullet PRIVATE TRIKE_HAVE_MUJOCO=1)
endif()

# Offscreen rendering: top and chase frames per second, 90 s run to MP4.
add_executable(trike_bench_render render_bench.cpp)
target_include_directories(trike_bench_render PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(trike_bench_render PRIVATE trike_render nlohmann_json::nlohmann_json benchmark::benchmark trike_warnings)
