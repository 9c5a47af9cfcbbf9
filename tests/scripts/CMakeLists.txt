# The project's scripts that tests rely on: scripts/netns-run removes the namespaces a killed run left, and keeps
# ephemeral ports below the DDS ports in its namespace.
add_test(NAME scripts.netns_run_removes_stale_namespaces
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/netns_run_removes_stale.sh ${PROJECT_SOURCE_DIR}/scripts/netns-run)
set_tests_properties(scripts.netns_run_removes_stale_namespaces PROPERTIES LABELS core TIMEOUT 60)
add_test(NAME scripts.netns_run_keeps_ephemeral_ports_below_dds
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/netns_run_ephemeral_ports.sh ${PROJECT_SOURCE_DIR}/scripts/netns-run)
set_tests_properties(scripts.netns_run_keeps_ephemeral_ports_below_dds PROPERTIES LABELS core TIMEOUT 60)
