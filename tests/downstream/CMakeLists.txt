# A project outside trike's build that uses the installed package, as a
# researcher's own simulation would:
#   cmake -S tests/downstream -B build-downstream -DCMAKE_PREFIX_PATH=<trike's install prefix>
# It needs the model and controller components only, hence Eigen alone.
cmake_minimum_required(VERSION 3.21)
project(trike_downstream LANGUAGES CXX)

find_package(trike 0.1 REQUIRED COMPONENTS model controller)

add_executable(fig5_1a_exact_loop fig5_1a_exact_loop.cpp)
target_compile_features(fig5_1a_exact_loop PRIVATE cxx_std_20)
target_link_libraries(fig5_1a_exact_loop PRIVATE trike::controller trike::model)
