// raptor's trajectory classes and time grids; results as (N, Nact) and (N, Nact, L) arrays.
#include "Convert.h"

namespace RAPTOR {
namespace python {

namespace {

void check_hessians(const Trajectories& t) {
    if (t.pq_pz_pz.size() == 0) {
        throw RaptorError(t.name() + ": no Hessians yet: call compute(z, hessian=True) first");
    }
}

/// (N, Nact, L, L): [i, j] = d2 x_j(t_i) / dz2.
Array stack_hessians(const Trajectories& t,
                     const Eigen::Array<MatX, Eigen::Dynamic, Eigen::Dynamic>& H) {
    check_hessians(t);
    const py::ssize_t N = t.N, n = t.Nact, L = t.varLength;
    Array out({N, n, L, L});
    auto view = out.mutable_unchecked<4>();
    for (py::ssize_t i = 0; i < N; i++) {
        for (py::ssize_t j = 0; j < n; j++) {
            const MatX& M = H(j, i);
            for (py::ssize_t r = 0; r < L; r++) {
                for (py::ssize_t c = 0; c < L; c++) {
                    view(i, j, r, c) = M(r, c);
                }
            }
        }
    }
    return out;
}

}  // namespace

void bind_trajectories(py::module_& m) {
    py::enum_<TimeDiscretization>(m, "TimeDiscretization")
        .value("Uniform", Uniform)
        .value("Chebyshev", Chebyshev)
        .export_values();
    m.def("make_time_grid", &make_time_grid, py::arg("T"), py::arg("N"), py::arg("discretization"),
          "N instants over [0, T]");

    py::class_<Trajectories, std::shared_ptr<Trajectories>>(
        m, "Trajectory", "Base of every trajectory: z -> q, q_d, q_dd at the N instances of tspan.")
        .def_property_readonly("name", &Trajectories::name)
        .def_readonly("T", &Trajectories::T)
        .def_readonly("N", &Trajectories::N)
        .def_readonly("Nact", &Trajectories::Nact)
        .def_readonly("varLength", &Trajectories::varLength)
        .def_property_readonly("tspan", [](const Trajectories& t) { return t.tspan; })
        .def_property_readonly("hessian_is_zero", &Trajectories::hessian_is_zero)
        .def_property_readonly("duration_index", &Trajectories::duration_index)
        .def("joint_dependencies", &Trajectories::joint_dependencies, py::arg("joint"))
        .def("on_grid", &Trajectories::on_grid, py::arg("tspan"),
             "the same trajectory on other instants of its span (None when it cannot)")
        .def(
            "compute",
            [](Trajectories& t, py::handle z, bool derivatives, bool hessian) {
                const VecX x = vector_arg(z, "z");
                py::gil_scoped_release unlocked;
                t.compute(x, derivatives, hessian);
            },
            py::arg("z"), py::arg("derivatives") = true, py::arg("hessian") = false)
        .def(
            "at",
            [](const Trajectories& t, py::handle z, double time) {
                VecX q, q_d, q_dd;
                t.compute(vector_arg(z, "z"), time, q, q_d, q_dd);
                return py::make_tuple(q, q_d, q_dd);
            },
            py::arg("z"), py::arg("t"), "(q, q_d, q_dd) at one time t")
        .def_property_readonly(
            "q", [](const Trajectories& t) { return stack_vectors(t.q, t.N, t.Nact); })
        .def_property_readonly(
            "q_d", [](const Trajectories& t) { return stack_vectors(t.q_d, t.N, t.Nact); })
        .def_property_readonly(
            "q_dd", [](const Trajectories& t) { return stack_vectors(t.q_dd, t.N, t.Nact); })
        .def_property_readonly(
            "pq_pz",
            [](const Trajectories& t) { return stack_matrices(t.pq_pz, t.N, t.Nact, t.varLength); })
        .def_property_readonly("pq_d_pz",
                               [](const Trajectories& t) {
                                   return stack_matrices(t.pq_d_pz, t.N, t.Nact, t.varLength);
                               })
        .def_property_readonly("pq_dd_pz",
                               [](const Trajectories& t) {
                                   return stack_matrices(t.pq_dd_pz, t.N, t.Nact, t.varLength);
                               })
        .def_property_readonly("pq_pz_pz",
                               [](const Trajectories& t) { return stack_hessians(t, t.pq_pz_pz); })
        .def_property_readonly(
            "pq_d_pz_pz", [](const Trajectories& t) { return stack_hessians(t, t.pq_d_pz_pz); })
        .def_property_readonly(
            "pq_dd_pz_pz", [](const Trajectories& t) { return stack_hessians(t, t.pq_dd_pz_pz); });

    py::class_<Polynomial, Trajectories, std::shared_ptr<Polynomial>>(m, "Polynomial")
        .def(py::init<double, int, int, TimeDiscretization, int>(), py::arg("T"), py::arg("N"),
             py::arg("Nact"), py::arg("discretization"), py::arg("degree"))
        .def(py::init<const VecX&, int, int>(), py::arg("tspan"), py::arg("Nact"),
             py::arg("degree"));
    py::class_<BezierCurves, Trajectories, std::shared_ptr<BezierCurves>>(m, "BezierCurves")
        .def(py::init<double, int, int, TimeDiscretization, int>(), py::arg("T"), py::arg("N"),
             py::arg("Nact"), py::arg("discretization"), py::arg("degree"))
        .def(py::init<const VecX&, int, int>(), py::arg("tspan"), py::arg("Nact"),
             py::arg("degree"));
    py::class_<BSplineCurves, Trajectories, std::shared_ptr<BSplineCurves>>(m, "BSplineCurves")
        .def(py::init<double, int, int, TimeDiscretization, int, int>(), py::arg("T"), py::arg("N"),
             py::arg("Nact"), py::arg("discretization"), py::arg("degree"),
             py::arg("control_points"))
        .def(py::init<const VecX&, int, int, int>(), py::arg("tspan"), py::arg("Nact"),
             py::arg("degree"), py::arg("control_points"))
        .def("derivative_control_points", &BSplineCurves::derivative_control_points, py::arg("z"),
             py::arg("order"));
    py::class_<ArmourBezierCurves, Trajectories, std::shared_ptr<ArmourBezierCurves>>(
        m, "ArmourBezierCurves")
        .def(
            py::init<double, int, int, TimeDiscretization, const VecX&, const VecX&, const VecX&>(),
            py::arg("T"), py::arg("N"), py::arg("Nact"), py::arg("discretization"), py::arg("q0"),
            py::arg("q_d0"), py::arg("q_dd0"))
        .def(py::init<const VecX&, int, const VecX&, const VecX&, const VecX&>(), py::arg("tspan"),
             py::arg("Nact"), py::arg("q0"), py::arg("q_d0"), py::arg("q_dd0"));
    py::class_<FourierCurves, Trajectories, std::shared_ptr<FourierCurves>>(m, "FourierCurves")
        .def(py::init<double, int, int, TimeDiscretization, int>(), py::arg("T"), py::arg("N"),
             py::arg("Nact"), py::arg("discretization"), py::arg("degree"))
        .def(py::init<const VecX&, int, int>(), py::arg("tspan"), py::arg("Nact"),
             py::arg("degree"));
    py::class_<FixedFrequencyFourierCurves, FourierCurves,
               std::shared_ptr<FixedFrequencyFourierCurves>>(m, "FixedFrequencyFourierCurves")
        .def(py::init<double, int, int, TimeDiscretization, int, double>(), py::arg("T"),
             py::arg("N"), py::arg("Nact"), py::arg("discretization"), py::arg("degree"),
             py::arg("w"))
        .def(py::init<const VecX&, int, int, double>(), py::arg("tspan"), py::arg("Nact"),
             py::arg("degree"), py::arg("w"));
    py::class_<Plain, Trajectories, std::shared_ptr<Plain>>(
        m, "Plain", "One instance, z = q (inverse kinematics and static problems)")
        .def(py::init<int>(), py::arg("Nact"));
    py::class_<TrajectoryGroup, Trajectories, std::shared_ptr<TrajectoryGroup>>(
        m, "TrajectoryGroup", "Members one after another in time; z is their z's stacked")
        .def(py::init<const std::vector<std::shared_ptr<Trajectories>>&>(), py::arg("members"))
        .def_readonly("members", &TrajectoryGroup::members)
        .def_readonly("z_offsets", &TrajectoryGroup::z_offsets);
    py::class_<TimeScaled, Trajectories, std::shared_ptr<TimeScaled>>(
        m, "TimeScaled", "A path on [0, 1] run over [0, T], z = (z_path, T): a free duration")
        .def(py::init<std::shared_ptr<Trajectories>, double>(), py::arg("path"),
             py::arg("duration"))
        .def_readonly("path", &TimeScaled::path)
        .def("duration", &TimeScaled::duration, py::arg("z"))
        .def("join", &TimeScaled::join, py::arg("z_path"), py::arg("duration"))
        .def_static("normalized", &TimeScaled::normalized, py::arg("tspan"));
}

}  // namespace python
}  // namespace RAPTOR
