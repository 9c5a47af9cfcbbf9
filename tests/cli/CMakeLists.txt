# The `row` command as a user meets it: exit codes, the one-line usage errors, and the JSON of `row areas`.
add_test(NAME cli.areas_defaults COMMAND row areas)
set_tests_properties(cli.areas_defaults PROPERTIES LABELS core
  PASS_REGULAR_EXPRESSION "\"forbidden_f2\": 29\\.5238095238095[0-9]*,.*\"negotiable_boundary_f2\": 108\\.666666666666[0-9]*,.*\"gap_rss\": 184\\.35333333333")
add_test(NAME cli.areas_help_names_equations COMMAND row areas --help)
set_tests_properties(cli.areas_help_names_equations PROPERTIES LABELS core
  PASS_REGULAR_EXPRESSION "Eq 6-1.*Eq 7")
add_test(NAME cli.simulate_400 COMMAND row simulate --flow 400 --trials 3)
set_tests_properties(cli.simulate_400 PROPERTIES LABELS core PASS_REGULAR_EXPRESSION "3/3 completed.* 0 collisions")

# Usage errors (docs/fleet.md, "Exit codes"): exit 2 and one line on stderr, "row SUB: --option: 'value' is not ...
# (row SUB --help)". Every probe fails while the command line is parsed, before anything runs: no DDS participant,
# no child process, no file. row_cli_usage(ID REGEX ARGS...): `row ARGS...` must refuse with a line matching REGEX;
# an argument @EMPTY@ is the empty string.
set(_expect ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.sh)
function(row_cli_usage id regex)
  add_test(NAME cli.usage.${id} COMMAND sh ${_expect} 2 1 "^row( [a-z0-9 -]+)?: ${regex}.* \\(row( [a-z0-9-]+)* --help\\)$"
                                        $<TARGET_FILE:row> ${ARGN})
  set_tests_properties(cli.usage.${id} PROPERTIES LABELS core TIMEOUT 30)
endfunction()
set(_nan "'nan' is not a finite decimal number")
set(_inf "'inf' is not a finite decimal number")
set(_empty "'' is not a finite decimal number")
# row areas: speeds in [0, v_max]
row_cli_usage(areas_negative "--v-ego: '-1' is not in \\[0, 30\\]" areas --v-ego=-1)
row_cli_usage(areas_nan "--v-f2: ${_nan}" areas --v-f2=nan)
row_cli_usage(areas_above_vmax "--v-l2: '31' is not in" areas --v-l2=31)
row_cli_usage(areas_inf "--v-l1: ${_inf}" areas --v-l1=inf)
row_cli_usage(areas_empty "--v-ego: ${_empty}" areas --v-ego @EMPTY@)
row_cli_usage(areas_empty_after_equals "--v-ego: 1 required .* missing" areas --v-ego=)
row_cli_usage(areas_junk "--v-ego: '20x' is not a finite" areas --v-ego=20x)
row_cli_usage(areas_huge "--v-ego: '1e400' is not a finite" areas --v-ego=1e400)
row_cli_usage(areas_hex "--v-ego: '0x10' is not a finite" areas --v-ego=0x10)
row_cli_usage(areas_unknown_option "The following argument was not expected: --bogus" areas --bogus)
# row simulate
row_cli_usage(simulate_flow_nan "--flow: ${_nan}" simulate --flow nan)
row_cli_usage(simulate_flow_inf "--flow: ${_inf}" simulate --flow inf)
row_cli_usage(simulate_flow_negative "--flow: '-1' is not in \\[50, 3000\\]" simulate --flow=-1)
row_cli_usage(simulate_flow_empty "--flow: ${_empty}" simulate --flow @EMPTY@)
row_cli_usage(simulate_flow_missing "--flow" simulate --flow)
row_cli_usage(simulate_consent_nan "--consent: ${_nan}" simulate --consent nan)
row_cli_usage(simulate_consent_above_1 "--consent: '1.5' is not in \\[0, 1\\]" simulate --consent 1.5)
row_cli_usage(simulate_cap_nan "--cap: ${_nan}" simulate --cap nan)
row_cli_usage(simulate_cap_zero "--cap: '0' is not in \\[1, 3600\\]" simulate --cap 0)
row_cli_usage(simulate_seed_negative "--seed: '-1' is not an integer 0 \\.\\. 18446744073709551615" simulate --seed=-1)
row_cli_usage(simulate_seed_oversize "--seed: '18446744073709551616' is not an integer" simulate --seed 18446744073709551616)
row_cli_usage(simulate_seed_hex "--seed: '0x10' is not an integer" simulate --seed 0x10)
row_cli_usage(simulate_seed_empty "--seed: '' is not an integer" simulate --seed @EMPTY@)
row_cli_usage(simulate_trials_zero "--trials: '0' is not in \\[1, 100000\\]" simulate --trials 0)
row_cli_usage(simulate_trials_float "--trials: '1e3' is not a decimal integer" simulate --trials 1e3)
row_cli_usage(no_subcommand "A subcommand is required")
# row experiment
row_cli_usage(fig9_cap_nan "--cap: ${_nan}" experiment fig9 --cap nan)
row_cli_usage(fig9_trials_negative "--trials: '-1' is not in" experiment fig9 --trials=-1)
row_cli_usage(fig9_seed_negative "--seed: '-1' is not an integer" experiment fig9 --seed=-1)
row_cli_usage(fig9_threads_negative "--threads: '-1' is not in \\[0, 1024\\]" experiment fig9 --threads=-1)
row_cli_usage(fig10_lateral_zero "--lateral: '0' is not a duration in \\(0, 60\\] s" experiment fig10 --lateral 0)
row_cli_usage(all_drop_back_nan "--drop-back: ${_nan}" experiment all --drop-back nan)
row_cli_usage(failures_loss_consent_nan "--loss-consent: ${_nan}" experiment failures --loss-consent nan)
row_cli_usage(failures_loss_flow_inf "--loss-flow: ${_inf}" experiment failures --loss-flow inf)
row_cli_usage(trial_flow_nan "--flow: ${_nan}" experiment trial --flow nan)
row_cli_usage(trial_index_negative "--index: '-1' is not an integer" experiment trial --index=-1)
row_cli_usage(trial_seed_oversize "--seed: '99999999999999999999' is not an integer" experiment trial --seed 99999999999999999999)
row_cli_usage(trial_scenario_flow_nan "--flow: ${_nan}" experiment trial-scenario --flow nan)
row_cli_usage(failure_trial_cap_inf "--cap: ${_inf}" experiment failure-trial --cap inf)
row_cli_usage(failure_trial_refuses_consent "The following arguments were not expected: 0.5 --consent" experiment failure-trial --consent 0.5)
row_cli_usage(calibrate_target_nan "--target: ${_nan}" experiment calibrate --target nan)
row_cli_usage(calibrate_trials_few "--trials: '5' is not in" experiment calibrate --trials 5)
row_cli_usage(calibrate_tolerance_zero "--tolerance: '0' is not in" experiment calibrate --tolerance 0)
row_cli_usage(calibrate_hi_inf "--hi: ${_inf}" experiment calibrate --hi inf)
# row fleet: bounds are durations in (0, 86400] s, checked before any vehicle is started
set(_bound "is not a duration in \\(0, 86400\\] s")
row_cli_usage(fleet_step_bound_nan "--step-bound: 'nan' is not a finite decimal number of seconds" fleet --vendor inproc --step-bound nan)
row_cli_usage(fleet_step_bound_huge "--step-bound: '1e300' ${_bound}" fleet --vendor inproc --step-bound 1e300)
row_cli_usage(fleet_step_bound_negative "--step-bound: '-1' ${_bound}" fleet --vendor inproc --step-bound=-1)
row_cli_usage(fleet_loss_bound_nan "--loss-bound: 'nan' is not a finite" fleet --vendor inproc --loss-bound nan)
row_cli_usage(fleet_startup_bound_nan "--startup-bound: 'nan' is not a finite" fleet --vendor inproc --startup-bound nan)
row_cli_usage(fleet_startup_bound_zero "--startup-bound: '0' ${_bound}" fleet --vendor inproc --startup-bound 0)
row_cli_usage(fleet_spawn_interval_nan "--spawn-interval: ${_nan}" fleet --vendor inproc --spawn-interval nan)
row_cli_usage(fleet_seed_negative "--seed: '-1' is not an integer" fleet --vendor inproc --seed=-1)
row_cli_usage(fleet_flow_nan "--flow: ${_nan}" fleet --vendor inproc --flow nan)
row_cli_usage(fleet_until_inf "--until: ${_inf}" fleet --vendor inproc --until inf)
row_cli_usage(fleet_vehicles_zero "--vehicles: '0' is not in \\[1, 1000\\]" fleet --vendor inproc --vehicles 0)
row_cli_usage(fleet_domain_above_232 "--domain: '233' is not in \\[0, 232\\]" fleet --vendor inproc --domain 233)
row_cli_usage(fleet_vendor_unknown "--vendor" fleet --vendor opendds)
# row vehicle
row_cli_usage(vehicle_wait_bound_zero "--wait-bound: '0' is not in \\[1, 172800000\\]" vehicle --wait-bound 0)
row_cli_usage(vehicle_wait_bound_nan "--wait-bound: 'nan' is not a decimal integer" vehicle --wait-bound nan)
row_cli_usage(vehicle_index_negative "--index: '-1' is not an integer" vehicle --index=-1)
row_cli_usage(vehicle_epoch_negative "--epoch-ns: '-5' is not in" vehicle --epoch-ns=-5)
row_cli_usage(vehicle_segment_length_nan "--segment-length: ${_nan}" vehicle --segment-length nan)
# row bench
row_cli_usage(bench_latency_limit_nan "--limit: 'nan' is not a finite" bench latency --limit nan)
row_cli_usage(bench_latency_samples_zero "--samples: '0' is not in" bench latency --samples 0)
row_cli_usage(bench_scale_window_zero "--window: '0' ${_bound}" bench scale --window 0)
row_cli_usage(bench_scale_discovery_inf "--discovery-bound: 'inf' is not a finite" bench scale --discovery-bound inf)
row_cli_usage(bench_lockstep_until_nan "--until: ${_nan}" bench lockstep --until nan)
row_cli_usage(bench_lockstep_vehicles_zero "--vehicles: '0' is not in \\[1, 200\\]" bench lockstep --vehicles 0)
# row conform
row_cli_usage(conform_domain_negative "--domain: '-1' is not in \\[0, 232\\]" conform --domain=-1)
row_cli_usage(conform_startup_nan "--startup-ms: 'nan' is not a decimal integer" conform --startup-ms nan)
# row security init
row_cli_usage(security_init_both_sources "--vehicles excludes --scenario" security init /nonexistent/k --vehicles a --scenario x)

# The edges that must pass: the largest seed, a speed of 0 and v_max.
add_test(NAME cli.accepts.seed_max COMMAND sh ${_expect} 0 0 "" $<TARGET_FILE:row> simulate --flow 400
                                                          --seed 18446744073709551615 --trials 1)
add_test(NAME cli.accepts.areas_edges COMMAND sh ${_expect} 0 0 "" $<TARGET_FILE:row> areas --v-ego 0 --v-f2 30)
set_tests_properties(cli.accepts.seed_max cli.accepts.areas_edges PROPERTIES LABELS core TIMEOUT 60)

# row security init (no DDS; openssl): ids are vehicle ids, no id twice, nothing left behind on failure, --scenario.
foreach(c traversal duplicate openssl scenario not_empty)
  add_test(NAME cli.security_init.${c} COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/security_init.sh $<TARGET_FILE:row> ${c})
  set_tests_properties(cli.security_init.${c} PROPERTIES LABELS core TIMEOUT 120)
endforeach()
# row_cli_split_case("ARGS=REASON"): sets _args (the part before the first '='), _reason (after it) and _id (ARGS
# as a C identifier) in the caller's scope.
function(row_cli_split_case case)
  string(FIND "${case}" "=" eq)
  string(SUBSTRING "${case}" 0 ${eq} args)
  math(EXPR eq "${eq} + 1")
  string(SUBSTRING "${case}" ${eq} -1 reason)
  string(MAKE_C_IDENTIFIER "${args}" id)
  set(_args "${args}" PARENT_SCOPE)
  set(_reason "${reason}" PARENT_SCOPE)
  set(_id "${id}" PARENT_SCOPE)
endfunction()
# Ranges of row experiment (--flows, --budgets, --losses): every component finite, a positive step, at most 1000
# points (a bound on the run itself: 1e-9 steps once hung); each flow of --flows and --fig10-flows (also under all)
# in [50, 3000] veh/h; each budget in [0, --cap], not only the last. Refused in one line, exit 2, before any trial.
set(_check_bad ${PROJECT_SOURCE_DIR}/tests/trace/check_bad_file.cmake)
set(_syntax " \\(from:to:step or a,b,c\\)")
foreach(_bad "fig9|--flows|200:1600:1e-9=--flows 200:1600:1e-9: 1\\.4e\\+12 points, more than 1000${_syntax}"
             "fig9|--flows|200:nan:100=--flows 200:nan:100: 'nan' is not a finite number${_syntax}"
             "fig9|--flows|200:1600:0=--flows 200:1600:0: the step of from:to:step must be positive${_syntax}"
             "fig9|--flows|1600:200:100=--flows 1600:200:100: from:to:step needs to >= from${_syntax}"
             "fig10|--budgets|1:1e300:1=--budgets 1:1e300:1: 1e\\+300 points, more than 1000${_syntax}"
             "failures|--losses|0:1:1e-300=--losses 0:1:1e-300: 1e\\+300 points, more than 1000${_syntax}"
             "all|--fig10-flows|10=flows must lie in \\[50, 3000\\] veh/h"
             "fig10|--budgets|400,20=a budget exceeds the trial cap \\(--cap 300 s\\)"
             "fig10|--budgets|-5,20=--budgets: a budget must be >= 0 s, not -5")
  row_cli_split_case("${_bad}")
  add_test(NAME cli.experiment_refuses_${_id} COMMAND ${CMAKE_COMMAND} -DROW=$<TARGET_FILE:row> -DCASE=path
    -DBAD=unused -DDIR=${CMAKE_CURRENT_BINARY_DIR} "-DARGS=experiment|${_args}|--trials|1|--out|${CMAKE_CURRENT_BINARY_DIR}/refused-experiment"
    -DCODE=2 "-DREASON=^row experiment: ${_reason}\n$" -P ${_check_bad})
  set_tests_properties(cli.experiment_refuses_${_id} PROPERTIES LABELS core TIMEOUT 60)
endforeach()
# row experiment calibrate: a bracket that is empty or reaches v_max is refused in one line, exit 2, before any trial.
foreach(_bad "--lo|8|--hi|8=--lo must be below --hi"
             "--hi|30=parameter drop_back_speed_delta_mps = 30: must lie in \\[0, v_max\\)")
  row_cli_split_case("${_bad}")
  add_test(NAME cli.calibrate_refuses_${_id} COMMAND ${CMAKE_COMMAND} -DROW=$<TARGET_FILE:row> -DCASE=path
    -DBAD=unused -DDIR=${CMAKE_CURRENT_BINARY_DIR}
    "-DARGS=experiment|calibrate|${_args}|--out|${CMAKE_CURRENT_BINARY_DIR}/refused-calibrate"
    -DCODE=2 "-DREASON=^row experiment calibrate: ${_reason}\n$" -P ${_check_bad})
  set_tests_properties(cli.calibrate_refuses_${_id} PROPERTIES LABELS core TIMEOUT 60)
endforeach()
# The default trace name of `row fleet` keeps the trace in the working folder whatever the scenario's name holds.
add_test(NAME cli.fleet_trace_name_stays_here COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/trace_name.sh $<TARGET_FILE:row>)
set_tests_properties(cli.fleet_trace_name_stays_here PROPERTIES LABELS core TIMEOUT 60)

row_default_timeout(120)
