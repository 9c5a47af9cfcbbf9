# The smoke test of `row bench` (docs/performance.md): 20 round trips of each kind with 2 background vehicles on
# Cyclone DDS, domain 176 (and 177 for the raw pair), through scripts/netns-run, serialised with the DDS tests.
# The benchmarks themselves never run in the suite.
if(ROW_WITH_CYCLONEDDS)
  find_package(nlohmann_json 3 REQUIRED)
  add_executable(test_bench_smoke test_bench_smoke.cpp)
  target_link_libraries(test_bench_smoke PRIVATE GTest::gtest nlohmann_json::nlohmann_json)
  row_set_warnings(test_bench_smoke)
  add_test(NAME bench.latency_smoke
           COMMAND ${PROJECT_SOURCE_DIR}/scripts/netns-run $<TARGET_FILE:test_bench_smoke> --row=$<TARGET_FILE:row>
                   --vendor=cyclonedds --domain=176)
  set_tests_properties(bench.latency_smoke PROPERTIES LABELS "bench;cyclonedds" TIMEOUT 60 RESOURCE_LOCK dds)
endif()
