# Examples run from any directory: robot descriptions are found through RAPTOR_ROBOTS_DIR, and
# each takes --urdf PATH to use another file.
# What the Kinova examples share: KinovaConstants.h, KinovaCollisionSpheres.h (this folder).
add_library(raptor_examples_common INTERFACE)
target_link_libraries(raptor_examples_common INTERFACE RAPTOR::raptor)
target_include_directories(raptor_examples_common INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})

function(raptor_add_example target)
  add_executable(${target} ${ARGN})
  target_link_libraries(${target} PRIVATE raptor_examples_common)
  target_compile_options(${target} PRIVATE -Wall -Wextra)
  target_compile_definitions(${target} PRIVATE RAPTOR_ROBOTS_DIR="${RAPTOR_ROBOTS_DIR}")
endfunction()

raptor_add_example(kinova_model_summary ModelSummary/main.cpp)

add_library(kinova_trajectory_problem STATIC CollisionAvoidanceTrajectory/KinovaTrajectoryOptimizer.cpp)
target_link_libraries(kinova_trajectory_problem PUBLIC raptor_examples_common)
target_include_directories(kinova_trajectory_problem PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/CollisionAvoidanceTrajectory)
raptor_add_example(kinova_collision_avoidance_trajectory CollisionAvoidanceTrajectory/main.cpp)
target_link_libraries(kinova_collision_avoidance_trajectory PRIVATE kinova_trajectory_problem)

raptor_add_example(kinova_collision_avoidance_inverse_kinematics CollisionAvoidanceInverseKinematics/main.cpp)
target_include_directories(kinova_collision_avoidance_inverse_kinematics PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/CollisionAvoidanceInverseKinematics)
target_link_libraries(kinova_collision_avoidance_inverse_kinematics PRIVATE kinova_trajectory_problem)
raptor_add_example(kinova_minimum_torque_trajectory MinimumTorqueTrajectory/main.cpp)
target_include_directories(kinova_minimum_torque_trajectory PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/MinimumTorqueTrajectory)
raptor_add_example(kinova_fastest_trajectory FastestTrajectory/main.cpp)
target_include_directories(kinova_fastest_trajectory PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/FastestTrajectory)
target_link_libraries(kinova_fastest_trajectory PRIVATE kinova_trajectory_problem)

# System identification (Examples/Kinova/SystemIdentification/README.md).
raptor_add_example(kinova_exciting_trajectory SystemIdentification/exciting_trajectory.cpp)
target_include_directories(kinova_exciting_trajectory PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/SystemIdentification)
raptor_add_example(kinova_identification SystemIdentification/identification.cpp)
target_include_directories(kinova_identification PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/SystemIdentification)
target_compile_definitions(kinova_identification PRIVATE
  RAPTOR_SYSTEM_IDENTIFICATION_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/SystemIdentification/data")
