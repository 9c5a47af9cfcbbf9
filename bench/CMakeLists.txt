# row::bench: what `row bench latency|scale|lockstep` run (docs/performance.md). The raw ping-pong links the
# vendors' generated wire types directly (no adapter); everything else goes through row::transport like a vehicle.
find_package(nlohmann_json 3 REQUIRED)

set(_bench_sources histogram.cpp latency.cpp lockstep.cpp peer.cpp peer_report.cpp proc_stats.cpp raw_pingpong.cpp
  scale.cpp)
# The shipped loopback-only vendor files, carried by the raw participants too.
if(ROW_WITH_CYCLONEDDS)
  row_embed_file(${CMAKE_CURRENT_BINARY_DIR}/cyclonedds_loopback_xml.cpp
    ${PROJECT_SOURCE_DIR}/config/cyclonedds-loopback.xml row::bench cyclonedds_loopback_xml)
  list(APPEND _bench_sources raw_cyclonedds.cpp ${CMAKE_CURRENT_BINARY_DIR}/cyclonedds_loopback_xml.cpp)
endif()
if(ROW_WITH_FASTDDS)
  row_embed_file(${CMAKE_CURRENT_BINARY_DIR}/fastdds_loopback_xml.cpp
    ${PROJECT_SOURCE_DIR}/config/fastdds-loopback.xml row::bench fastdds_loopback_xml)
  list(APPEND _bench_sources raw_fastdds.cpp ${CMAKE_CURRENT_BINARY_DIR}/fastdds_loopback_xml.cpp)
endif()

add_library(row_bench STATIC ${_bench_sources})
add_library(row::bench ALIAS row_bench)
# "bench/..." includes resolve from the project's root.
target_include_directories(row_bench PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(row_bench PUBLIC row::transport PRIVATE nlohmann_json::nlohmann_json)
if(ROW_WITH_CYCLONEDDS)
  target_link_libraries(row_bench PRIVATE row_cyclonedds_wire)
  target_compile_definitions(row_bench PRIVATE ROW_HAVE_CYCLONEDDS=1)
endif()
if(ROW_WITH_FASTDDS)
  target_link_libraries(row_bench PRIVATE row_fastdds_wire)
  target_compile_definitions(row_bench PRIVATE ROW_HAVE_FASTDDS=1)
endif()
row_set_warnings(row_bench)

# Microbenchmarks of the core, only when Google Benchmark (Debian: libbenchmark-dev) is installed.
find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(row_microbench micro/micro_core.cpp)
  target_link_libraries(row_microbench PRIVATE row::core benchmark::benchmark)
  row_set_warnings(row_microbench)
else()
  message(STATUS "Google Benchmark not found (libbenchmark-dev): row_microbench is not built")
endif()
