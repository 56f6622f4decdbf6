# The YAML task files are read with yaml-cpp: a dependency of this example only, not of the library.
find_package(yaml-cpp REQUIRED)
add_library(urdf_planner_problem STATIC Planner.cpp PlannerTask.cpp)
target_link_libraries(urdf_planner_problem PUBLIC raptor_examples_common yaml-cpp)
target_include_directories(urdf_planner_problem PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(urdf_planner_problem PRIVATE -Wall -Wextra)
target_compile_definitions(urdf_planner_problem PRIVATE RAPTOR_ROBOTS_DIR="${RAPTOR_ROBOTS_DIR}")

add_executable(urdf_planner main.cpp)
target_link_libraries(urdf_planner PRIVATE urdf_planner_problem)
target_compile_options(urdf_planner PRIVATE -Wall -Wextra)
