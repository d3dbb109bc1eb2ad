# The Python module: `import trike` (python/trike/ with the extension
# trike._trike). Built into build/python, so that
#   PYTHONPATH=build/python python3 -c "import trike"
# works from the build tree; `cmake --install build --prefix VENV` puts the
# package into VENV's site-packages (TRIKE_PYTHON_INSTALL_DIR, relative to
# the prefix).
set(TRIKE_PYTHON_DIR ${PROJECT_BINARY_DIR}/python)
set(TRIKE_PYTHON_INSTALL_DIR "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/site-packages"
    CACHE STRING "Where cmake --install puts the trike package, relative to the install prefix")

# The libraries the extension links are linked into the trike binary too:
# one position-independent build of them serves both, so the module and the
# command run the same object code.
set_target_properties(trike_model trike_controller trike_scene trike_output_files trike_recording trike_bullet trike_runner trike_batch
                      PROPERTIES POSITION_INDEPENDENT_CODE ON)

pybind11_add_module(trike_python MODULE trike_module.cpp)
set_target_properties(trike_python PROPERTIES
  OUTPUT_NAME _trike
  LIBRARY_OUTPUT_DIRECTORY ${TRIKE_PYTHON_DIR}/trike)
target_link_libraries(trike_python PRIVATE trike_runner trike_recording trike_batch PkgConfig::TOMLPP nlohmann_json::nlohmann_json
                                           trike_warnings)

# The pure-Python part and the type stubs, copied next to the extension.
set(trike_python_files __init__.py __init__.pyi py.typed)
set(trike_python_copies "")
foreach(f ${trike_python_files})
  add_custom_command(OUTPUT ${TRIKE_PYTHON_DIR}/trike/${f}
                     COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/trike/${f}
                             ${TRIKE_PYTHON_DIR}/trike/${f}
                     DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/trike/${f})
  list(APPEND trike_python_copies ${TRIKE_PYTHON_DIR}/trike/${f})
endforeach()
add_custom_target(trike_python_files ALL DEPENDS ${trike_python_copies})
add_dependencies(trike_python trike_python_files)

install(TARGETS trike_python LIBRARY DESTINATION ${TRIKE_PYTHON_INSTALL_DIR}/trike COMPONENT python)
foreach(f ${trike_python_files})
  install(FILES trike/${f} DESTINATION ${TRIKE_PYTHON_INSTALL_DIR}/trike COMPONENT python)
endforeach()
