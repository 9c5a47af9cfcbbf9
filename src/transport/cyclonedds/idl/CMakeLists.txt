# idlc output for idl/row/messages.idl. This folder is added with a binary dir of its own
# (<build>/src/transport/cyclonedds/idl_cyclonedds) because idlc_generate writes into CMAKE_CURRENT_BINARY_DIR.
# The generated C is compiled here, without the project's warning set (it is not our code).
idlc_generate(TARGET row_cyclonedds_idl FILES ${PROJECT_SOURCE_DIR}/idl/row/messages.idl)

# The generated messages.c is this library's source (idlc_generate's custom command makes it in this folder), so that
# the library links no INTERFACE target with sources and can be installed and exported (cmake/install.cmake).
add_library(row_cyclonedds_wire STATIC ${CMAKE_CURRENT_BINARY_DIR}/messages.c)
add_dependencies(row_cyclonedds_wire row_cyclonedds_idl)
target_link_libraries(row_cyclonedds_wire PUBLIC CycloneDDS::ddsc)
# SYSTEM: the generated header must not trip the project's warnings in the adapter's sources.
target_include_directories(row_cyclonedds_wire SYSTEM PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}>)
set_target_properties(row_cyclonedds_wire PROPERTIES POSITION_INDEPENDENT_CODE ON LINKER_LANGUAGE C)
