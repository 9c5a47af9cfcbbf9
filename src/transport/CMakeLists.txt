# Transport layers:
#   row_transport_base   the seam itself (queue, status, QoS table, network configuration, segments, the checks
#                        of a configuration every adapter makes): no vendor
#                        code. Adapters link it. Validation and channel faults are row::protocol's.
#   row_transport_<v>    one adapter per vendor, in its own folder, built when ROW_WITH_<V> is ON.
#   row_transport        the factory, the in-process backend and the Transport facade. Links the adapters.
add_library(row_transport_base STATIC status.cpp incoming_queue.cpp qos.cpp network_config.cpp segments.cpp
  config_checks.cpp)
add_library(row::transport_base ALIAS row_transport_base)
target_include_directories(row_transport_base PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(row_transport_base PUBLIC row::protocol)
set_target_properties(row_transport_base PROPERTIES POSITION_INDEPENDENT_CODE ON)
row_set_warnings(row_transport_base)

# row_embed_file(<out.cpp> <input> <namespace> <symbol>): a C++ source that holds the file's text as a
# `const char* const <namespace>::<symbol>`, so that a binary carries its default vendor configuration with it.
function(row_embed_file out input ns symbol)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${input})
  file(READ ${input} ROW_EMBED_TEXT)
  set(ROW_EMBED_NS ${ns})
  set(ROW_EMBED_SYMBOL ${symbol})
  configure_file(${PROJECT_SOURCE_DIR}/cmake/embed_file.cpp.in ${out} @ONLY)
endfunction()

add_library(row_transport STATIC backend_factory.cpp inproc.cpp transport.cpp)
add_library(row::transport ALIAS row_transport)
target_link_libraries(row_transport PUBLIC row::transport_base PRIVATE row::io)
target_include_directories(row_transport PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
row_set_warnings(row_transport)

if(ROW_WITH_CYCLONEDDS)
  add_subdirectory(cyclonedds)
  target_link_libraries(row_transport PRIVATE row::transport_cyclonedds)
  target_compile_definitions(row_transport PRIVATE ROW_HAVE_CYCLONEDDS=1)
endif()
if(ROW_WITH_FASTDDS)
  add_subdirectory(fastdds)
  target_link_libraries(row_transport PRIVATE row::transport_fastdds)
  target_compile_definitions(row_transport PRIVATE ROW_HAVE_FASTDDS=1)
endif()
