# row::trace: trace files (length-delimited Protobuf records, schema idl/row/trace.proto): write, read, digest,
# summarize, blame and the time-space diagram's gnuplot script. Protobuf stays private to this library.
find_package(Protobuf REQUIRED)
set(_gen ${CMAKE_CURRENT_BINARY_DIR}/proto)
file(MAKE_DIRECTORY ${_gen}/row)
add_custom_command(
  OUTPUT ${_gen}/row/trace.pb.cc ${_gen}/row/trace.pb.h
  COMMAND protobuf::protoc --cpp_out=${_gen}/row -I ${PROJECT_SOURCE_DIR}/idl/row
          ${PROJECT_SOURCE_DIR}/idl/row/trace.proto
  DEPENDS ${PROJECT_SOURCE_DIR}/idl/row/trace.proto protobuf::protoc
  COMMENT "protoc idl/row/trace.proto")
add_library(row_trace_proto STATIC ${_gen}/row/trace.pb.cc)
target_include_directories(row_trace_proto PUBLIC $<BUILD_INTERFACE:${_gen}>)
target_link_libraries(row_trace_proto PUBLIC protobuf::libprotobuf)
set_target_properties(row_trace_proto PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_library(row_trace STATIC
  trace_codec.cpp trace_check.cpp trace_writer.cpp trace_reader.cpp trace_digest.cpp
  summary.cpp blame.cpp plot_scene.cpp plot_script.cpp)
add_library(row::trace ALIAS row_trace)
target_link_libraries(row_trace PUBLIC row::vehicle PRIVATE row_trace_proto row::io)
set_target_properties(row_trace PROPERTIES POSITION_INDEPENDENT_CODE ON)
row_set_warnings(row_trace)
