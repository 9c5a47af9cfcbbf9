cmake_minimum_required(VERSION 3.25)
project(row VERSION 0.1.0 DESCRIPTION "Negotiated right-of-way for lane changes over DDS" LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)

option(ROW_WITH_CYCLONEDDS "Build the Cyclone DDS transport adapter" ON)
option(ROW_WITH_FASTDDS "Build the Fast DDS transport adapter" ON)
option(BUILD_TESTING "Build the tests" ON)
set(SANITIZER "" CACHE STRING "Sanitizers to build with: address, undefined, or address,undefined")

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(warnings)
include(sanitizers)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)

add_subdirectory(src/core)
add_subdirectory(src/sim)
add_subdirectory(src/transport)
add_subdirectory(agents)

if(BUILD_TESTING)
  enable_testing()
  add_subdirectory(tests)
endif()
