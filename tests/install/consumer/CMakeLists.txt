# A project outside offtrack that uses the installed package (tests/install/consumer_test.sh).
cmake_minimum_required(VERSION 3.25)
project(offtrack_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(offtrack 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE offtrack::geom)
