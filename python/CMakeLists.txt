# The raptor Python module: pybind11 (Debian pybind11-dev) around the library, the URDF planner
# and the Kinova example's data. The package folder raptor/ (Python) and the extension _raptor
# are laid out in the build tree as they are installed, so PYTHONPATH=<build>/python works.
set(RAPTOR_PYTHON_PACKAGE_DIR ${CMAKE_CURRENT_BINARY_DIR}/raptor)
pybind11_add_module(_raptor NO_EXTRAS src/Module.cpp src/BindModel.cpp src/BindTrajectories.cpp
  src/BindBlocks.cpp src/BindProblem.cpp)
target_link_libraries(_raptor PRIVATE RAPTOR::raptor urdf_planner_problem kinova_trajectory_problem)
target_include_directories(_raptor PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src
  ${PROJECT_SOURCE_DIR}/Examples/Kinova ${PROJECT_SOURCE_DIR}/Examples/Kinova/CollisionAvoidanceTrajectory)
target_compile_options(_raptor PRIVATE -Wall -Wextra)
target_compile_definitions(_raptor PRIVATE RAPTOR_ROBOTS_DIR="${RAPTOR_ROBOTS_DIR}")
set_target_properties(_raptor PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${RAPTOR_PYTHON_PACKAGE_DIR})
configure_file(raptor/__init__.py ${RAPTOR_PYTHON_PACKAGE_DIR}/__init__.py COPYONLY)

# cmake --install: <prefix>/lib/python3.X/site-packages/raptor (README: the PYTHONPATH line).
set(RAPTOR_PYTHON_INSTALL_DIR
  ${CMAKE_INSTALL_LIBDIR}/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/site-packages)
install(TARGETS _raptor LIBRARY DESTINATION ${RAPTOR_PYTHON_INSTALL_DIR}/raptor)
install(FILES raptor/__init__.py DESTINATION ${RAPTOR_PYTHON_INSTALL_DIR}/raptor)

if(RAPTOR_BUILD_TESTS)
  add_test(NAME python COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider
    ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(python PROPERTIES ENVIRONMENT
    "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};RAPTOR_BUILD_DIR=${PROJECT_BINARY_DIR};RAPTOR_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endif()

# The C++ side of the bindings' value tests (python/tests/test_values.py).
if(RAPTOR_BUILD_TESTS)
  add_executable(raptor_python_reference tests/reference_values.cpp)
  target_link_libraries(raptor_python_reference PRIVATE RAPTOR::raptor)
endif()

# The Python examples (Examples/python) run as tests too.
if(RAPTOR_BUILD_TESTS)
  foreach(example plan_kinova_box plan_urdf_task)
    add_test(NAME example_python_${example} COMMAND ${Python_EXECUTABLE}
      ${PROJECT_SOURCE_DIR}/Examples/python/${example}.py ${CMAKE_CURRENT_BINARY_DIR}/${example}.png)
    set_tests_properties(example_python_${example} PROPERTIES ENVIRONMENT
      "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};RAPTOR_ROBOTS=${RAPTOR_ROBOTS_DIR}")
  endforeach()
endif()

# cmake --install puts the module where the PYTHONPATH line of python/README.md finds it.
if(RAPTOR_BUILD_TESTS)
  set(RAPTOR_PYTHON_SCRATCH ${CMAKE_CURRENT_BINARY_DIR}/install_test)
  add_test(NAME python_install COMMAND sh -c
    "rm -rf '${RAPTOR_PYTHON_SCRATCH}' && '${CMAKE_COMMAND}' --install '${PROJECT_BINARY_DIR}' --prefix '${RAPTOR_PYTHON_SCRATCH}' > /dev/null && cd / && PYTHONPATH='${RAPTOR_PYTHON_SCRATCH}/${RAPTOR_PYTHON_INSTALL_DIR}' '${Python_EXECUTABLE}' -c 'import raptor; print(raptor.__file__, raptor.Model.from_urdf(raptor.kinova.urdf).nv)'")
  set_tests_properties(python_install PROPERTIES
    PASS_REGULAR_EXPRESSION "install_test/.*raptor/__init__.py 7")
endif()
