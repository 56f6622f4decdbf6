# The YAML task files are read with yaml-cpp: a dependency of this example only, not of the library.
find_package(yaml-cpp REQUIRED)
add_executable(urdf_planner main.cpp Planner.cpp PlannerTask.cpp)
target_link_libraries(urdf_planner PRIVATE raptor_examples_common yaml-cpp)
target_compile_options(urdf_planner PRIVATE -Wall -Wextra)
target_compile_definitions(urdf_planner PRIVATE RAPTOR_ROBOTS_DIR="${RAPTOR_ROBOTS_DIR}")
