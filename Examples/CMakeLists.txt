# Examples find the project's robot descriptions through RAPTOR_ROBOTS_DIR, so they run from any
# directory; each takes the URDF path (or a task file) on the command line to use another.
add_subdirectory(Kinova)
add_subdirectory(URDF)
