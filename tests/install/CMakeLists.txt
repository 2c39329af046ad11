# A downstream project: find_package(ggk) from an install prefix, one executable.
cmake_minimum_required(VERSION 3.25)
project(ggk_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(ggk 0.1 REQUIRED)
add_executable(consumer consumer.cc)
target_link_libraries(consumer PRIVATE ggk::ggk)
