# row::conform: the protocol conformance kit's catalogue, scenes and case logic (docs/conformance.md), written
# against the Transport seam and an injected clock. No vendor code, no process handling (agents/row/cmd_conform.cpp).
add_library(row_conform STATIC catalogue.cpp verdict.cpp scene.cpp counterpart.cpp case_steps.cpp cases.cpp
  responder_cases.cpp merging_cases.cpp junit.cpp)
add_library(row::conform ALIAS row_conform)
target_link_libraries(row_conform PUBLIC row::scenario row::transport PRIVATE row::fleet)  # fleet: the join's ready report
row_set_warnings(row_conform)
