# A project of a user's own that uses the installed row library:
#   cmake -S examples/own_loop -B own_loop -DCMAKE_PREFIX_PATH=<row's install prefix> && cmake --build own_loop
cmake_minimum_required(VERSION 3.25)
project(own_loop LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(row 0.1 REQUIRED COMPONENTS core transport)
add_executable(own_loop main.cpp)
target_link_libraries(own_loop PRIVATE row::host row::transport)
