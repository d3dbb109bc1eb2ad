cmake_minimum_required(VERSION 3.21)  # PROJECT_IS_TOP_LEVEL
project(trike VERSION 0.1 LANGUAGES CXX C)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "" FORCE)
endif()
# Asserts stay on in RelWithDebInfo.
string(REPLACE "-DNDEBUG" "" CMAKE_CXX_FLAGS_RELWITHDEBINFO "${CMAKE_CXX_FLAGS_RELWITHDEBINFO}")

option(TRIKE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(TRIKE_WERROR "Treat warnings as errors" OFF)
# Tests and benchmarks are built when trike is the top-level project, not
# when another project embeds it with add_subdirectory.
option(TRIKE_BUILD_TESTS "Build the test suite" ${PROJECT_IS_TOP_LEVEL})
option(TRIKE_BUILD_BENCHMARKS "Build the Google Benchmarks" ${PROJECT_IS_TOP_LEVEL})
# Without Bullet: no trike::bullet, no "bullet" plant and no raycast sensor.
# Without rendering: no trike::render and no trike executable (its render and
# compare commands draw). Both OFF, the model and controller need Eigen alone.
option(TRIKE_WITH_BULLET "Build the Bullet plant (trike::bullet; Bullet via pkg-config)" ON)
option(TRIKE_WITH_RENDER "Build the renderer (trike::render; OSMesa, libpng, stb) and the trike executable" ON)
option(TRIKE_FUZZ "Build the libFuzzer harnesses in tests/fuzz (clang only; tools/fuzz.sh)" OFF)

find_package(PkgConfig REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
pkg_check_modules(TOMLPP REQUIRED IMPORTED_TARGET tomlplusplus)
if(TRIKE_WITH_BULLET)
  pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
endif()
if(TRIKE_WITH_RENDER)
  pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
  pkg_check_modules(EGL IMPORTED_TARGET egl)
  find_package(PNG REQUIRED)
endif()

# The Python module (python/, `import trike`): built when pybind11 and a
# Python 3 with its development files are found (AUTO), or forced ON/OFF.
# -DPython3_EXECUTABLE=... picks the interpreter.
set(TRIKE_PYTHON AUTO CACHE STRING "Build the Python module: AUTO (when pybind11 is found), ON or OFF")
set_property(CACHE TRIKE_PYTHON PROPERTY STRINGS AUTO ON OFF)
set(TRIKE_PYTHON_ENABLED OFF)
if(NOT (TRIKE_WITH_BULLET AND TRIKE_WITH_RENDER))
  # Its tests run the trike executable, and its compare defaults to the Bullet plant.
  message(STATUS "Python module not built without Bullet or rendering")
elseif((TRIKE_SANITIZE OR TRIKE_FUZZ) AND TRIKE_PYTHON STREQUAL "AUTO")
  # A sanitized extension cannot be loaded by an interpreter built without the sanitizers.
  message(STATUS "Python module not built in a sanitizer or fuzzing build (TRIKE_PYTHON=AUTO)")
elseif(NOT TRIKE_PYTHON STREQUAL "OFF")
  find_package(Python3 COMPONENTS Interpreter Development.Module)
  if(Python3_FOUND)
    find_package(pybind11 2.6 CONFIG)
  endif()
  if(Python3_FOUND AND pybind11_FOUND)
    set(TRIKE_PYTHON_ENABLED ON)
    message(STATUS "Python module for ${Python3_EXECUTABLE} (${Python3_VERSION}), pybind11 ${pybind11_VERSION}")
    execute_process(COMMAND ${Python3_EXECUTABLE} -c "import numpy" RESULT_VARIABLE trike_numpy_missing
                    OUTPUT_QUIET ERROR_QUIET)
    if(trike_numpy_missing)
      message(WARNING "${Python3_EXECUTABLE} cannot import numpy, which the module needs at run time: its tests "
                      "will be skipped. Install python3-numpy, or configure with -DPython3_EXECUTABLE= an "
                      "interpreter that has it.")
    endif()
  elseif(TRIKE_PYTHON STREQUAL "ON")
    message(FATAL_ERROR "TRIKE_PYTHON=ON but pybind11 (pybind11-dev) or the Python 3 development files "
                        "(python3-dev) were not found; tools/install-deps.sh installs them")
  else()
    message(WARNING "pybind11 (pybind11-dev) or the Python 3 development files (python3-dev) not found: "
                    "the Python module is not built (tools/install-deps.sh installs them)")
  endif()
endif()

# Project-wide warnings and sanitizers, applied per target.
add_library(trike_warnings INTERFACE)
target_compile_options(trike_warnings INTERFACE -Wall -Wextra -Wpedantic)
if(TRIKE_WERROR)
  target_compile_options(trike_warnings INTERFACE -Werror)
endif()
if(TRIKE_SANITIZE)
  target_compile_options(trike_warnings INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(trike_warnings INTERFACE -fsanitize=address,undefined)
endif()

# Fuzzing: coverage and sanitizers on every target, so the harnesses see
# inside the parsers they drive.
set(TRIKE_FUZZ_ENABLED OFF)
if(TRIKE_FUZZ)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    set(TRIKE_FUZZ_ENABLED ON)
    add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                        -fno-omit-frame-pointer)
    add_link_options(-fsanitize=address,undefined)
  else()
    message(WARNING "TRIKE_FUZZ needs clang (CXX=clang++); the fuzzers are not built")
  endif()
endif()

include(cmake/TrikePackage.cmake)
add_subdirectory(src/model)
add_subdirectory(src/geometry)
add_subdirectory(controller)
add_subdirectory(src/scene)
if(TRIKE_WITH_BULLET)
  add_subdirectory(bullet_world)
else()
  # The scene holds the Bullet plant's settings in every build (a plain
  # struct without Bullet's headers): its header is installed regardless.
  install(FILES bullet_world/bullet_settings.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/trike/bullet_world)
endif()
add_subdirectory(src/runner)
add_subdirectory(src/recording)
if(TRIKE_WITH_RENDER)
  add_subdirectory(src/render)
endif()
add_subdirectory(src/batch)
add_subdirectory(src/export)
if(TRIKE_WITH_RENDER)
  add_subdirectory(src/cli)
endif()
trike_write_package_config()
if(TRIKE_PYTHON_ENABLED)
  add_subdirectory(python)
endif()

if(TRIKE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(TRIKE_FUZZ_ENABLED)
  add_subdirectory(tests/fuzz)
endif()
