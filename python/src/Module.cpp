// The raptor Python module (_raptor; the raptor package re-exports it, python/raptor).
#include "Convert.h"
#include "DataPaths.h"

PYBIND11_MODULE(_raptor, m) {
    using namespace RAPTOR::python;
    m.doc() = "RAPTOR: trajectory optimization for robot arms, with exact derivatives";
    // RaptorError is a ValueError: bad input (a file, a size, a value) is what it reports.
    py::register_exception<RAPTOR::RaptorError>(m, "RaptorError", PyExc_ValueError);
    m.attr("__version__") = RAPTOR::version();
    m.def("robots_directory", &RAPTOR::robots_directory,
          "the folder of the robot descriptions (RAPTOR_ROBOTS_DIR, else the module's own)");
    m.def("_set_robots_directory", &RAPTOR::set_robots_directory);
    bind_model(m);
    bind_trajectories(m);
    bind_blocks(m);
    bind_problem(m);
    bind_planning(m);
}
