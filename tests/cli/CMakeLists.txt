# The `row` command as a user meets it: exit codes and the JSON of `row areas`.
add_test(NAME cli.areas_defaults COMMAND row areas)
set_tests_properties(cli.areas_defaults PROPERTIES LABELS core
  PASS_REGULAR_EXPRESSION "\"forbidden_f2\": 29\\.5238095238095[0-9]*,.*\"negotiable_boundary_f2\": 108\\.666666666666[0-9]*,.*\"gap_rss\": 184\\.35333333333")
foreach(bad "--v-ego=-1" "--v-f2=nan" "--v-l2=31" "--v-l1=inf")
  string(MAKE_C_IDENTIFIER "${bad}" _id)
  add_test(NAME cli.areas_rejects${_id} COMMAND row areas ${bad})
  set_tests_properties(cli.areas_rejects${_id} PROPERTIES LABELS core WILL_FAIL TRUE)
endforeach()
add_test(NAME cli.areas_help_names_equations COMMAND row areas --help)
set_tests_properties(cli.areas_help_names_equations PROPERTIES LABELS core
  PASS_REGULAR_EXPRESSION "Eq 6-1.*Eq 7")
add_test(NAME cli.simulate_400 COMMAND row simulate --flow 400 --trials 3)
set_tests_properties(cli.simulate_400 PROPERTIES LABELS core PASS_REGULAR_EXPRESSION "3/3 completed.* 0 collisions")
