# The Fast DDS adapter (Fast DDS 2.9.1, fastddsgen 2.3.0). docs/transport-fastdds.md explains the choices.
#
#   row_fastdds_wire        the code fastddsgen generates from idl/row/messages.idl, at build time, into a folder of
#                           this build tree of its own (idlc writes a messages.h too, elsewhere). No project warnings:
#                           it is not our code.
#   row_transport_fastdds   the adapter: conversion, QoS, peer tracking, the backend. Vendor headers stay PRIVATE.
find_package(fastcdr REQUIRED)
find_package(fastrtps REQUIRED)
find_program(ROW_FASTDDSGEN fastddsgen REQUIRED)

set(_row_idl ${PROJECT_SOURCE_DIR}/idl/row/messages.idl)
set(_row_gen_root ${CMAKE_CURRENT_BINARY_DIR}/idl_fastdds)
set(_row_gen_dir ${_row_gen_root}/row_fastdds_wire)
set(_row_gen_files
  ${_row_gen_dir}/messages.h
  ${_row_gen_dir}/messages.cxx
  ${_row_gen_dir}/messagesPubSubTypes.h
  ${_row_gen_dir}/messagesPubSubTypes.cxx)
# No -typeros2: the type names stay "row::wire::VehicleState", as idlc names them (cross-vendor matching needs that).
# -replace: regenerate over the previous output when the IDL changes.
add_custom_command(
  OUTPUT ${_row_gen_files}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${_row_gen_dir}
  COMMAND ${ROW_FASTDDSGEN} -replace -d ${_row_gen_dir} ${_row_idl}
  DEPENDS ${_row_idl}
  COMMENT "fastddsgen: generating the Fast DDS wire types from idl/row/messages.idl"
  VERBATIM)

add_library(row_fastdds_wire STATIC ${_row_gen_files})
target_include_directories(row_fastdds_wire SYSTEM PUBLIC $<BUILD_INTERFACE:${_row_gen_root}>)
target_link_libraries(row_fastdds_wire PUBLIC fastrtps fastcdr)
set_target_properties(row_fastdds_wire PROPERTIES POSITION_INDEPENDENT_CODE ON)

# The shipped loopback-only participant profile, compiled into the library.
row_embed_file(${CMAKE_CURRENT_BINARY_DIR}/default_profile_xml.cpp ${PROJECT_SOURCE_DIR}/config/fastdds-loopback.xml
               row::transport::fastdds default_profile_xml)

add_library(row_transport_fastdds STATIC
  fastdds_backend.cpp
  participant_setup.cpp
  peer_tracker.cpp
  reader_listener.cpp
  status_mapping.cpp
  topic_qos.cpp
  wire_conversion.cpp
  writer_partitions.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/default_profile_xml.cpp)
add_library(row::transport_fastdds ALIAS row_transport_fastdds)
target_include_directories(row_transport_fastdds PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(row_transport_fastdds
  PUBLIC row::transport_base
  PRIVATE row_fastdds_wire fastrtps fastcdr row::io)
set_target_properties(row_transport_fastdds PROPERTIES POSITION_INDEPENDENT_CODE ON)
row_set_warnings(row_transport_fastdds)

# row::fastdds_tid_cache: a definition of the C library's syscall() that answers SYS_gettid from a per-thread cache
# (tid_cache.cpp, docs/performance.md "Lockstep speed"). An executable opts in by linking it (`row` does); no
# library defines syscall() for the programs that link it.
add_library(row_fastdds_tid_cache OBJECT tid_cache.cpp)
add_library(row::fastdds_tid_cache ALIAS row_fastdds_tid_cache)
target_link_libraries(row_fastdds_tid_cache PRIVATE ${CMAKE_DL_LIBS})
set_target_properties(row_fastdds_tid_cache PROPERTIES POSITION_INDEPENDENT_CODE ON)
row_set_warnings(row_fastdds_tid_cache)
