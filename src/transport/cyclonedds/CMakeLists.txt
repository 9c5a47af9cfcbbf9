# The Cyclone DDS adapter (Cyclone DDS 0.10.2, C API). Vendor headers and the generated wire code stay PRIVATE:
# a target linking row::transport_cyclonedds sees only src/transport/cyclonedds/cyclonedds_backend.hpp.
find_package(CycloneDDS REQUIRED)

# Generated C code of idl/row/messages.idl, in its own build folder (fastddsgen writes a messages.hpp too).
add_subdirectory(idl ${CMAKE_CURRENT_BINARY_DIR}/idl_cyclonedds)

# The loopback-only default configuration, carried inside the binary.
row_embed_file(${CMAKE_CURRENT_BINARY_DIR}/default_config_xml.cpp
  ${PROJECT_SOURCE_DIR}/config/cyclonedds-loopback.xml row::transport::cyclonedds default_config_xml)

add_library(row_transport_cyclonedds STATIC
  cyclonedds_backend.cpp
  domain_registry.cpp
  domain_config.cpp
  reader_listener.cpp
  status_mapping.cpp
  topic_qos.cpp
  wire_conversion.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/default_config_xml.cpp)
add_library(row::transport_cyclonedds ALIAS row_transport_cyclonedds)
# "cyclonedds/..." includes resolve from src/transport, as in backend_factory.cpp.
target_include_directories(row_transport_cyclonedds PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(row_transport_cyclonedds
  PUBLIC row::transport_base
  PRIVATE row_cyclonedds_wire CycloneDDS::ddsc row::io)
set_target_properties(row_transport_cyclonedds PROPERTIES POSITION_INDEPENDENT_CODE ON)
row_set_warnings(row_transport_cyclonedds)
