# Both are CPU-bound (cmake --install, a compile, cpack's strip and compression, a fleet); their TIMEOUT is a hang
# bound far above what a loaded machine needs (docs/testing.md, the hunts). Both run a Cyclone DDS fleet, so both hold
# the dds lock; domains 224 and 226.
# The installed tree as another project sees it (cmake/install.cmake): cmake --install into a staging folder,
# examples/own_loop built against it with find_package(row) and run, in-process and over Cyclone DDS.
if(ROW_WITH_CYCLONEDDS)
  add_test(NAME install.own_loop_builds_and_runs_from_the_installed_tree
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install_example.sh ${CMAKE_COMMAND} ${PROJECT_BINARY_DIR}
                   ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/scripts/netns-run 224)
  set_tests_properties(install.own_loop_builds_and_runs_from_the_installed_tree PROPERTIES
                       LABELS "install;cyclonedds" TIMEOUT 1500 RESOURCE_LOCK dds)
endif()
# The .deb (cpack -G DEB) as a machine that installs it sees it: its row, from the unpacked tree, runs the default
# fleet.
if(ROW_WITH_CYCLONEDDS)
  find_program(ROW_DPKG_DEB dpkg-deb)
  if(ROW_DPKG_DEB)
    add_test(NAME install.deb_runs_the_default_fleet
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/deb_runs_fleet.sh ${CMAKE_CPACK_COMMAND} ${PROJECT_BINARY_DIR}
                     ${PROJECT_SOURCE_DIR}/scripts/netns-run 226)
    set_tests_properties(install.deb_runs_the_default_fleet PROPERTIES LABELS "install;cyclonedds;fleet" TIMEOUT 1500
                         RESOURCE_LOCK dds)
  endif()
endif()
