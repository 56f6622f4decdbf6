// The raptor Python module (_raptor; the raptor package re-exports it, python/raptor).
#include "Convert.h"
#include "KinovaCollisionSpheres.h"
#include "KinovaConstants.h"
#include "KinovaTrajectoryOptimizer.h"

namespace RAPTOR {
namespace python {

namespace {

VecX from_constants(const double (&values)[Kinova::NUM_JOINTS]) {
    return Eigen::Map<const VecX>(values, Kinova::NUM_JOINTS);
}

/// The Kinova Gen3 example's data: its URDF, limits, collision spheres and default scene, so
/// that Python composes the same problem as kinova_collision_avoidance_trajectory.
void bind_kinova(py::module_& m) {
    py::module_ k = m.def_submodule("kinova", "the Kinova Gen3 example's data");
    k.attr("urdf") = std::string(RAPTOR_ROBOTS_DIR) + "/kinova-gen3/gen3.urdf";
    k.attr("joint_limits_lower") = from_constants(Kinova::JOINT_LIMITS_LOWER);
    k.attr("joint_limits_upper") = from_constants(Kinova::JOINT_LIMITS_UPPER);
    k.attr("velocity_limits") = from_constants(Kinova::VELOCITY_LIMITS);
    k.attr("torque_limits") = from_constants(Kinova::TORQUE_LIMITS);
    k.def("collision_spheres", &Kinova::collision_spheres,
          "the project's spheres on the Gen3 (KinovaCollisionSpheres.h)");
    k.def(
        "default_scene",
        []() {
            const Kinova::TrajectoryTask t = Kinova::TrajectoryTask::default_scene();
            py::dict out;
            out["q0"] = t.q0;
            out["q_d0"] = t.q_d0;
            out["q_dd0"] = t.q_dd0;
            out["q_goal"] = t.q_goal;
            out["T"] = t.T;
            out["N"] = t.N;
            out["boxes"] = t.boxes;
            out["safety_margin"] = t.safety_margin;
            return name_space(out);
        },
        "the main example's scene: start, goal, T, N, boxes, safety margin");
}

}  // namespace

}  // namespace python
}  // namespace RAPTOR

PYBIND11_MODULE(_raptor, m) {
    using namespace RAPTOR::python;
    m.doc() = "RAPTOR: trajectory optimization for robot arms, with exact derivatives";
    // RaptorError is a ValueError: bad input (a file, a size, a value) is what it reports.
    py::register_exception<RAPTOR::RaptorError>(m, "RaptorError", PyExc_ValueError);
    bind_model(m);
    bind_trajectories(m);
    bind_blocks(m);
    bind_problem(m);
    bind_kinova(m);
}
