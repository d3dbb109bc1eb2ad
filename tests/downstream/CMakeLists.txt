# A project outside trike's build that uses the installed package, as a
# researcher's own simulation would:
#   cmake -S tests/downstream -B build-downstream -DCMAKE_PREFIX_PATH=<trike's install prefix>
# By default it needs the model and controller components only, hence Eigen
# alone. With -DTRIKE_DOWNSTREAM_EVERY_COMPONENT=ON it asks for every
# installed component (their dependencies found as any consumer finds them)
# and links them all into a second program that checks fig5_1a.hpp against
# the scene file.
cmake_minimum_required(VERSION 3.21)
project(trike_downstream LANGUAGES CXX)

option(TRIKE_DOWNSTREAM_EVERY_COMPONENT "Also link every installed trike component (fig5_1a_scene_check)" OFF)
if(TRIKE_DOWNSTREAM_EVERY_COMPONENT)
  find_package(trike 0.1 REQUIRED)
else()
  find_package(trike 0.1 REQUIRED COMPONENTS model controller)
endif()

add_executable(fig5_1a_exact_loop fig5_1a_exact_loop.cpp)
target_compile_features(fig5_1a_exact_loop PRIVATE cxx_std_20)
target_link_libraries(fig5_1a_exact_loop PRIVATE trike::controller trike::model)

if(TRIKE_DOWNSTREAM_EVERY_COMPONENT)
  add_executable(fig5_1a_scene_check fig5_1a_scene_check.cpp)
  target_compile_features(fig5_1a_scene_check PRIVATE cxx_std_20)
  list(TRANSFORM trike_INSTALLED_COMPONENTS PREPEND trike:: OUTPUT_VARIABLE trike_every_target)
  target_link_libraries(fig5_1a_scene_check PRIVATE ${trike_every_target})
endif()
