# The project's warning set, in one place. Apply with row_set_warnings(<target>).
function(row_set_warnings target)
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(${target} PRIVATE
      -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wsign-conversion
      -Wnon-virtual-dtor -Wold-style-cast -Wcast-align -Woverloaded-virtual
      -Wnull-dereference -Wdouble-promotion -Wformat=2 -Wimplicit-fallthrough
      $<$<BOOL:${ROW_WERROR}>:-Werror>)
  endif()
endfunction()
option(ROW_WERROR "Treat warnings as errors" OFF)
