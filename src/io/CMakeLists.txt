# row::io: the files the project reads from a user (scenario, trace, hosts, vendor XML), opened only when they are
# regular files within a size limit (include/row/io/input_file.hpp), and those it writes for a user, written only
# into a regular or new file (include/row/io/output_file.hpp).
add_library(row_io STATIC input_file.cpp output_file.cpp)
add_library(row::io ALIAS row_io)
target_include_directories(row_io PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
set_target_properties(row_io PROPERTIES POSITION_INDEPENDENT_CODE ON)
row_set_warnings(row_io)
