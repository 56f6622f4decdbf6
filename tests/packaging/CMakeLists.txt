# A tiny outside project that uses the installed RAPTOR package and nothing of its source tree.
cmake_minimum_required(VERSION 3.16)
project(raptor_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(RAPTOR REQUIRED)
add_executable(consumer consumer.cpp)
target_link_libraries(consumer PRIVATE RAPTOR::raptor)
target_compile_definitions(consumer PRIVATE RAPTOR_ROBOTS_DIR="${RAPTOR_ROBOTS_DIR}")
