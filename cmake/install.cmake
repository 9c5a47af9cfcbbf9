# `cmake --install`: the libraries by component, their headers, the `row` command, and a package configuration
# that `find_package(row [COMPONENTS core transport fleet cli])` reads from another project (examples/ is one).
#
#   core       row::model, row::protocol, row::vehicle, row::faults, row::host, row::sim, row::io, row::core:
#              the sans-I/O core (needs Eigen)
#   transport  row::transport (and row::transport_base, the vendor adapters built: Cyclone DDS, Fast DDS)
#   fleet      row::scenario, row::trace, row::fleet, row::experiment, row::conform (need Protobuf)
#   cli        the `row` command (row::row)
#
# Each component is an export set of its own (rowCoreTargets.cmake, ...), so that a project that asks for the core
# alone needs Eigen alone. row_install_package(<components>) installs the ones the configuration built.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(ROW_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/row)

# row_install_component(<component> <export> <target>...): the targets under row::<name without row_>.
function(row_install_component component export)
  foreach(t IN LISTS ARGN)
    string(REGEX REPLACE "^row_" "" name ${t})
    set_target_properties(${t} PROPERTIES EXPORT_NAME ${name})
  endforeach()
  install(TARGETS ${ARGN} EXPORT ${export} COMPONENT ${component}
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
          RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
          INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(EXPORT ${export} NAMESPACE row:: DESTINATION ${ROW_INSTALL_CMAKEDIR} COMPONENT ${component})
endfunction()

function(row_install_package)
  set(ROW_COMPONENTS ${ARGN})
  row_install_component(core rowCoreTargets row_io row_model row_protocol row_vehicle row_faults row_host row_sim
                        row_core)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/row DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT core)
  if("transport" IN_LIST ROW_COMPONENTS)
    set(_transport row_transport_base row_transport)
    if(ROW_WITH_CYCLONEDDS)
      list(APPEND _transport row_transport_cyclonedds row_cyclonedds_wire)
    endif()
    if(ROW_WITH_FASTDDS)
      list(APPEND _transport row_transport_fastdds row_fastdds_wire)
    endif()
    row_install_component(transport rowTransportTargets ${_transport})
  endif()
  if("fleet" IN_LIST ROW_COMPONENTS)
    row_install_component(fleet rowFleetTargets row_scenario row_scenario_proto row_trace row_trace_proto row_fleet
                          row_experiment row_conform row_security)
  endif()
  if("cli" IN_LIST ROW_COMPONENTS)
    row_install_component(cli rowCliTargets row)
    install(DIRECTORY ${PROJECT_SOURCE_DIR}/config/ DESTINATION ${CMAKE_INSTALL_DATADIR}/row/config COMPONENT cli)
    install(DIRECTORY ${PROJECT_SOURCE_DIR}/scenarios/ DESTINATION ${CMAKE_INSTALL_DATADIR}/row/scenarios
            COMPONENT cli)
  endif()
  set(ROW_BUILT_CYCLONEDDS ${ROW_WITH_CYCLONEDDS})
  set(ROW_BUILT_FASTDDS ${ROW_WITH_FASTDDS})
  configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/rowConfig.cmake.in
                                ${PROJECT_BINARY_DIR}/rowConfig.cmake INSTALL_DESTINATION ${ROW_INSTALL_CMAKEDIR})
  write_basic_package_version_file(${PROJECT_BINARY_DIR}/rowConfigVersion.cmake VERSION ${PROJECT_VERSION}
                                   COMPATIBILITY SameMinorVersion)
  install(FILES ${PROJECT_BINARY_DIR}/rowConfig.cmake ${PROJECT_BINARY_DIR}/rowConfigVersion.cmake
          DESTINATION ${ROW_INSTALL_CMAKEDIR} COMPONENT core)
endfunction()

# `cpack -G DEB` in a build folder: one package, row, with every component this build installs, at /usr; its
# dependencies are the Debian packages of the shared libraries `row` links (dpkg-shlibdeps).
function(row_package_deb)
  set(CPACK_GENERATOR DEB)
  set(CPACK_PACKAGE_NAME row)
  set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
  set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
  set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
  set(CPACK_PACKAGE_CONTACT "row maintainers <row@localhost>")
  set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
  set(CPACK_DEBIAN_PACKAGE_SECTION science)
  set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
  set(CPACK_STRIP_FILES bin/row)
  include(CPack)
endfunction()
