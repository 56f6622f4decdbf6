// Constraint and cost blocks: every C++ class, and blocks written in Python.
#include "BindBlocks.h"

namespace RAPTOR {
namespace python {

namespace {
thread_local std::exception_ptr pending_python_error;
}  // namespace

void record_python_error() {
    if (!pending_python_error) {
        pending_python_error = std::current_exception();
    }
}

std::exception_ptr take_python_error() {
    std::exception_ptr error = pending_python_error;
    pending_python_error = nullptr;
    return error;
}

bool python_error_pending() {
    return static_cast<bool>(pending_python_error);
}

namespace {

/// Calls a Python method of `self` with the GIL held; a Python exception is recorded (the
/// solve stops at Ipopt's next iteration and solve() re-raises it) and rethrown as a C++
/// error, which the Optimizer's callback turns into a failed evaluation.
template <typename Result, typename... Args>
Result call_python(py::handle self, const char* method, Args&&... args) {
    py::gil_scoped_acquire gil;
    try {
        return self.attr(method)(std::forward<Args>(args)...).template cast<Result>();
    } catch (...) {
        record_python_error();
        throw;
    }
}

void check_shape(const std::string& who, const char* what, Eigen::Index rows, Eigen::Index cols,
                 Eigen::Index want_rows, Eigen::Index want_cols) {
    if (rows != want_rows || cols != want_cols) {
        try {
            throw RaptorError(who + ": " + what + " returned shape (" + std::to_string(rows) +
                              ", " + std::to_string(cols) + "), expected (" +
                              std::to_string(want_rows) + ", " + std::to_string(want_cols) + ")");
        } catch (...) {
            record_python_error();
            throw;
        }
    }
}

/// A Python block's on_grid(grid): the block it returns (a raptor.Constraint / raptor.Cost, whose
/// Python object the new C++ block then owns, or a C++ block), nullptr without the method or for
/// None. The GIL is taken: the solve runs without it.
template <typename Block, typename PythonBlock>
std::shared_ptr<Block> python_on_grid(py::handle self, Regrid& grid) {
    py::gil_scoped_acquire gil;
    try {
        if (!py::hasattr(self, "on_grid")) {
            return nullptr;
        }
        py::object fresh =
            self.attr("on_grid")(py::cast(&grid, py::return_value_policy::reference));
        if (fresh.is_none()) {
            return nullptr;
        }
        const bool written_in_python = py::hasattr(fresh, "_block");
        std::shared_ptr<Block> block = (written_in_python ? fresh.attr("_block") : fresh)
                                           .template cast<std::shared_ptr<Block>>();
        if (auto* python_block = dynamic_cast<PythonBlock*>(block.get())) {
            // The C++ block now owns its Python object (released with the GIL held); the
            // object's own reference to the block goes, so that the two make no cycle.
            python_block->owner =
                std::shared_ptr<py::object>(new py::object(std::move(fresh)), [](py::object* o) {
                    py::gil_scoped_acquire again;
                    delete o;
                });
            if (written_in_python) {
                py::delattr(*python_block->owner, "_block");
            }
        }
        return block;
    } catch (...) {
        record_python_error();
        throw;
    }
}

}  // namespace

std::shared_ptr<Constraints> PythonConstraint::on_grid(Regrid& grid) const {
    return python_on_grid<Constraints, PythonConstraint>(self_, grid);
}

int PythonConstraint::row_instance(int k) const {
    {
        py::gil_scoped_acquire gil;
        if (!py::hasattr(self_, "row_instance")) {
            return Constraints::row_instance(k);
        }
    }
    return call_python<int>(self_, "row_instance", k);
}

std::string PythonConstraint::row_description(int k) const {
    {
        py::gil_scoped_acquire gil;
        if (!py::hasattr(self_, "row_description")) {
            return Constraints::row_description(k);
        }
    }
    return call_python<std::string>(self_, "row_description", k);
}

std::shared_ptr<Costs> PythonCost::on_grid(Regrid& grid) const {
    return python_on_grid<Costs, PythonCost>(self_, grid);
}

PythonConstraint::PythonConstraint(py::handle self, std::string name, int m, int varLength,
                                   const std::vector<std::pair<int, int>>& pattern)
    : Constraints(std::move(name), m, varLength), self_(self) {
    if (pattern.empty()) {
        std::vector<int> all(varLength);
        for (int c = 0; c < varLength; c++) {
            all[c] = c;
        }
        for (int k = 0; k < m; k++) {
            declare_row(k, all);
        }
    } else {
        for (const auto& [row, column] : pattern) {
            if (row < 0 || row >= m || column < 0 || column >= varLength) {
                throw RaptorError(this->name + ": pattern entry (" + std::to_string(row) + ", " +
                                  std::to_string(column) + ") is outside (" + std::to_string(m) +
                                  ", " + std::to_string(varLength) + ")");
            }
            declare_row(row, {column});
        }
    }
    finish_pattern();
}

void PythonConstraint::evaluate(const VecX& z, bool compute_derivatives, bool compute_hessian) {
    const VecX value = call_python<VecX>(self_, "value", z);
    check_shape(name, "value(z)", value.size(), 1, m, 1);
    g = value;
    if (compute_derivatives) {
        const MatX J = call_python<MatX>(self_, "jacobian", z);
        check_shape(name, "jacobian(z)", J.rows(), J.cols(), m, varLength);
        pg_pz = J;
    }
    if (compute_hessian) {
        VecX unit = VecX::Zero(m);
        for (int k = 0; k < m; k++) {
            unit(k) = 1.0;
            const MatX H = call_python<MatX>(self_, "hessian", z, unit);
            check_shape(name, "hessian(z, lam)", H.rows(), H.cols(), varLength, varLength);
            pg_pz_pz(k) = H;
            unit(k) = 0.0;
        }
    }
}

void PythonConstraint::weighted_hessian(const VecX& z, const VecX& lambda, MatX& H) {
    const MatX Hw = call_python<MatX>(self_, "hessian", z, lambda);
    check_shape(name, "hessian(z, lam)", Hw.rows(), Hw.cols(), varLength, varLength);
    H += Hw;
}

void PythonConstraint::fill_bounds() {
    py::gil_scoped_acquire gil;  // the tuple lives (and dies) with the GIL held
    try {
        const py::tuple bounds = self_.attr("bounds")();
        if (bounds.size() != 2) {
            throw RaptorError(name + ": bounds() must return (lower, upper)");
        }
        g_lb = bounds[0].cast<VecX>();
        g_ub = bounds[1].cast<VecX>();
    } catch (...) {
        record_python_error();
        throw;
    }
}

PythonCost::PythonCost(py::handle self, std::string name, int varLength)
    : Costs(std::move(name), varLength), self_(self) {}

void PythonCost::evaluate(const VecX& z, bool compute_derivatives, bool compute_hessian) {
    f = call_python<double>(self_, "value", z);
    if (compute_derivatives) {
        const VecX gradient = call_python<VecX>(self_, "gradient", z);
        check_shape(name, "gradient(z)", gradient.size(), 1, varLength, 1);
        grad_f = gradient;
    }
    if (compute_hessian) {
        const MatX H = call_python<MatX>(self_, "hessian", z);
        check_shape(name, "hessian(z)", H.rows(), H.cols(), varLength, varLength);
        hess_f = H;
    }
}

namespace {

Eigen::Matrix3d identity() {
    return Eigen::Matrix3d::Identity();
}

/// compute(z, derivatives, hessian) of a block, with z checked by vector_arg, without the GIL.
template <typename Block>
void compute_with(Block& block, py::handle z, bool derivatives, bool hessian) {
    const VecX x = vector_arg(z, "z");
    py::gil_scoped_release unlocked;
    block.compute(x, derivatives, hessian);
}

}  // namespace

void bind_blocks(py::module_& m) {
    // Trajectory-level kinematics and dynamics, which blocks and costs share.
    py::class_<InverseDynamics, std::shared_ptr<InverseDynamics>>(
        m, "InverseDynamics", "tau(t_i) along a trajectory, with derivatives w.r.t. z")
        .def(py::init([](std::shared_ptr<Model> model, std::shared_ptr<Trajectories> traj) {
                 return std::make_shared<InverseDynamics>(model, traj);
             }),
             py::arg("model"), py::arg("traj"))
        .def("compute", &compute_with<InverseDynamics>, py::arg("z"), py::arg("derivatives") = true,
             py::arg("hessian") = false)
        .def("set_num_threads", &InverseDynamics::set_num_threads, py::arg("threads"))
        .def_property_readonly(
            "tau",
            [](const InverseDynamics& d) { return stack_vectors(d.tau, d.traj->N, d.model->nv()); })
        .def_property_readonly("ptau_pz", [](const InverseDynamics& d) {
            return stack_matrices(d.ptau_pz, d.traj->N, d.model->nv(), d.traj->varLength);
        });
    py::class_<ForwardKinematics, std::shared_ptr<ForwardKinematics>>(
        m, "ForwardKinematics", "A frame's pose along a trajectory, with derivatives w.r.t. z")
        .def(
            py::init([](std::shared_ptr<Model> model, std::shared_ptr<Trajectories> traj,
                        const std::string& frame, std::optional<Eigen::Vector3d> offset_translation,
                        std::optional<Eigen::Matrix3d> offset_rotation) {
                return std::make_shared<ForwardKinematics>(
                    model, traj, frame, make_transform(offset_translation, offset_rotation));
            }),
            py::arg("model"), py::arg("traj"), py::arg("frame"),
            py::arg("offset_translation") = py::none(), py::arg("offset_rotation") = py::none())
        .def("compute", &compute_with<ForwardKinematics>, py::arg("z"),
             py::arg("derivatives") = true, py::arg("hessian") = false)
        .def_property_readonly(
            "position",
            [](const ForwardKinematics& k) { return stack_vectors(k.position, k.traj->N, 3); })
        .def_property_readonly("rotation",
                               [](const ForwardKinematics& k) {
                                   std::vector<MatX> R(k.traj->N);
                                   for (int i = 0; i < k.traj->N; i++) {
                                       R[i] = k.rotation(i);
                                   }
                                   return stack(R);
                               })
        .def_property_readonly("pp_pz", [](const ForwardKinematics& k) {
            return stack_matrices(k.pp_pz, k.traj->N, 3, k.traj->varLength);
        });

    // Obstacles and spheres.
    py::class_<BoxObstacle>(m, "BoxObstacle")
        .def(py::init([](const Eigen::Vector3d& center, const Eigen::Vector3d& half_sizes,
                         std::optional<Eigen::Matrix3d> rotation, const std::string& name) {
                 BoxObstacle b;
                 b.center = center;
                 b.half_sizes = half_sizes;
                 b.rotation = rotation ? *rotation : identity();
                 b.name = name;
                 return b;
             }),
             py::arg("center"), py::arg("half_sizes"), py::arg("rotation") = py::none(),
             py::arg("name") = "box")
        .def_readwrite("center", &BoxObstacle::center)
        .def_readwrite("half_sizes", &BoxObstacle::half_sizes)
        .def_readwrite("rotation", &BoxObstacle::rotation)
        .def_readwrite("name", &BoxObstacle::name);
    py::class_<SphereObstacle>(m, "SphereObstacle")
        .def(py::init([](const Eigen::Vector3d& center, double radius, const std::string& name) {
                 return SphereObstacle{center, radius, name};
             }),
             py::arg("center"), py::arg("radius"), py::arg("name") = "sphere")
        .def_readwrite("center", &SphereObstacle::center)
        .def_readwrite("radius", &SphereObstacle::radius)
        .def_readwrite("name", &SphereObstacle::name);
    py::class_<CylinderObstacle>(m, "CylinderObstacle",
                                 "A solid cylinder; its axis is the rotation's z")
        .def(py::init([](const Eigen::Vector3d& center, double radius, double length,
                         std::optional<Eigen::Matrix3d> rotation, const std::string& name) {
                 CylinderObstacle c;
                 c.center = center;
                 c.radius = radius;
                 c.half_length = length / 2;
                 c.rotation = rotation ? *rotation : identity();
                 c.name = name;
                 return c;
             }),
             py::arg("center"), py::arg("radius"), py::arg("length"),
             py::arg("rotation") = py::none(), py::arg("name") = "cylinder")
        .def_readwrite("center", &CylinderObstacle::center)
        .def_readwrite("radius", &CylinderObstacle::radius)
        .def_readwrite("half_length", &CylinderObstacle::half_length)
        .def_readwrite("rotation", &CylinderObstacle::rotation)
        .def_readwrite("name", &CylinderObstacle::name);
    py::class_<CollisionSphere>(m, "CollisionSphere", "A sphere on a robot frame")
        .def(py::init([](const std::string& frame, const Eigen::Vector3d& center, double radius,
                         const std::string& name) {
                 return CollisionSphere{frame, center, radius, name};
             }),
             py::arg("frame"), py::arg("center"), py::arg("radius"), py::arg("name") = "")
        .def_readwrite("frame", &CollisionSphere::frame)
        .def_readwrite("center", &CollisionSphere::center)
        .def_readwrite("radius", &CollisionSphere::radius)
        .def_readwrite("name", &CollisionSphere::name);
    m.def(
        "collision_spheres_from_urdf",
        [](std::shared_ptr<Model> model, double max_excess,
           const std::vector<std::string>& package_dirs, bool include_base) {
            SphereCoverSettings settings;
            settings.max_excess = max_excess;
            settings.package_dirs = package_dirs;
            settings.include_base = include_base;
            settings.print_warnings = false;
            const SphereCover cover = collision_spheres_from_urdf(*model, settings);
            return py::make_tuple(cover.spheres, cover.warnings);
        },
        py::arg("model"), py::arg("max_excess") = 0.03,
        py::arg("package_dirs") = std::vector<std::string>(), py::arg("include_base") = false,
        "(spheres, warnings) covering the URDF's <collision> geometry");
    m.def(
        "segment_spheres",
        [](std::shared_ptr<Model> model, double radius, double spacing) {
            return segment_spheres(*model, radius, spacing);
        },
        py::arg("model"), py::arg("radius"), py::arg("spacing"));

    // Constraint blocks.
    py::class_<Regrid>(m, "Regrid",
                       "A change of time grid, given to a block's on_grid(grid) during a solve's "
                       "fine-grid check and repairs (valid during that call only)")
        .def_property_readonly("tspan", &Regrid::tspan, "the new instants")
        .def("trajectory", &Regrid::trajectory, py::arg("old"),
             "the counterpart of a trajectory on the new instants (shared by all blocks)")
        .def("dynamics", &Regrid::dynamics, py::arg("old"),
             "the counterpart of an InverseDynamics (shared by all blocks)")
        .def("instance", &Regrid::instance, py::arg("old"), py::arg("i"),
             "where old's instance i lies in the new grid (same time), or -1")
        .def("instances", &Regrid::instances, py::arg("old"), py::arg("indices"));

    py::class_<Constraints, std::shared_ptr<Constraints>>(m, "Constraints",
                                                          "A block of rows g_lb <= g(z) <= g_ub")
        .def_readonly("name", &Constraints::name)
        .def_readonly("m", &Constraints::m)
        .def_readonly("varLength", &Constraints::varLength)
        .def("compute", &compute_with<Constraints>, py::arg("z"), py::arg("derivatives") = true,
             py::arg("hessian") = false)
        .def("compute_bounds", &Constraints::compute_bounds)
        .def_property_readonly("g", [](const Constraints& c) { return c.g; })
        .def_property_readonly("g_lb", [](const Constraints& c) { return c.g_lb; })
        .def_property_readonly("g_ub", [](const Constraints& c) { return c.g_ub; })
        .def_property_readonly("pg_pz", [](const Constraints& c) { return c.pg_pz; })
        .def_property_readonly("pg_pz_pz",
                               [](const Constraints& c) {
                                   if (c.pg_pz_pz.size() == 0) {
                                       throw RaptorError(c.name +
                                                         ": no Hessians yet: call compute(z, "
                                                         "hessian=True) first");
                                   }
                                   return stack_matrices(c.pg_pz_pz, c.m, c.varLength, c.varLength);
                               })
        .def(
            "weighted_hessian",
            [](Constraints& c, py::handle z, py::handle lam) {
                const VecX x = vector_arg(z, "z"), weights = vector_arg(lam, "lam");
                check_size(c.name + ".weighted_hessian", "z", x.size(), c.varLength);
                check_size(c.name + ".weighted_hessian", "lam", weights.size(), c.m);
                MatX H = MatX::Zero(c.varLength, c.varLength);
                {
                    py::gil_scoped_release unlocked;
                    c.weighted_hessian(x, weights, H);
                }
                return H;
            },
            py::arg("z"), py::arg("lam"))
        .def_readonly("jacobian_pattern", &Constraints::jacobian_pattern)
        .def("row_description", &Constraints::row_description, py::arg("k"))
        .def("violation", &Constraints::violation, py::arg("k"))
        .def("max_violation", [](const Constraints& c) { return c.max_violation(); });

    py::class_<TrajectoryLimits, Constraints, std::shared_ptr<TrajectoryLimits>>(
        m, "TrajectoryLimits");
    py::class_<JointLimits, TrajectoryLimits, std::shared_ptr<JointLimits>>(m, "JointLimits")
        .def(py::init<std::shared_ptr<Trajectories>, const VecX&, const VecX&,
                      std::vector<std::string>>(),
             py::arg("traj"), py::arg("lower"), py::arg("upper"),
             py::arg("joint_names") = std::vector<std::string>());
    py::class_<VelocityLimits, TrajectoryLimits, std::shared_ptr<VelocityLimits>>(m,
                                                                                  "VelocityLimits")
        .def(py::init<std::shared_ptr<Trajectories>, const VecX&, const VecX&,
                      std::vector<std::string>>(),
             py::arg("traj"), py::arg("lower"), py::arg("upper"),
             py::arg("joint_names") = std::vector<std::string>());
    py::class_<AccelerationLimits, TrajectoryLimits, std::shared_ptr<AccelerationLimits>>(
        m, "AccelerationLimits")
        .def(py::init<std::shared_ptr<Trajectories>, const VecX&, const VecX&,
                      std::vector<std::string>>(),
             py::arg("traj"), py::arg("lower"), py::arg("upper"),
             py::arg("joint_names") = std::vector<std::string>());
    py::class_<TorqueLimits, Constraints, std::shared_ptr<TorqueLimits>>(m, "TorqueLimits")
        .def(py::init<std::shared_ptr<InverseDynamics>, const VecX&, const VecX&>(),
             py::arg("dynamics"), py::arg("lower"), py::arg("upper"))
        .def(py::init<std::shared_ptr<InverseDynamics>, const VecX&>(), py::arg("dynamics"),
             py::arg("limit"));
    py::class_<CollisionAvoidance, Constraints, std::shared_ptr<CollisionAvoidance>>(
        m, "CollisionAvoidance")
        .def(py::init([](std::shared_ptr<Model> model, std::shared_ptr<Trajectories> traj,
                         std::vector<CollisionSphere> spheres, std::vector<BoxObstacle> boxes,
                         std::vector<SphereObstacle> sphere_obstacles, double safety_margin,
                         bool self_collision, std::vector<CylinderObstacle> cylinders,
                         const std::vector<std::pair<std::string, std::string>>& allowed_pairs,
                         bool skip_adjacent_bodies) {
                 CollisionSettings settings;
                 settings.safety_margin = safety_margin;
                 settings.self_collision = self_collision;
                 settings.skip_adjacent_bodies = skip_adjacent_bodies;
                 for (const auto& [a, b] : allowed_pairs) {
                     settings.allowed.allow(a, b);
                 }
                 return std::make_shared<CollisionAvoidance>(
                     model, traj, std::move(spheres),
                     Obstacles{std::move(boxes), std::move(sphere_obstacles), std::move(cylinders)},
                     settings);
             }),
             py::arg("model"), py::arg("traj"), py::arg("spheres"),
             py::arg("boxes") = std::vector<BoxObstacle>(),
             py::arg("sphere_obstacles") = std::vector<SphereObstacle>(),
             py::arg("safety_margin") = 0.0, py::arg("self_collision") = false,
             py::arg("cylinders") = std::vector<CylinderObstacle>(),
             py::arg("allowed_pairs") = std::vector<std::pair<std::string, std::string>>(),
             py::arg("skip_adjacent_bodies") = true)
        .def("set_num_threads", &CollisionAvoidance::set_num_threads, py::arg("threads"));
    py::class_<KinematicsConstraints, Constraints, std::shared_ptr<KinematicsConstraints>>(
        m, "KinematicsConstraints")
        .def(py::init([](std::shared_ptr<Model> model, std::shared_ptr<Trajectories> traj,
                         const std::string& frame, const std::vector<int>& time_indices,
                         std::optional<Eigen::Vector3d> target_position,
                         std::optional<Eigen::Matrix3d> target_rotation, double position_tolerance,
                         double rotation_tolerance) {
                 return std::make_shared<KinematicsConstraints>(
                     model, traj, frame, time_indices, target_position, target_rotation,
                     position_tolerance, rotation_tolerance);
             }),
             py::arg("model"), py::arg("traj"), py::arg("frame"), py::arg("time_indices"),
             py::arg("target_position") = py::none(), py::arg("target_rotation") = py::none(),
             py::arg("position_tolerance") = 0.0, py::arg("rotation_tolerance") = 0.0);
    py::class_<LinearConstraints, Constraints, std::shared_ptr<LinearConstraints>>(
        m, "LinearConstraints")
        .def(py::init<const MatX&, const VecX&, const VecX&, std::string>(), py::arg("A"),
             py::arg("lower"), py::arg("upper"), py::arg("name") = "LinearConstraints");
    py::class_<TrajectoryTerminalConstraints, Constraints,
               std::shared_ptr<TrajectoryTerminalConstraints>>(m, "TrajectoryTerminalConstraints")
        .def(py::init<std::shared_ptr<Trajectories>, const VecX&, const VecX&, const VecX&>(),
             py::arg("traj"), py::arg("q_final"), py::arg("q_d_final") = VecX(),
             py::arg("q_dd_final") = VecX());
    py::class_<TrajectoryInitialConstraints, TrajectoryTerminalConstraints,
               std::shared_ptr<TrajectoryInitialConstraints>>(m, "TrajectoryInitialConstraints")
        .def(py::init<std::shared_ptr<Trajectories>, const VecX&, const VecX&, const VecX&>(),
             py::arg("traj"), py::arg("q0"), py::arg("q_d0") = VecX(), py::arg("q_dd0") = VecX());
    py::class_<PythonConstraint, Constraints, std::shared_ptr<PythonConstraint>>(
        m, "_PythonConstraint");

    // Costs.
    py::class_<Costs, std::shared_ptr<Costs>>(m, "Costs", "A cost term f(z)")
        .def_readonly("name", &Costs::name)
        .def_readonly("varLength", &Costs::varLength)
        .def("compute", &compute_with<Costs>, py::arg("z"), py::arg("derivatives") = true,
             py::arg("hessian") = false)
        .def_readonly("f", &Costs::f)
        .def_property_readonly("grad_f", [](const Costs& c) { return c.grad_f; })
        .def_property_readonly("hess_f", [](const Costs& c) { return c.hess_f; });
    py::class_<MinimizeTorque, Costs, std::shared_ptr<MinimizeTorque>>(m, "MinimizeTorque")
        .def(py::init<std::shared_ptr<InverseDynamics>>(), py::arg("dynamics"));
    py::class_<MinimizePower, Costs, std::shared_ptr<MinimizePower>>(m, "MinimizePower")
        .def(py::init<std::shared_ptr<InverseDynamics>>(), py::arg("dynamics"));
    py::class_<MinimizeJerk, Costs, std::shared_ptr<MinimizeJerk>>(m, "MinimizeJerk")
        .def(py::init<std::shared_ptr<Trajectories>>(), py::arg("traj"));
    py::class_<MinimizePathLength, Costs, std::shared_ptr<MinimizePathLength>>(m,
                                                                               "MinimizePathLength")
        .def(py::init<std::shared_ptr<Trajectories>>(), py::arg("traj"));
    py::class_<TrajectorySquares, Costs, std::shared_ptr<TrajectorySquares>>(
        m, "TrajectorySquares",
        "f = sum_r weight_r (sum_s coefficient_s x_s - target_r)^2 over samples x_s of the "
        "trajectory")
        .def(py::init([](const std::string& name, std::shared_ptr<Trajectories> traj,
                         const std::vector<py::tuple>& residuals) {
                 // residuals: (samples, target, weight), samples: (kind, instance, joint,
                 // coefficient) with kind 0 = q, 1 = q_d, 2 = q_dd.
                 std::vector<TrajectorySquares::Residual> out;
                 for (const py::tuple& r : residuals) {
                     if (r.size() != 3) {
                         throw RaptorError(name + ": each residual is (samples, target, weight)");
                     }
                     TrajectorySquares::Residual residual;
                     for (const auto& sample : r[0].cast<std::vector<py::tuple>>()) {
                         if (sample.size() != 4) {
                             throw RaptorError(name +
                                               ": each sample is (kind, instance, joint, "
                                               "coefficient)");
                         }
                         residual.samples.push_back(TrajectorySquares::Sample{
                             sample[0].cast<int>(), sample[1].cast<int>(), sample[2].cast<int>(),
                             sample[3].cast<double>()});
                     }
                     residual.target = r[1].cast<double>();
                     residual.weight = r[2].cast<double>();
                     out.push_back(residual);
                 }
                 return std::make_shared<TrajectorySquares>(name, traj, out);
             }),
             py::arg("name"), py::arg("traj"), py::arg("residuals"));
    py::class_<MinimizeInitialVelocity, TrajectorySquares,
               std::shared_ptr<MinimizeInitialVelocity>>(m, "MinimizeInitialVelocity")
        .def(py::init<std::shared_ptr<Trajectories>>(), py::arg("traj"));
    py::class_<MinimizeInitialAcceleration, TrajectorySquares,
               std::shared_ptr<MinimizeInitialAcceleration>>(m, "MinimizeInitialAcceleration")
        .def(py::init<std::shared_ptr<Trajectories>>(), py::arg("traj"));
    py::class_<TargetConfiguration, TrajectorySquares, std::shared_ptr<TargetConfiguration>>(
        m, "TargetConfiguration")
        .def(py::init<std::shared_ptr<Trajectories>, const VecX&, const std::vector<int>&,
                      const VecX&>(),
             py::arg("traj"), py::arg("q_des"), py::arg("instances"), py::arg("weights") = VecX());
    py::class_<TargetPose, Costs, std::shared_ptr<TargetPose>>(m, "TargetPose")
        .def(py::init([](std::shared_ptr<Model> model, std::shared_ptr<Trajectories> traj,
                         const std::string& frame, const std::vector<int>& instances,
                         std::optional<Eigen::Vector3d> p_des, std::optional<Eigen::Matrix3d> R_des,
                         double position_weight, double rotation_weight) {
                 return std::make_shared<TargetPose>(model, traj, frame, instances, p_des, R_des,
                                                     position_weight, rotation_weight);
             }),
             py::arg("model"), py::arg("traj"), py::arg("frame"), py::arg("instances"),
             py::arg("p_des") = py::none(), py::arg("R_des") = py::none(),
             py::arg("position_weight") = 1.0, py::arg("rotation_weight") = 1.0);
    py::class_<MinimizeDuration, Costs, std::shared_ptr<MinimizeDuration>>(m, "MinimizeDuration")
        .def(py::init<std::shared_ptr<Trajectories>>(), py::arg("traj"));
    py::class_<MinimizeDurationAndEffort, Costs, std::shared_ptr<MinimizeDurationAndEffort>>(
        m, "MinimizeDurationAndEffort")
        .def(py::init<std::shared_ptr<InverseDynamics>, double>(), py::arg("dynamics"),
             py::arg("effort_weight"));
    py::class_<ProximityToReference, Costs, std::shared_ptr<ProximityToReference>>(
        m, "ProximityToReference")
        .def(py::init<VecX, VecX>(), py::arg("reference"), py::arg("weights"))
        .def_readonly("reference", &ProximityToReference::reference)
        .def_readonly("weights", &ProximityToReference::weights);
    py::class_<PythonCost, Costs, std::shared_ptr<PythonCost>>(m, "_PythonCost");

    m.def(
        "_make_python_constraint",
        [](py::handle self, const std::string& name, int m, int varLength,
           const std::vector<std::pair<int, int>>& pattern) {
            return std::make_shared<PythonConstraint>(self, name, m, varLength, pattern);
        },
        py::arg("self"), py::arg("name"), py::arg("m"), py::arg("varLength"), py::arg("pattern"));
    m.def(
        "_make_python_cost",
        [](py::handle self, const std::string& name, int varLength) {
            return std::make_shared<PythonCost>(self, name, varLength);
        },
        py::arg("self"), py::arg("name"), py::arg("varLength"));
}

}  // namespace python
}  // namespace RAPTOR
