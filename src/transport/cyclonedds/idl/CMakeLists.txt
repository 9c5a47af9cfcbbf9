# idlc output for idl/row/messages.idl. This folder is added with a binary dir of its own
# (<build>/src/transport/cyclonedds/idl_cyclonedds) because idlc_generate writes into CMAKE_CURRENT_BINARY_DIR.
# The generated C is compiled here, without the project's warning set (it is not our code).
idlc_generate(TARGET row_cyclonedds_idl FILES ${PROJECT_SOURCE_DIR}/idl/row/messages.idl)

add_library(row_cyclonedds_wire STATIC)
# Linking the INTERFACE target that idlc_generate makes compiles its generated messages.c into this library.
target_link_libraries(row_cyclonedds_wire PRIVATE row_cyclonedds_idl PUBLIC CycloneDDS::ddsc)
# SYSTEM: the generated header must not trip the project's warnings in the adapter's sources.
target_include_directories(row_cyclonedds_wire SYSTEM PUBLIC ${CMAKE_CURRENT_BINARY_DIR})
set_target_properties(row_cyclonedds_wire PROPERTIES POSITION_INDEPENDENT_CODE ON LINKER_LANGUAGE C)
