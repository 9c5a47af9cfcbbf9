# row::model: the paper's model of a lane change: parameters, the areas (Eq 1, 4-7), gap acceptance (Eq 2-3),
# run time and random streams. Plain functions of their inputs: no messages, no I/O, no clock, no threads.
add_library(row_model STATIC params.cpp areas.cpp gap_acceptance.cpp)
add_library(row::model ALIAS row_model)
target_include_directories(row_model PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
set_target_properties(row_model PROPERTIES POSITION_INDEPENDENT_CODE ON)
row_set_warnings(row_model)
