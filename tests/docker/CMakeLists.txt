# The container files (docker/) checked without a container engine (docker/README.md): the runtime stage's packages
# against the machine's Debian and the libraries of `row`, and the compose file against `row scenario compose`.
set(_here ${CMAKE_CURRENT_SOURCE_DIR})
add_test(NAME docker.runtime_packages
         COMMAND ${_here}/check_runtime_packages.sh $<TARGET_FILE:row> ${PROJECT_SOURCE_DIR}/docker/Dockerfile
                 ${PROJECT_SOURCE_DIR}/scripts/setup)
set_tests_properties(docker.runtime_packages PROPERTIES LABELS core TIMEOUT 300)
# The check refuses the runtime stage of before issue 25 (a package Debian 12 does not have, a library not brought).
add_test(NAME docker.runtime_packages_refuses_missing
         COMMAND ${_here}/check_runtime_packages.sh $<TARGET_FILE:row> ${_here}/bad.Dockerfile
                 ${PROJECT_SOURCE_DIR}/scripts/setup)
set_tests_properties(docker.runtime_packages_refuses_missing PROPERTIES LABELS core TIMEOUT 300
  PASS_REGULAR_EXPRESSION "installs 'libddsc0', which this Debian does not have.*libddsc\\.so\\.0debian is in package libddsc0debian, which neither.*openssl is in package openssl")
add_test(NAME docker.compose_is_generated COMMAND ${_here}/check_compose.sh $<TARGET_FILE:row> ${PROJECT_SOURCE_DIR})
set_tests_properties(docker.compose_is_generated PROPERTIES LABELS core)
add_test(NAME docker.compose_refuses_service_names COMMAND row scenario compose ${_here}/bad_service.textproto)
set_tests_properties(docker.compose_refuses_service_names PROPERTIES LABELS core
  PASS_REGULAR_EXPRESSION "vehicle id 'Ego' is not a service name.*\n.*vehicle id 'fleet' is the name of the fleet's own service")
add_test(NAME docker.compose_refusal_exits_2
         COMMAND sh -c "\"$1\" scenario compose \"$2\"; test $? -eq 2" sh $<TARGET_FILE:row> ${_here}/bad_service.textproto)
set_tests_properties(docker.compose_refusal_exits_2 PROPERTIES LABELS core)

row_default_timeout(120)
