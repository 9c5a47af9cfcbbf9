# cmake -DROW=... -DTRACE=... -DDIR=... -P check_plot_error.cmake: `row trace plot` with a gnuplot that fails the
# way gnuplot does (the command, a caret, the message: three lines on stderr, exit 1) exits 1 and says why in one
# line that names gnuplot's error. The fake gnuplot is first in PATH for this command only.
set(bin ${DIR}/fake-gnuplot-bin)
file(REMOVE_RECURSE ${bin})
file(MAKE_DIRECTORY ${bin})
file(WRITE ${bin}/gnuplot "#!/bin/sh\nprintf '\\n         plot x using 1:2\\n              ^\\n\"%s\" line 3: undefined variable: x\\n\\n' \"$1\" >&2\nexit 1\n")
file(CHMOD ${bin}/gnuplot PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE)
execute_process(COMMAND timeout -k 5 60 env PATH=${bin}:$ENV{PATH} ${ROW} trace plot ${TRACE} --out ${DIR}/fake-plot.png
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
file(REMOVE_RECURSE ${bin} ${DIR}/fake-plot.png)
if(NOT rc EQUAL 1)
  message(FATAL_ERROR "expected exit code 1, got ${rc}: ${out}${err}")
endif()
if(NOT err MATCHES "^row trace plot: gnuplot \\(pid [0-9]+\\) exited with code 1: \"[^\"]*plot\\.gp\" line 3: undefined variable: x\n$")
  message(FATAL_ERROR "not gnuplot's error in one line: ${err}")
endif()
message(STATUS "${err}")
