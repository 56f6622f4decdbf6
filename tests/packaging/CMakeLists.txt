# A tiny outside project that uses the installed RAPTOR package and nothing of its source tree.
cmake_minimum_required(VERSION 3.16)
project(raptor_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(RAPTOR 0.2 REQUIRED)
if(NOT RAPTOR_LICENSE STREQUAL "BSD-3-Clause")
  message(FATAL_ERROR "RAPTOR_LICENSE is '${RAPTOR_LICENSE}'")
endif()
# A 0.1 consumer is told: SameMinorVersion refuses 0.2 for 0.1.
find_package(RAPTOR 0.1 QUIET)
message(STATUS "consumer: RAPTOR ${RAPTOR_VERSION}, licence ${RAPTOR_LICENSE}, 0.1 accepted: ${RAPTOR_FOUND}")
find_package(RAPTOR 0.2 REQUIRED)
add_executable(consumer consumer.cpp)
target_link_libraries(consumer PRIVATE RAPTOR::raptor)
target_compile_definitions(consumer PRIVATE RAPTOR_ROBOTS_DIR="${RAPTOR_ROBOTS_DIR}"
  RAPTOR_EXPECTED_VERSION="${RAPTOR_VERSION}")
