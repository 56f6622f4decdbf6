find_package(Boost 1.74 REQUIRED COMPONENTS unit_test_framework)

set(RAPTOR_TEST_DATA_DIR ${CMAKE_CURRENT_SOURCE_DIR}/data)

# The shared derivative checks (TrajectoryChecks.h, ConstraintChecks.h, CostChecks.h,
# OptimizerChecks.h): their bodies compiled once, not in every test file that uses them (half of
# such a file's compile time).
add_library(raptor_test_checks STATIC TrajectoryChecks.cpp ConstraintChecks.cpp CostChecks.cpp
  OptimizerChecks.cpp)
target_link_libraries(raptor_test_checks PUBLIC RAPTOR::raptor Boost::unit_test_framework)
target_compile_definitions(raptor_test_checks PUBLIC BOOST_TEST_DYN_LINK
  PRIVATE RAPTOR_ROBOTS_DIR="${RAPTOR_ROBOTS_DIR}" RAPTOR_TEST_DATA_DIR="${RAPTOR_TEST_DATA_DIR}")
target_include_directories(raptor_test_checks PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(raptor_test_checks PRIVATE -Wall -Wextra $<$<CONFIG:Release>:-O1>)

# The test files (tests/Model.cpp, ...) are compiled together into one executable, raptor_tests:
# as unity batches (RAPTOR_UNITY_BUILD) a batch instantiates Eigen's and Boost.Test's templates
# once for all its files, about half the compile time of one executable per file. Each file is
# one suite (test_<File>), and ctest runs it as the test <File>:
#   raptor_tests --run_test=test_Model
# (build/tests/raptor_tests --list_content lists them all). raptor_add_test(File) registers one.
set(RAPTOR_MBM_DIR ${PROJECT_SOURCE_DIR}/benchmarks/data/motionbenchmaker)
set(RAPTOR_MBM_PROBLEMS ${PROJECT_BINARY_DIR}/motionbenchmaker/problems)
set_property(GLOBAL PROPERTY RAPTOR_TEST_FILES "")
function(raptor_add_test name)
  set_property(GLOBAL APPEND PROPERTY RAPTOR_TEST_FILES ${name}.cpp)
  add_test(NAME ${name} COMMAND raptor_tests --run_test=test_${name})
endfunction()
# A test that must be a program of its own (NoAllocation replaces malloc for the whole process).
function(raptor_add_standalone_test name)
  add_executable(test_${name} ${name}.cpp)
  raptor_test_settings(test_${name})
  add_test(NAME ${name} COMMAND test_${name})
endfunction()
function(raptor_test_settings target)
  target_link_libraries(${target} PRIVATE RAPTOR::raptor raptor_test_checks Boost::unit_test_framework)
  # The test drivers at -O1 (the library they test stays -O3): a test file's own code is
  # checks and comparisons, and -O1 compiles it in two thirds of the time.
  # (GCC's -Wmaybe-uninitialized misfires inside Eigen at -O1; -O3 builds keep it.)
  target_compile_options(${target} PRIVATE $<$<CONFIG:Release>:-O1>
    $<$<AND:$<CONFIG:Release>,$<CXX_COMPILER_ID:GNU>>:-Wno-maybe-uninitialized>)
  target_compile_options(${target} PRIVATE -Wall -Wextra)
  target_compile_definitions(${target} PRIVATE BOOST_TEST_DYN_LINK
    RAPTOR_ROBOTS_DIR="${RAPTOR_ROBOTS_DIR}" RAPTOR_TEST_DATA_DIR="${RAPTOR_TEST_DATA_DIR}"
    RAPTOR_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/Examples" RAPTOR_MBM_DIR="${RAPTOR_MBM_DIR}"
    RAPTOR_MBM_PROBLEMS="${RAPTOR_MBM_PROBLEMS}")
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
    ${PROJECT_SOURCE_DIR}/Examples/Kinova)
  if(TARGET kinova_trajectory_problem)
    target_link_libraries(${target} PRIVATE kinova_trajectory_problem)
    target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR}/benchmarks
      ${PROJECT_SOURCE_DIR}/Examples/Kinova/CollisionAvoidanceInverseKinematics
      ${PROJECT_SOURCE_DIR}/Examples/Kinova/MinimumTorqueTrajectory)
  endif()
endfunction()

raptor_add_test(Model)
raptor_add_test(ModelOptions)
raptor_add_test(Spatial)

# The example must keep running: it is the README's first command until the optimizer lands.
add_test(NAME example_kinova_model_summary COMMAND kinova_model_summary)
set_tests_properties(example_kinova_model_summary PROPERTIES
  PASS_REGULAR_EXPRESSION "nq = 7, nv = 7")

# Install into a scratch prefix, then build and run a consumer project against it.
set(RAPTOR_CONSUMER_FLAGS "")
if(RAPTOR_SANITIZE)  # the consumer links the instrumented static library
  string(REPLACE ";" " " RAPTOR_CONSUMER_FLAGS "${RAPTOR_SANITIZER_FLAGS}")
endif()
add_test(NAME packaging
  COMMAND ${CMAKE_COMMAND} -DRAPTOR_BINARY_DIR=${PROJECT_BINARY_DIR}
          "-DCONSUMER_FLAGS=${RAPTOR_CONSUMER_FLAGS}" -DCONSUMER_CXX_COMPILER=${CMAKE_CXX_COMPILER}
          -DCONSUMER_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/packaging
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/packaging
          -P ${CMAKE_CURRENT_SOURCE_DIR}/packaging/run_packaging_test.cmake)
set_tests_properties(packaging PROPERTIES PASS_REGULAR_EXPRESSION
  "consumer: RAPTOR 0.2.0, licence BSD-3-Clause, 0.1 accepted: 0.*consumer: kinova_gen3 has 7 joints")

foreach(trajectory_test Trajectories Polynomial BezierCurves BSplineCurves ArmourBezierCurves FourierCurves Plain
        TrajectoryGroup TimeScaled)
  raptor_add_test(${trajectory_test})
endforeach()
raptor_add_test(RneaDerivatives)
raptor_add_test(RneaSecondDerivatives)
raptor_add_test(MimicJoints)
raptor_add_test(Regressor)
raptor_add_test(BaseParameters)
raptor_add_test(Identification)
raptor_add_test(ExcitationCost)
raptor_add_test(JointSamples)
raptor_add_test(LogCholesky)

# An independent implementation to compare with, for tests only (never linked by the library).
option(RAPTOR_TEST_WITH_KDL "Cross-check dynamics against KDL (liborocos-kdl-dev, libkdl-parser-dev)" ON)
if(RAPTOR_TEST_WITH_KDL)
  # kdl_parser's pkg-config file requires ROS packages that Debian does not ship as .pc files:
  # find its library directly.
  pkg_check_modules(OROCOS_KDL REQUIRED IMPORTED_TARGET orocos-kdl)
  find_library(KDL_PARSER_LIBRARY kdl_parser REQUIRED)
  find_library(TINYXML_LIBRARY tinyxml REQUIRED)
  find_library(TINYXML2_LIBRARY tinyxml2 REQUIRED)
  raptor_add_test(KdlComparison)
  # The benchmark's own verdict on planned trajectories: FCL (libfcl-dev, test-only) on the
  # collision meshes, KDL for torques. Release only: under the sanitizers the seven plans and
  # 7000 mesh checks take minutes, and the planner's code is exercised by MotionPlanner there.
  find_package(fcl REQUIRED)
  if(RAPTOR_SANITIZE)
    set_property(GLOBAL APPEND PROPERTY RAPTOR_TEST_FILES MotionBenchmarkCheck.cpp)
  else()
    raptor_add_test(MotionBenchmarkCheck)
  endif()
  set(RAPTOR_TEST_KDL_LIBRARIES ${KDL_PARSER_LIBRARY} PkgConfig::OROCOS_KDL
    ${TINYXML_LIBRARY} ${TINYXML2_LIBRARY} urdfdom::urdfdom_model fcl)
endif()

foreach(dynamics_test Rnea FrameKinematics)
  raptor_add_test(${dynamics_test})
endforeach()
raptor_add_test(ForwardKinematics)
raptor_add_test(InverseDynamics)

foreach(constraint_test TrajectoryLimits ControlPointLimits TorqueLimits)
  raptor_add_test(${constraint_test})
endforeach()
foreach(constraint_test KinematicsConstraints CollisionAvoidance TrajectoryTerminalConstraints)
  raptor_add_test(${constraint_test})
endforeach()
raptor_add_test(KinovaCollisionSpheres)
raptor_add_test(KinovaData)
raptor_add_test(Regrid)
raptor_add_test(CollisionGeometry)
raptor_add_test(MeshCover)
raptor_add_test(TriangleDistance)
# Certification for every t (Certification/): intervals and polynomial pieces, the limits, a
# whole problem.
foreach(certification_test PolynomialPieces CertifyLimits CertifyCollisions CertifyTorques Certify)
  raptor_add_test(${certification_test})
endforeach()
raptor_add_test(SignedDistance)

# MotionBenchMaker (benchmarks/data/motionbenchmaker): the problems extracted once into the build
# tree; the readers' tests load real scenes and requests from it.
if(NOT EXISTS ${RAPTOR_MBM_PROBLEMS}/box_panda/scene0001.yaml)
  file(ARCHIVE_EXTRACT INPUT ${RAPTOR_MBM_DIR}/panda/problems.tar.bz2
    DESTINATION ${PROJECT_BINARY_DIR}/motionbenchmaker)
endif()
foreach(moveit_test PlanningScene MotionPlanRequest Srdf MotionPlanner PoseInverseKinematics)
  raptor_add_test(${moveit_test})
endforeach()
raptor_add_test(Costs)
raptor_add_test(UserBlocks)

raptor_add_test(KktSolver)
raptor_add_test(Optimizer)
raptor_add_test(MinimumTime)
if(NOT RAPTOR_SANITIZE)
  # It replaces malloc to count calls, which AddressSanitizer's own malloc rules out.
  raptor_add_standalone_test(NoAllocation)
endif()

# The examples, as tests: Ipopt's derivative checker on each problem, then each solve (the
# executables exit non-zero unless Ipopt succeeds, the violation is <= 1e-6 and the 1000-sample
# check passes).
foreach(variant armour polynomial)
  set(flag "")
  if(variant STREQUAL "polynomial")
    set(flag "--polynomial")
  endif()
  add_test(NAME example_collision_avoidance_trajectory_${variant}_derivatives
    COMMAND kinova_collision_avoidance_trajectory ${flag} --derivative-test --N 8 --output ${CMAKE_CURRENT_BINARY_DIR}/out_${variant})
  set_tests_properties(example_collision_avoidance_trajectory_${variant}_derivatives PROPERTIES
    PASS_REGULAR_EXPRESSION "No errors detected by derivative checker")
  add_test(NAME example_collision_avoidance_trajectory_${variant}
    COMMAND kinova_collision_avoidance_trajectory ${flag} --quiet --output ${CMAKE_CURRENT_BINARY_DIR}/out_${variant})
endforeach()
# Coarse and fine grids whose solutions fail between the instances (a collision at N = 8, a
# velocity excess at N = 32) end clean on the 1000-sample check after the repair rounds.
foreach(N 8 32)
  add_test(NAME example_collision_avoidance_trajectory_polynomial_N${N}_repaired
    COMMAND kinova_collision_avoidance_trajectory --polynomial --quiet --N ${N}
            --output ${CMAKE_CURRENT_BINARY_DIR}/out_polynomial_N${N})
endforeach()
# Two threads give the same trajectory, to the last digit of the CSV, as the serial run.
set_tests_properties(example_collision_avoidance_trajectory_armour PROPERTIES FIXTURES_SETUP armour_serial)
add_test(NAME example_collision_avoidance_trajectory_armour_threads
  COMMAND sh -c "$<TARGET_FILE:kinova_collision_avoidance_trajectory> --quiet --threads 2 --output ${CMAKE_CURRENT_BINARY_DIR}/out_armour_threads && cmp ${CMAKE_CURRENT_BINARY_DIR}/out_armour_threads/trajectory.csv ${CMAKE_CURRENT_BINARY_DIR}/out_armour/trajectory.csv")
set_tests_properties(example_collision_avoidance_trajectory_armour_threads PROPERTIES FIXTURES_REQUIRED armour_serial)

foreach(example kinova_collision_avoidance_inverse_kinematics kinova_minimum_torque_trajectory)
  add_test(NAME example_${example}_derivatives COMMAND ${example} --derivative-test)
  set_tests_properties(example_${example}_derivatives PROPERTIES
    PASS_REGULAR_EXPRESSION "No errors detected by derivative checker")
endforeach()
add_test(NAME example_kinova_collision_avoidance_inverse_kinematics
  COMMAND kinova_collision_avoidance_inverse_kinematics --quiet)
add_test(NAME example_kinova_minimum_torque_trajectory
  COMMAND kinova_minimum_torque_trajectory --quiet --output ${CMAKE_CURRENT_BINARY_DIR}/out_minimum_torque)
# The fastest motion of the main scene (T free): it must solve, be feasible and pass the
# 1000-sample check (the exit code says so); the derivative checker on a coarse grid.
add_test(NAME example_kinova_fastest_trajectory
  COMMAND kinova_fastest_trajectory --quiet --output ${CMAKE_CURRENT_BINARY_DIR}/out_fastest)
add_test(NAME example_kinova_fastest_trajectory_derivatives
  COMMAND kinova_fastest_trajectory --derivative-test --N 8 --output ${CMAKE_CURRENT_BINARY_DIR}/out_fastest_derivatives)
set_tests_properties(example_kinova_fastest_trajectory_derivatives PROPERTIES
  PASS_REGULAR_EXPRESSION "No errors detected by derivative checker")

# The URDF planner: both task files solve (Kinova Gen3, Franka Panda), the derivative checker
# passes on the Panda task, and bad task files give a message naming the field.
set(TASKS ${PROJECT_SOURCE_DIR}/Examples/URDF/tasks)
add_test(NAME example_urdf_planner_kinova COMMAND urdf_planner ${TASKS}/kinova_gen3.yaml --quiet
  --output ${CMAKE_CURRENT_BINARY_DIR}/out_urdf_kinova)
add_test(NAME example_urdf_planner_panda COMMAND urdf_planner ${TASKS}/franka_panda.yaml --quiet
  --output ${CMAKE_CURRENT_BINARY_DIR}/out_urdf_panda)
set_tests_properties(example_urdf_planner_panda PROPERTIES FIXTURES_SETUP panda_serial)
add_test(NAME example_urdf_planner_panda_threads
  COMMAND sh -c "$<TARGET_FILE:urdf_planner> ${TASKS}/franka_panda.yaml --quiet --threads 2 --output ${CMAKE_CURRENT_BINARY_DIR}/out_urdf_panda_threads && cmp ${CMAKE_CURRENT_BINARY_DIR}/out_urdf_panda_threads/trajectory.csv ${CMAKE_CURRENT_BINARY_DIR}/out_urdf_panda/trajectory.csv")
set_tests_properties(example_urdf_planner_panda_threads PROPERTIES FIXTURES_REQUIRED panda_serial)
# The fastest Panda motion (duration: free) solves and passes the 1000-sample check; the
# derivative checker passes on it.
add_test(NAME example_urdf_planner_panda_fastest COMMAND urdf_planner ${TASKS}/franka_panda_fastest.yaml
  --quiet --output ${CMAKE_CURRENT_BINARY_DIR}/out_urdf_panda_fastest)
add_test(NAME example_urdf_planner_panda_fastest_derivatives COMMAND urdf_planner
  ${TASKS}/franka_panda_fastest.yaml --derivative-test --N 4)
set_tests_properties(example_urdf_planner_panda_fastest_derivatives PROPERTIES
  PASS_REGULAR_EXPRESSION "No errors detected by derivative checker")
# The Panda described with a mimic gripper and collision primitives: fingers locked, spheres from
# the URDF's <collision> elements; it solves and passes the 1000-sample check.
add_test(NAME example_urdf_planner_panda_gripper COMMAND urdf_planner ${TASKS}/franka_panda_gripper.yaml
  --quiet --output ${CMAKE_CURRENT_BINARY_DIR}/out_urdf_panda_gripper)
# The same Panda with its mimic finger as a DOF (8 DOFs on 9 bodies): the gripper opens during the
# swing; the derivative checker runs on it too.
add_test(NAME example_urdf_planner_panda_mimic_fingers COMMAND urdf_planner
  ${TASKS}/franka_panda_mimic_fingers.yaml --quiet --output ${CMAKE_CURRENT_BINARY_DIR}/out_urdf_panda_mimic)
add_test(NAME example_urdf_planner_panda_mimic_fingers_derivatives COMMAND urdf_planner
  ${TASKS}/franka_panda_mimic_fingers.yaml --derivative-test --N 4)
set_tests_properties(example_urdf_planner_panda_mimic_fingers_derivatives PROPERTIES
  PASS_REGULAR_EXPRESSION "No errors detected by derivative checker")
add_test(NAME example_urdf_planner_panda_derivatives COMMAND urdf_planner ${TASKS}/franka_panda.yaml
  --derivative-test --N 4)
set_tests_properties(example_urdf_planner_panda_derivatives PROPERTIES
  PASS_REGULAR_EXPRESSION "No errors detected by derivative checker")
foreach(case "missing_goal:missing_goal.yaml: goal: missing" "unknown_frame:robot.end_effector: unknown frame 'gripper_tip'"
        "wrong_size:start.q: has 6 values, expected 7" "missing_urdf:robot.urdf: missing"
        "bad_obstacle:obstacles.0..box.half_sizes: missing" "bad_trajectory_type:trajectory.type: 'spline'"
        "goal_not_a_map:goal: expected a map" "bad_instances:trajectory.instances: 1e.300, expected a whole number"
        "free_duration_armour:trajectory.duration: free needs type: polynomial"
        "bad_acceleration:limits.acceleration.2.: 0, expected > 0"
        "bad_duration_bounds:trajectory.duration_bounds: expected .lo, hi. with 0 < lo < hi, got .2, 0.5."
        "unknown_locked_joint:robot.locked_joints: .*panda_mimic.urdf: locked_joints: unknown joint 'panda_finger_joint3'"
        "locked_mimic_alone:robot.locked_joints: .*panda_mimic.urdf: locked_joints: 'panda_finger_joint2' mimics 'panda_finger_joint1', which is not locked: lock 'panda_finger_joint1' instead")
  string(REPLACE ":" ";" parts "${case}")
  list(GET parts 0 name)
  list(SUBLIST parts 1 -1 message_parts)
  string(REPLACE ";" ":" message "${message_parts}")
  add_test(NAME urdf_planner_bad_task_${name} COMMAND urdf_planner ${RAPTOR_TEST_DATA_DIR}/tasks/${name}.yaml)
  set_tests_properties(urdf_planner_bad_task_${name} PROPERTIES PASS_REGULAR_EXPRESSION "${message}")
endforeach()

# Benchmarks are not pass/fail; these smoke tests only keep them building and running.
add_test(NAME benchmark_smoke_instruction_counts COMMAND raptor_instruction_counts rnea_weighted_hessian 3)
add_test(NAME benchmark_smoke_instruction_counts_trajectory COMMAND raptor_instruction_counts
  inverse_dynamics_weighted_hessian_n16 1)
add_test(NAME benchmark_smoke_reference_scene COMMAND raptor_reference_scene 1)
if(TARGET raptor_certification_cost)
  add_test(NAME benchmark_smoke_certification_cost COMMAND raptor_certification_cost --repeats 1
    --problems armour)
  set_tests_properties(benchmark_smoke_certification_cost PROPERTIES
    PASS_REGULAR_EXPRESSION "armour .* 4 certified, 0 violated, 0 undecided")
endif()
# Any arm, not the Panda alone: the benchmark program on the Kinova Gen3's planning files
# (benchmarks/gen3_planning_files.py): its spheres, its SRDF, four MoveIt problems.
add_test(NAME motion_benchmark_gen3 COMMAND raptor_motion_benchmark
  --robot ${RAPTOR_ROBOTS_DIR}/kinova-gen3/gen3_spherized.urdf
  --srdf ${RAPTOR_ROBOTS_DIR}/kinova-gen3/gen3.srdf
  --dynamics ${RAPTOR_ROBOTS_DIR}/kinova-gen3/gen3.urdf
  --problems ${PROJECT_SOURCE_DIR}/benchmarks/data/gen3
  --output ${PROJECT_BINARY_DIR}/motion_benchmark_gen3 --threads 2 --time-limit 60)
set_tests_properties(motion_benchmark_gen3 PROPERTIES
  PASS_REGULAR_EXPRESSION "solved 4 of 4 \\(100.0 %\\)")
if(TARGET raptor_solver_comparison)
  add_test(NAME benchmark_smoke_solver_comparison COMMAND raptor_solver_comparison --repeats 1
    --problems reference_scene,minimum_torque)
  set_tests_properties(benchmark_smoke_solver_comparison PROPERTIES PASS_REGULAR_EXPRESSION "raptor vs mumps")
endif()
if(TARGET raptor_random_starts)
  add_test(NAME benchmark_smoke_random_starts COMMAND raptor_random_starts 2 reference repair)
  set_tests_properties(benchmark_smoke_random_starts PROPERTIES PASS_REGULAR_EXPRESSION "solved 2 ")
endif()
# Ipopt's setup failures are reported as such (not as an error of a later component).
add_test(NAME example_reports_ipopt_setup_failure COMMAND kinova_collision_avoidance_trajectory
  --quiet --linear-solver ma57)
set_tests_properties(example_reports_ipopt_setup_failure PROPERTIES
  PASS_REGULAR_EXPRESSION "Ipopt did not solve: Invalid_Option")
if(TARGET raptor_benchmarks)
  add_test(NAME benchmark_smoke_google_benchmark COMMAND raptor_benchmarks
    --benchmark_filter=BM_Rnea$|BM_FrameJacobian|BM_ConstraintBlock/3|WeightedHessianN16 --benchmark_min_time=0.001)
endif()
raptor_add_test(ParallelFor)

# RAPTOR's KKT solver inside Ipopt, against MUMPS, on every example problem; two threads.
raptor_add_test(KktSolverInIpopt)
raptor_add_test(IpoptClock)

# The trajectory viewer in headless Chromium (Debian chromium; the browser cases pass with a
# message where it is absent).
find_program(RAPTOR_CHROMIUM_EXECUTABLE NAMES chromium chromium-browser PATHS /usr/bin)
if(NOT RAPTOR_CHROMIUM_EXECUTABLE)
  set(RAPTOR_CHROMIUM_EXECUTABLE "")
  message(STATUS "Chromium not found: the viewer test checks the page without a browser")
endif()
raptor_add_test(Viewer)


# Verification on a fine grid and repair of solutions (Optimizer::solve).
raptor_add_test(Repair)

# System identification: the exciting trajectory's exact derivatives through Ipopt's checker
# (a coarse grid; the full T = 10 s, N = 128 solve takes minutes and is run by hand, see
# Examples/Kinova/SystemIdentification/README.md); identification from the shipped data set,
# which must recover the payload (exit status), and the payload problem's derivative checker.
add_test(NAME example_kinova_exciting_trajectory_derivatives
  COMMAND kinova_exciting_trajectory --derivative-test --N 16 --harmonics 2)
set_tests_properties(example_kinova_exciting_trajectory_derivatives PROPERTIES
  PASS_REGULAR_EXPRESSION "No errors detected by derivative checker")
add_test(NAME example_kinova_identification
  COMMAND kinova_identification --output ${CMAKE_CURRENT_BINARY_DIR}/out_identification)
# A user's log (here simulated with another payload, 1.5 kg) is not graded against the shipped
# simulation's 1.2 kg truth: the estimate and its standard errors, exit 0; --truth simulated
# grades it against what --simulate used.
set(RAPTOR_OTHER_PAYLOAD ${CMAKE_CURRENT_BINARY_DIR}/out_identification/payload_1.5kg.csv)
add_test(NAME example_kinova_identification_user_data COMMAND sh -c
  "mkdir -p '${CMAKE_CURRENT_BINARY_DIR}/out_identification' && $<TARGET_FILE:kinova_identification> --simulate '${RAPTOR_OTHER_PAYLOAD}' --payload-mass 1.5 && $<TARGET_FILE:kinova_identification> --data '${RAPTOR_OTHER_PAYLOAD}' --output '${CMAKE_CURRENT_BINARY_DIR}/out_identification/user' && $<TARGET_FILE:kinova_identification> --data '${RAPTOR_OTHER_PAYLOAD}' --truth simulated --payload-mass 1.5 --output '${CMAKE_CURRENT_BINARY_DIR}/out_identification/user' | grep -E 'true 1.5000|graded'")
set_tests_properties(example_kinova_identification_user_data PROPERTIES
  PASS_REGULAR_EXPRESSION "mass   1\\.50[0-9]* kg \\+- [0-9.]+\n.*true 1\\.5000, error 0\\.[0-9]+%.*graded against the simulation's known answer: within"
  FAIL_REGULAR_EXPRESSION "true 1\\.2000")
add_test(NAME example_kinova_identification_derivatives
  COMMAND kinova_identification --derivative-test)
set_tests_properties(example_kinova_identification_derivatives PROPERTIES
  PASS_REGULAR_EXPRESSION "No errors detected by derivative checker.*No errors detected by derivative checker")

# The longest tests start first, so that ctest -j2 balances on a fresh clone (no timing history):

# COST is ctest's estimate in seconds (measured under the sanitizers, where they take longest).
foreach(entry
    "example_kinova_fastest_trajectory:60" "Viewer:25" "MotionBenchmarkCheck:25" "Repair:24" "Optimizer:20"
    "example_kinova_exciting_trajectory_derivatives:20" "example_urdf_planner_panda_derivatives:15"
    "example_urdf_planner_panda_fastest:15" "packaging:14" "ExcitationCost:13"
    "KktSolverInIpopt:10")
  string(REPLACE ":" ";" parts "${entry}")
  list(GET parts 0 name)
  list(GET parts 1 cost)
  if(TEST ${name})
    set_tests_properties(${name} PROPERTIES COST ${cost})
  endif()
endforeach()

# The test executable: every file raptor_add_test registered, with TestMain.cpp (Boost.Test's
# main) first.
get_property(raptor_test_files GLOBAL PROPERTY RAPTOR_TEST_FILES)
add_executable(raptor_tests TestMain.cpp ${raptor_test_files})
raptor_test_settings(raptor_tests)
target_link_libraries(raptor_tests PRIVATE yaml-cpp ${RAPTOR_TEST_KDL_LIBRARIES})
target_compile_definitions(raptor_tests PRIVATE RAPTOR_CHROMIUM="${RAPTOR_CHROMIUM_EXECUTABLE}"
  RAPTOR_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}" RAPTOR_TEST_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
if(RAPTOR_UNITY_BUILD)
  # Batches of 6 files: 8 batches, which two cores share evenly.
  set_target_properties(raptor_tests PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 6)
endif()

if(RAPTOR_SANITIZE)
  # A report fails a test even where the test passes on a regular expression (which would
  # otherwise ignore the exit code).
  get_directory_property(raptor_all_tests TESTS)
  set_tests_properties(${raptor_all_tests} PROPERTIES
    FAIL_REGULAR_EXPRESSION "ERROR: AddressSanitizer;ERROR: LeakSanitizer;runtime error:"
    ENVIRONMENT "ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1;UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1")
endif()
