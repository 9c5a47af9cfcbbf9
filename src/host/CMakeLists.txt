# row::host: the sans-I/O vehicle host (include/row/host/vehicle_host.hpp) that every runner drives a Vehicle
# through: its fault agent, its perception and the channel at its seam. No clock, no I/O, no threads.
add_library(row_host STATIC vehicle_host.cpp)
add_library(row::host ALIAS row_host)
target_link_libraries(row_host PUBLIC row::faults)
set_target_properties(row_host PROPERTIES POSITION_INDEPENDENT_CODE ON)
row_set_warnings(row_host)

# row::core: the whole sans-I/O core (model, protocol, vehicle, faults, host), for what uses all of it: the tests, the
# microbenchmarks, a program of a user's own.
add_library(row_core INTERFACE)
add_library(row::core ALIAS row_core)
target_link_libraries(row_core INTERFACE row::host)
