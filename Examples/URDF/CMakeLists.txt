# The URDF planner's command line; the planner itself is the library's Planning component.
add_executable(urdf_planner main.cpp)
target_link_libraries(urdf_planner PRIVATE RAPTOR::raptor)
target_compile_options(urdf_planner PRIVATE -Wall -Wextra)
