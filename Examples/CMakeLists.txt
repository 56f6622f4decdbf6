# Examples find the project's robot descriptions through this definition, so they run from any
# directory; each takes the URDF path as its first argument to override it.
add_subdirectory(Kinova)
