cmake_minimum_required(VERSION 3.16)
project(RAPTOR VERSION 0.1.0 LANGUAGES CXX)

# Release unless told otherwise: the library is numerical and is meant to be fast.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

option(RAPTOR_BUILD_TESTS "Build the unit tests" ON)
option(RAPTOR_BUILD_EXAMPLES "Build the examples" ON)
# AddressSanitizer + UndefinedBehaviorSanitizer on everything built here (CI builds the tests
# this way in a second folder, with clang: g++ takes 6x longer to compile Eigen code with
# -fsanitize=undefined); any report aborts the program.
option(RAPTOR_SANITIZE "Build with -fsanitize=address,undefined" OFF)
# libFuzzer harnesses (fuzz/, clang only): everything is also instrumented for coverage.
option(RAPTOR_BUILD_FUZZERS "Build the libFuzzer harnesses in fuzz/ (needs clang)" OFF)
# Four UBSan checks are left to ASan, which catches the same faults (out-of-bounds access,
# null dereference; x86 takes unaligned loads): with them Eigen code runs 40x slower (the
# weighted RNEA Hessian: 2 us plain, 5 us with these flags, 87 us with all of -fsanitize=undefined).
set(RAPTOR_SANITIZER_FLAGS -fsanitize=address,undefined
  -fno-sanitize=pointer-overflow,null,alignment,object-size -fno-sanitize-recover=all
  -fno-omit-frame-pointer)
if(RAPTOR_SANITIZE OR RAPTOR_BUILD_FUZZERS)
  add_compile_options(${RAPTOR_SANITIZER_FLAGS})
  add_link_options(${RAPTOR_SANITIZER_FLAGS})
endif()
if(RAPTOR_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "RAPTOR_BUILD_FUZZERS needs clang (CXX=clang++), not ${CMAKE_CXX_COMPILER_ID}")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(urdfdom REQUIRED)
find_package(console_bridge REQUIRED)
find_package(PkgConfig REQUIRED)
find_package(Threads REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
# LAPACK (Debian liblapack-dev): the KKT solver's dense Bunch-Kaufman factorization.
find_package(LAPACK REQUIRED)
# TinyXML (libtinyxml-dev, which liburdfdom-dev depends on): Model checks the joint graph before
# urdfdom parses the file.
find_path(RAPTOR_TINYXML_INCLUDE_DIR tinyxml.h REQUIRED)
find_library(RAPTOR_TINYXML_LIBRARY tinyxml REQUIRED)
# Ipopt's linear solver loader, through which the KKT solver is registered as MA27.
find_file(RAPTOR_HSL_LOADER_HEADER HSLLoader.h PATHS ${IPOPT_INCLUDE_DIRS} NO_DEFAULT_PATH)

# One folder per component; headers are installed flat into include/RAPTOR/.
set(RAPTOR_COMPONENTS Utils Trajectories KinematicsDynamics Constraints Costs Optimizer)

set(RAPTOR_SOURCES)
set(RAPTOR_HEADERS)
foreach(component ${RAPTOR_COMPONENTS})
  file(GLOB component_sources CONFIGURE_DEPENDS ${component}/*.cpp)
  file(GLOB component_headers CONFIGURE_DEPENDS ${component}/*.h)
  list(APPEND RAPTOR_SOURCES ${component_sources})
  list(APPEND RAPTOR_HEADERS ${component_headers})
endforeach()

add_library(raptor ${RAPTOR_SOURCES})
add_library(RAPTOR::raptor ALIAS raptor)
target_compile_options(raptor PRIVATE -Wall -Wextra)
foreach(component ${RAPTOR_COMPONENTS})
  target_include_directories(raptor PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/${component}>)
endforeach()
target_include_directories(raptor PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/RAPTOR>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(raptor
  PUBLIC Eigen3::Eigen PkgConfig::IPOPT Threads::Threads LAPACK::LAPACK
  PRIVATE urdfdom::urdfdom_model console_bridge::console_bridge ${RAPTOR_TINYXML_LIBRARY})
target_include_directories(raptor PRIVATE ${RAPTOR_TINYXML_INCLUDE_DIR})
if(RAPTOR_HSL_LOADER_HEADER)
  target_compile_definitions(raptor PRIVATE RAPTOR_HAVE_HSL_LOADER)
else()
  message(STATUS "Ipopt has no HSLLoader.h: RAPTOR's KKT solver cannot be registered, MUMPS only")
endif()
set_target_properties(raptor PROPERTIES EXPORT_NAME raptor)

# Where the project's robot descriptions live, so examples and tests run from any directory.
set(RAPTOR_ROBOTS_DIR ${CMAKE_CURRENT_SOURCE_DIR}/Robots)

install(TARGETS raptor EXPORT RAPTORTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${RAPTOR_HEADERS} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/RAPTOR)
install(DIRECTORY Robots/ DESTINATION ${CMAKE_INSTALL_DATADIR}/RAPTOR/Robots)
install(EXPORT RAPTORTargets NAMESPACE RAPTOR:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/RAPTOR)
configure_package_config_file(cmake/RAPTORConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/RAPTORConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/RAPTOR
  PATH_VARS CMAKE_INSTALL_DATADIR)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/RAPTORConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/RAPTORConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/RAPTORConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/RAPTOR)

if(RAPTOR_BUILD_EXAMPLES)
  add_subdirectory(Examples)
endif()

add_subdirectory(benchmarks)

if(RAPTOR_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()

if(RAPTOR_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
