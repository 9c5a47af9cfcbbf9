# ROW_FUZZ=ON (clang only): libFuzzer targets for every place where outside bytes become the project's values
# (tests/fuzz, docs/fuzzing.md). Every target defined after this file is then compiled with coverage
# instrumentation (-fsanitize=fuzzer-no-link) so the fuzzers see into the libraries they call and, unless
# SANITIZER already says otherwise, with AddressSanitizer and UndefinedBehaviorSanitizer, so that every memory or
# UB error is a crash. Include it after cmake/sanitizers.cmake and before the libraries.
#
# Independently of ROW_FUZZ, tests/fuzz builds a replay executable per target (any compiler), and ctest replays the
# committed corpus (tests/fuzz/corpus/<target>/) through it: the crash regressions run in every build.
option(ROW_FUZZ "Build the libFuzzer targets (clang only) and their short ctest runs" OFF)

if(ROW_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "ROW_FUZZ needs clang (libFuzzer): configure with CC=clang CXX=clang++ "
                        "(the C++ compiler here is ${CMAKE_CXX_COMPILER_ID})")
  endif()
  if(NOT SANITIZER)
    add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
    add_link_options(-fsanitize=address,undefined)
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# The targets link the project's libraries by their ALIAS names, which CMake resolves once every directory is read.
if(BUILD_TESTING AND NOT ROW_CORE_ONLY)  # the decoders need the scenario and trace layers
  enable_testing()
  add_subdirectory(${PROJECT_SOURCE_DIR}/tests/fuzz ${PROJECT_BINARY_DIR}/tests/fuzz)
endif()
