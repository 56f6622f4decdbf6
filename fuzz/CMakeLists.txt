# libFuzzer harnesses (clang only: configure with CXX=clang++ -DRAPTOR_BUILD_FUZZERS=ON; the
# top-level CMakeLists instruments everything with -fsanitize=fuzzer-no-link,address,undefined).
# .ci/fuzz runs each for a bounded time on the seed corpus.
# The harnesses get coverage instrumentation too (CMakeLists.txt: RAPTOR_FUZZER_COVERAGE).
add_compile_options(${RAPTOR_FUZZER_COVERAGE})
add_executable(fuzz_urdf FuzzUrdf.cpp)
target_link_libraries(fuzz_urdf PRIVATE RAPTOR::raptor)
target_link_options(fuzz_urdf PRIVATE -fsanitize=fuzzer)

add_executable(fuzz_planner_task FuzzPlannerTask.cpp)
target_link_libraries(fuzz_planner_task PRIVATE RAPTOR::raptor)
target_link_options(fuzz_planner_task PRIVATE -fsanitize=fuzzer)

add_executable(fuzz_moveit_files FuzzMoveItFiles.cpp)
target_link_libraries(fuzz_moveit_files PRIVATE RAPTOR::raptor)
target_link_options(fuzz_moveit_files PRIVATE -fsanitize=fuzzer)
target_compile_definitions(fuzz_moveit_files PRIVATE
  RAPTOR_FUZZ_PANDA_URDF="${PROJECT_SOURCE_DIR}/benchmarks/data/motionbenchmaker/panda/panda.urdf")
