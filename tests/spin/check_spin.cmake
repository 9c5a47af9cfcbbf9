# check_spin.cmake: one spin check of tests/spin/negotiation.pml, run by ctest as `cmake -P`.
#
#   cmake -DSPIN=/usr/bin/spin -DPAN_CC=/usr/bin/cc -DMODEL=.../negotiation.pml -DWORK_DIR=<build dir>/<check>
#         "-DDEFINES=-DMAX_LOSS=2;-DBROKEN_BUSY" -DEXPECT=pass|violation [-DPROPERTY=P1_one_owner]
#         [-DDEPTH=5000] [-DMEMLIM_MB=1024] [-DVECTORSZ=1024] [-DHASH_BITS=24] -P check_spin.cmake
#
# Runs spin -a in WORK_DIR (never in the source tree), compiles pan with -DMEMLIM/-DVECTORSZ/-DSAFETY/-DCOLLAPSE, runs
# pan -m DEPTH, and reads its report. EXPECT=pass: "errors: 0", and the search completed (no depth or memory bound
# hit). EXPECT=violation: "errors: 1" and the failed assertion names PROPERTY; the counter-example is replayed with
# spin -t and its MSC lines are printed.
foreach(v SPIN PAN_CC MODEL WORK_DIR EXPECT)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "check_spin.cmake: ${v} is not set")
  endif()
endforeach()
if(NOT DEFINED DEPTH)
  set(DEPTH 5000)
endif()
if(NOT DEFINED MEMLIM_MB)
  set(MEMLIM_MB 1024)
endif()
if(NOT DEFINED VECTORSZ)
  set(VECTORSZ 1024)
endif()
if(NOT DEFINED HASH_BITS)
  set(HASH_BITS 24)
endif()

file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")
# A copy next to pan, so that the trail (negotiation.pml.trail) lands in WORK_DIR and spin -t finds it.
get_filename_component(model_name "${MODEL}" NAME)
configure_file("${MODEL}" "${WORK_DIR}/${model_name}" COPYONLY)

execute_process(COMMAND "${SPIN}" -a ${DEFINES} "${model_name}" WORKING_DIRECTORY "${WORK_DIR}"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "spin -a failed (${rc}):\n${out}${err}")
endif()

execute_process(COMMAND "${PAN_CC}" -O2 -w -DMEMLIM=${MEMLIM_MB} -DVECTORSZ=${VECTORSZ} -DSAFETY -DCOLLAPSE -o pan pan.c
                WORKING_DIRECTORY "${WORK_DIR}" RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "compiling pan failed (${rc}):\n${out}${err}")
endif()

execute_process(COMMAND "${WORK_DIR}/pan" -m${DEPTH} -w${HASH_BITS} WORKING_DIRECTORY "${WORK_DIR}"
                RESULT_VARIABLE rc OUTPUT_VARIABLE report ERROR_VARIABLE err)
file(WRITE "${WORK_DIR}/pan.out" "${report}${err}")
message("spin ${DEFINES}\n${report}${err}")

if(report MATCHES "max search depth too small")
  message(FATAL_ERROR "pan hit the depth bound -m${DEPTH}: raise DEPTH")
endif()
if(report MATCHES "reached -DMEMLIM bound")
  message(FATAL_ERROR "pan hit the memory bound -DMEMLIM=${MEMLIM_MB}: the state space is larger than expected")
endif()

if(EXPECT STREQUAL "pass")
  if(NOT report MATCHES "errors: 0" OR report MATCHES "Search not completed")
    message(FATAL_ERROR "expected no violation, but pan reported one (or did not complete)")
  endif()
elseif(EXPECT STREQUAL "violation")
  if(NOT report MATCHES "errors: 1")
    message(FATAL_ERROR "expected a violation of ${PROPERTY}, but pan found none")
  endif()
  string(REGEX MATCH "assertion violated[^\n]*" failed "${report}")
  if(DEFINED PROPERTY AND NOT failed MATCHES "${PROPERTY}")
    message(FATAL_ERROR "expected a violation of ${PROPERTY}, but pan found: ${failed}")
  endif()
  execute_process(COMMAND "${SPIN}" -t ${DEFINES} "${model_name}" WORKING_DIRECTORY "${WORK_DIR}"
                  OUTPUT_VARIABLE trail ERROR_VARIABLE err)
  string(REGEX MATCHALL "MSC:[^\n]*" steps "${trail}")
  string(REPLACE ";" "\n" steps "${steps}")
  message("counter-example (${failed}):\n${steps}")
else()
  message(FATAL_ERROR "EXPECT must be pass or violation, not ${EXPECT}")
endif()
