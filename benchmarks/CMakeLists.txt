# Benchmarks are never part of the tests' pass/fail; a smoke test only runs each binary briefly so
# that they keep building and running.
add_executable(raptor_instruction_counts InstructionCounts.cpp)
target_link_libraries(raptor_instruction_counts PRIVATE RAPTOR::raptor)
target_compile_definitions(raptor_instruction_counts PRIVATE RAPTOR_ROBOTS_DIR="${RAPTOR_ROBOTS_DIR}")
target_compile_options(raptor_instruction_counts PRIVATE -Wall -Wextra)
if(RAPTOR_BUILD_EXAMPLES)
  # The constraint blocks and full solves of the Kinova examples.
  target_link_libraries(raptor_instruction_counts PRIVATE kinova_trajectory_problem)
  target_include_directories(raptor_instruction_counts PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
    ${PROJECT_SOURCE_DIR}/Examples/Kinova/CollisionAvoidanceInverseKinematics
    ${PROJECT_SOURCE_DIR}/Examples/Kinova/MinimumTorqueTrajectory)
  target_compile_definitions(raptor_instruction_counts PRIVATE RAPTOR_WITH_EXAMPLE_PROBLEMS)
endif()

add_executable(raptor_reference_scene ReferenceScene.cpp)
target_link_libraries(raptor_reference_scene PRIVATE RAPTOR::raptor)
target_include_directories(raptor_reference_scene PRIVATE ${PROJECT_SOURCE_DIR}/Examples/Kinova ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(raptor_reference_scene PRIVATE RAPTOR_ROBOTS_DIR="${RAPTOR_ROBOTS_DIR}")
target_compile_options(raptor_reference_scene PRIVATE -Wall -Wextra)

find_package(benchmark QUIET)
if(benchmark_FOUND AND RAPTOR_BUILD_EXAMPLES)
  add_executable(raptor_benchmarks Benchmarks.cpp)
  target_link_libraries(raptor_benchmarks PRIVATE kinova_trajectory_problem benchmark::benchmark)
  target_include_directories(raptor_benchmarks PRIVATE
    ${PROJECT_SOURCE_DIR}/Examples/Kinova/CollisionAvoidanceInverseKinematics
    ${PROJECT_SOURCE_DIR}/Examples/Kinova/MinimumTorqueTrajectory)
  target_compile_definitions(raptor_benchmarks PRIVATE RAPTOR_ROBOTS_DIR="${RAPTOR_ROBOTS_DIR}")
  target_compile_options(raptor_benchmarks PRIVATE -Wall -Wextra)
else()
  message(STATUS "Google Benchmark (libbenchmark-dev) not found: raptor_benchmarks is not built")
endif()

if(RAPTOR_BUILD_EXAMPLES)
  # A program over every example problem (KinovaProblems.h, PlannerProblems.h).
  function(raptor_example_benchmark name source)
    add_executable(${name} ${source})
    target_link_libraries(${name} PRIVATE kinova_trajectory_problem ${ARGN})
    target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
      ${PROJECT_SOURCE_DIR}/Examples/Kinova/CollisionAvoidanceInverseKinematics
      ${PROJECT_SOURCE_DIR}/Examples/Kinova/MinimumTorqueTrajectory)
    target_compile_definitions(${name} PRIVATE RAPTOR_ROBOTS_DIR="${RAPTOR_ROBOTS_DIR}"
      RAPTOR_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/Examples")
    target_compile_options(${name} PRIVATE -Wall -Wextra)
  endfunction()
  # MUMPS against RAPTOR's KKT solver on every example problem (dmumps_c.h: libmumps-seq-dev,
  # which coinor-libipopt-dev brings).
  raptor_example_benchmark(raptor_solver_comparison SolverComparison.cpp ${CMAKE_DL_LIBS})
  # Certification for every t against the solve and the 1000-sample check, per example.
  raptor_example_benchmark(raptor_certification_cost CertificationCost.cpp)
endif()

if(RAPTOR_BUILD_EXAMPLES)
  # 100 random initial guesses on the main Kinova scene and the reference scene.
  add_executable(raptor_random_starts RandomStarts.cpp)
  target_link_libraries(raptor_random_starts PRIVATE kinova_trajectory_problem)
  target_include_directories(raptor_random_starts PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(raptor_random_starts PRIVATE RAPTOR_ROBOTS_DIR="${RAPTOR_ROBOTS_DIR}")
  target_compile_options(raptor_random_starts PRIVATE -Wall -Wextra)
endif()

# MotionBenchMaker (and any MoveIt-format problem set) through the MotionPlanner.
add_executable(raptor_motion_benchmark MotionBenchmark.cpp)
target_link_libraries(raptor_motion_benchmark PRIVATE RAPTOR::raptor)
target_compile_options(raptor_motion_benchmark PRIVATE -Wall -Wextra)
