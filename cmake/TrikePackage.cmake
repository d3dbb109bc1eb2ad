# trike as an installable CMake package: the trike::<component> targets, their
# headers under <prefix>/include/trike/, and trikeConfig.cmake.
#
# Install layout. The headers include each other by area ("model/x.hpp",
# "controller/x.hpp", "bullet_world/x.hpp"), so each area's headers go to
# include/trike/<area>/ and an installed target puts both include/ and
# include/trike/ on its users' include path: a consumer writes
# <trike/model/exact_plant.hpp>, and that header's own "controller/..."
# include resolves through include/trike/. Headers are installed per area by
# pattern, not listed, so a header moved between areas needs no edit here.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(TRIKE_INSTALL_CMAKEDIR "${CMAKE_INSTALL_LIBDIR}/cmake/trike"
    CACHE STRING "Where cmake --install puts trikeConfig.cmake, relative to the install prefix")

# trike_package_library(<target> <component>): the library <target> becomes
# trike::<component> (an ALIAS in this build, an exported target once
# installed), with the include directories above and the headers of the
# calling directory installed as include/trike/<that directory's name>/.
# Every library of trike's is one: the export needs each library another
# links, and the configure stops, naming it, when one is missing.
function(trike_package_library target component)
  add_library(trike::${component} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${component})
  get_filename_component(area "${CMAKE_CURRENT_SOURCE_DIR}" NAME)
  # In the build tree: src/ for "model/...", the repository root for the
  # top-level "controller/..." and "bullet_world/..." areas, and
  # <build>/include/trike/<area>, a link to the area, for <trike/...> in a
  # project that embeds trike with add_subdirectory.
  get_property(areas_done GLOBAL PROPERTY TRIKE_PACKAGE_HEADER_AREAS)
  if(NOT area IN_LIST areas_done)  # once per directory, however many libraries it holds
    file(MAKE_DIRECTORY "${PROJECT_BINARY_DIR}/include/trike")
    file(CREATE_LINK "${CMAKE_CURRENT_SOURCE_DIR}" "${PROJECT_BINARY_DIR}/include/trike/${area}" SYMBOLIC)
    install(DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}/" DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/trike/${area}"
            FILES_MATCHING PATTERN "*.hpp")
    set_property(GLOBAL APPEND PROPERTY TRIKE_PACKAGE_HEADER_AREAS ${area})
  endif()
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src> $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
    $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/trike>)
  install(TARGETS ${target} EXPORT trikeTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
          RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  set_property(GLOBAL APPEND PROPERTY TRIKE_PACKAGE_COMPONENTS ${component})
  set_property(GLOBAL PROPERTY TRIKE_PACKAGE_TARGET_${component} ${target})
endfunction()

# trike_write_package_config(): after every trike_package_library call.
# Reads each component's link line (private entries too: the libraries are
# static, so a consumer links them) and writes into trikeConfig.cmake which
# other components and which external packages each one needs. An external
# target the config does not know how to find stops the configure here,
# rather than in a consumer's build.
function(trike_write_package_config)
  get_property(components GLOBAL PROPERTY TRIKE_PACKAGE_COMPONENTS)
  set(targets "")
  foreach(c ${components})
    get_property(t GLOBAL PROPERTY TRIKE_PACKAGE_TARGET_${c})
    list(APPEND targets ${t})
  endforeach()

  set(known_externals Eigen3::Eigen nlohmann_json::nlohmann_json Threads::Threads PNG::PNG)
  set(component_lines "")
  set(pkg_prefixes "")
  foreach(c ${components})
    get_property(t GLOBAL PROPERTY TRIKE_PACKAGE_TARGET_${c})
    get_target_property(links ${t} LINK_LIBRARIES)
    set(deps "")
    set(externals "")
    foreach(item ${links})
      if(item MATCHES "^\\$<BUILD_INTERFACE:")
        continue()  # build-only (warnings, sanitizers)
      endif()
      list(FIND targets "${item}" index)
      if(index LESS 0 AND item MATCHES "^trike::(.+)$")
        list(FIND components "${CMAKE_MATCH_1}" index)
      endif()
      if(index GREATER_EQUAL 0)
        list(GET components ${index} dep_component)
        list(APPEND deps ${dep_component})
      elseif(item IN_LIST known_externals)
        list(APPEND externals ${item})
      elseif(item MATCHES "^PkgConfig::(.+)$")
        set(prefix "${CMAKE_MATCH_1}")
        if(NOT ${prefix}_MODULE_NAME)
          message(FATAL_ERROR "trike::${c} links ${item}, but no pkg-config module name was recorded for it")
        endif()
        list(APPEND externals ${item})
        list(APPEND pkg_prefixes ${prefix})
      elseif(TARGET ${item} AND NOT item MATCHES "::")
        message(FATAL_ERROR "trike::${c} links ${item}, a library of this build that is not in the package: "
                            "add trike_package_library(${item} <component>) beside its add_library")
      else()
        message(FATAL_ERROR "trike::${c} links '${item}', which cmake/TrikePackage.cmake does not know how to find "
                            "in a consumer: add it to trikeConfig.cmake.in and to known_externals")
      endif()
    endforeach()
    list(REMOVE_DUPLICATES deps)
    list(REMOVE_DUPLICATES externals)
    string(APPEND component_lines "set(_trike_deps_${c} \"${deps}\")\nset(_trike_externals_${c} \"${externals}\")\n")
  endforeach()
  list(REMOVE_DUPLICATES pkg_prefixes)
  set(pkg_lines "")
  foreach(prefix ${pkg_prefixes})
    string(APPEND pkg_lines "set(_trike_pkg_module_${prefix} \"${${prefix}_MODULE_NAME}\")\n")
  endforeach()

  set(TRIKE_PACKAGE_COMPONENTS "${components}")
  set(TRIKE_PACKAGE_COMPONENT_LINES "${component_lines}")
  set(TRIKE_PACKAGE_PKG_LINES "${pkg_lines}")
  configure_package_config_file("${PROJECT_SOURCE_DIR}/cmake/trikeConfig.cmake.in"
                                "${PROJECT_BINARY_DIR}/trikeConfig.cmake"
                                INSTALL_DESTINATION "${TRIKE_INSTALL_CMAKEDIR}")
  # 0.x: a minor version may break the API, so only the same minor version is compatible.
  write_basic_package_version_file("${PROJECT_BINARY_DIR}/trikeConfigVersion.cmake"
                                   VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
  install(EXPORT trikeTargets NAMESPACE trike:: DESTINATION "${TRIKE_INSTALL_CMAKEDIR}")
  install(FILES "${PROJECT_BINARY_DIR}/trikeConfig.cmake" "${PROJECT_BINARY_DIR}/trikeConfigVersion.cmake"
          DESTINATION "${TRIKE_INSTALL_CMAKEDIR}")
endfunction()
