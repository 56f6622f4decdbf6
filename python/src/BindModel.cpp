// raptor.Model, the single-state dynamics and kinematics, and their trajectory-level forms.
#include "Convert.h"

namespace RAPTOR {
namespace python {

namespace {

std::shared_ptr<Model> load_model(const std::string& path,
                                  const std::map<std::string, double>& locked_joints,
                                  bool accept_inconsistent_inertia, double inertia_tolerance,
                                  bool print_warnings) {
    ModelOptions options;
    options.locked_joints = locked_joints;
    options.accept_inconsistent_inertia = accept_inconsistent_inertia;
    options.inertia_tolerance = inertia_tolerance;
    options.print_warnings = print_warnings;
    return std::make_shared<Model>(Model::from_urdf(path, options));
}

/// (q, v, a) from Python arguments, each checked by vector_arg.
struct State {
    State(py::handle q_in, py::handle v_in, py::handle a_in)
        : q(vector_arg(q_in, "q")), v(vector_arg(v_in, "v")), a(vector_arg(a_in, "a")) {}
    VecX q, v, a;
};

py::dict weighted_results(const RneaSecondDerivatives& s) {
    py::dict out;
    out["tau"] = s.tau;
    out["grad_q"] = s.grad_q;
    out["grad_v"] = s.grad_v;
    out["grad_a"] = s.grad_a;
    out["H_qq"] = s.H_qq;
    out["H_qv"] = s.H_qv;
    out["H_vv"] = s.H_vv;
    out["H_qa"] = s.H_qa;
    return out;
}

py::dict tensor_results(const RneaSecondDerivatives& s) {
    py::dict out;
    out["tau"] = s.tau;
    out["dtau_dq"] = s.dtau_dq;
    out["dtau_dv"] = s.dtau_dv;
    out["dtau_da"] = s.dtau_da;
    out["d2tau_dq2"] = stack(s.d2tau_dq2);
    out["d2tau_dqdv"] = stack(s.d2tau_dqdv);
    out["d2tau_dv2"] = stack(s.d2tau_dv2);
    out["d2tau_dqda"] = stack(s.d2tau_dqda);
    return out;
}

}  // namespace

void bind_model(py::module_& m) {
    py::class_<Frame>(m, "Frame", "A named frame on a body (every URDF link).")
        .def_readonly("name", &Frame::name)
        .def_readonly("body", &Frame::body, "the moving body carrying it, -1 for the base")
        .def_property_readonly("translation", [](const Frame& f) { return f.placement.p; })
        .def_property_readonly("rotation", [](const Frame& f) { return f.placement.R; })
        .def("__repr__", [](const Frame& f) {
            return "<raptor.Frame '" + f.name + "' on body " + std::to_string(f.body) + ">";
        });

    py::class_<Model, std::shared_ptr<Model>>(m, "Model",
                                              "An immutable robot model read from a URDF.")
        .def_static("from_urdf", &load_model, py::arg("path"),
                    py::arg("locked_joints") = std::map<std::string, double>(),
                    py::arg("accept_inconsistent_inertia") = false,
                    py::arg("inertia_tolerance") = 0.1, py::arg("print_warnings") = true,
                    "Reads a URDF (ModelOptions as keyword arguments); RaptorError names the "
                    "file and the reason when it cannot.")
        .def_property_readonly("name", &Model::name)
        .def_property_readonly("source", &Model::source)
        .def_property_readonly("nq", &Model::nq)
        .def_property_readonly("nv", &Model::nv)
        .def_property_readonly("nb", &Model::nb)
        .def_property_readonly("joint_names", &Model::joint_names)
        .def_property_readonly("body_names", &Model::body_names)
        .def_property_readonly("body_joint_names", &Model::body_joint_names)
        .def_property_readonly("parents", &Model::parents)
        .def_property_readonly("body_dofs", &Model::body_dofs)
        .def_property_readonly("body_multipliers", &Model::body_multipliers)
        .def_property_readonly("body_offsets", &Model::body_offsets)
        .def_property_readonly("position_lower", &Model::position_lower)
        .def_property_readonly("position_upper", &Model::position_upper)
        .def_property_readonly("velocity_limits", &Model::velocity_limits)
        .def_property_readonly("effort_limits", &Model::effort_limits)
        .def_property_readonly("damping", &Model::damping)
        .def_property_readonly("friction", &Model::friction)
        .def_property_readonly("armature", &Model::armature)
        .def_property_readonly("gravity", &Model::gravity)
        .def_property_readonly("frames", &Model::frames)
        .def_property_readonly("frame_names",
                               [](const Model& model) {
                                   std::vector<std::string> names;
                                   for (const Frame& f : model.frames()) {
                                       names.push_back(f.name);
                                   }
                                   return names;
                               })
        .def_property_readonly("locked_joints", &Model::locked_joints)
        .def_property_readonly("warnings", &Model::warnings)
        .def_property_readonly("total_mass", &Model::total_mass)
        .def("frame_id", &Model::frame_id, py::arg("frame_name"))
        .def("joint_id", &Model::joint_id, py::arg("joint_name"))
        .def(
            "with_armature",
            [](const Model& model, const VecX& armature) {
                return std::make_shared<Model>(model.with_armature(armature));
            },
            py::arg("armature"))
        .def(
            "with_gravity",
            [](const Model& model, const Eigen::Vector3d& gravity) {
                return std::make_shared<Model>(model.with_gravity(gravity));
            },
            py::arg("gravity"))
        .def("summary", &Model::summary)
        .def("__repr__", [](const Model& model) {
            return "<raptor.Model '" + model.name() + "': nv = " + std::to_string(model.nv()) + ">";
        });

    py::class_<Rnea, std::shared_ptr<Rnea>>(m, "Rnea",
                                            "RNEA inverse dynamics; allocates once, reuse it.")
        .def(py::init([](std::shared_ptr<Model> model) { return std::make_shared<Rnea>(model); }),
             py::arg("model"))
        .def(
            "compute",
            [](Rnea& r, py::handle q, py::handle v, py::handle a) {
                const State x(q, v, a);
                py::gil_scoped_release unlocked;
                r.compute(x.q, x.v, x.a);
            },
            py::arg("q"), py::arg("v"), py::arg("a"))
        .def_property_readonly("tau", [](const Rnea& r) { return r.tau; });
    py::class_<RneaDerivatives, Rnea, std::shared_ptr<RneaDerivatives>>(m, "RneaDerivatives")
        .def(py::init([](std::shared_ptr<Model> model) {
                 return std::make_shared<RneaDerivatives>(model);
             }),
             py::arg("model"))
        .def(
            "compute",
            [](RneaDerivatives& r, py::handle q, py::handle v, py::handle a) {
                const State x(q, v, a);
                py::gil_scoped_release unlocked;
                r.compute(x.q, x.v, x.a);
            },
            py::arg("q"), py::arg("v"), py::arg("a"))
        .def_property_readonly("dtau_dq", [](const RneaDerivatives& r) { return r.dtau_dq; })
        .def_property_readonly("dtau_dv", [](const RneaDerivatives& r) { return r.dtau_dv; })
        .def_property_readonly("dtau_da", [](const RneaDerivatives& r) { return r.dtau_da; });
    py::class_<RneaSecondDerivatives, RneaDerivatives, std::shared_ptr<RneaSecondDerivatives>>(
        m, "RneaSecondDerivatives")
        .def(py::init([](std::shared_ptr<Model> model) {
                 return std::make_shared<RneaSecondDerivatives>(model);
             }),
             py::arg("model"))
        .def(
            "compute",
            [](RneaSecondDerivatives& r, py::handle q, py::handle v, py::handle a) {
                const State x(q, v, a);
                py::gil_scoped_release unlocked;
                r.compute(x.q, x.v, x.a);
            },
            py::arg("q"), py::arg("v"), py::arg("a"),
            "tau, the first derivatives and the full tensors")
        .def(
            "compute_weighted",
            [](RneaSecondDerivatives& r, py::handle q, py::handle v, py::handle a, py::handle lam) {
                const State x(q, v, a);
                const VecX weights = vector_arg(lam, "lam");
                py::gil_scoped_release unlocked;
                r.compute_weighted(x.q, x.v, x.a, weights);
            },
            py::arg("q"), py::arg("v"), py::arg("a"), py::arg("lam"),
            "tau, the gradient and the Hessian blocks of lam . tau")
        .def_property_readonly("d2tau_dq2",
                               [](const RneaSecondDerivatives& r) { return stack(r.d2tau_dq2); })
        .def_property_readonly("d2tau_dqdv",
                               [](const RneaSecondDerivatives& r) { return stack(r.d2tau_dqdv); })
        .def_property_readonly("d2tau_dv2",
                               [](const RneaSecondDerivatives& r) { return stack(r.d2tau_dv2); })
        .def_property_readonly("d2tau_dqda",
                               [](const RneaSecondDerivatives& r) { return stack(r.d2tau_dqda); })
        .def_property_readonly("weighted", &weighted_results);

    m.def(
        "rnea",
        [](std::shared_ptr<Model> model, py::handle q, py::handle v, py::handle a) {
            const State x(q, v, a);
            py::gil_scoped_release unlocked;
            return rnea(model, x.q, x.v, x.a);
        },
        py::arg("model"), py::arg("q"), py::arg("v"), py::arg("a"),
        "tau = M(q) a + C(q, v) v + g(q) + joint terms (allocates: use raptor.Rnea in loops)");
    m.def(
        "rnea_derivatives",
        [](std::shared_ptr<Model> model, py::handle q, py::handle v, py::handle a) {
            const State x(q, v, a);
            RneaDerivatives s(model);
            {
                py::gil_scoped_release unlocked;
                s.compute(x.q, x.v, x.a);
            }
            return py::make_tuple(s.tau, s.dtau_dq, s.dtau_dv, s.dtau_da);
        },
        py::arg("model"), py::arg("q"), py::arg("v"), py::arg("a"),
        "(tau, dtau_dq, dtau_dv, dtau_da)");
    m.def(
        "rnea_weighted_hessian",
        [](std::shared_ptr<Model> model, py::handle q, py::handle v, py::handle a, py::handle lam) {
            const State x(q, v, a);
            const VecX weights = vector_arg(lam, "lam");
            RneaSecondDerivatives s(model);
            {
                py::gil_scoped_release unlocked;
                s.compute_weighted(x.q, x.v, x.a, weights);
            }
            return weighted_results(s);
        },
        py::arg("model"), py::arg("q"), py::arg("v"), py::arg("a"), py::arg("lam"),
        "dict: tau, grad_q, grad_v, grad_a, H_qq, H_qv, H_vv, H_qa of lam . tau");
    m.def(
        "rnea_second_derivatives",
        [](std::shared_ptr<Model> model, py::handle q, py::handle v, py::handle a) {
            const State x(q, v, a);
            RneaSecondDerivatives s(model);
            {
                py::gil_scoped_release unlocked;
                s.compute(x.q, x.v, x.a);
            }
            return tensor_results(s);
        },
        py::arg("model"), py::arg("q"), py::arg("v"), py::arg("a"),
        "dict: tau, dtau_dq/dv/da (nv, nv), d2tau_dq2/dqdv/dv2/dqda (nv, nv, nv): "
        "[j, k, m] = d2 tau_j / dx_k dy_m");

    py::class_<FrameKinematics, std::shared_ptr<FrameKinematics>>(
        m, "FrameKinematics", "Pose of one frame at one configuration, with derivatives.")
        .def(py::init([](std::shared_ptr<Model> model, const std::string& frame,
                         std::optional<Eigen::Vector3d> offset_translation,
                         std::optional<Eigen::Matrix3d> offset_rotation) {
                 return std::make_shared<FrameKinematics>(
                     model, frame, make_transform(offset_translation, offset_rotation));
             }),
             py::arg("model"), py::arg("frame"), py::arg("offset_translation") = py::none(),
             py::arg("offset_rotation") = py::none())
        .def(
            "compute",
            [](FrameKinematics& f, py::handle q, bool derivatives, bool hessian) {
                const VecX x = vector_arg(q, "q");
                py::gil_scoped_release unlocked;
                f.compute(x, derivatives, hessian);
            },
            py::arg("q"), py::arg("derivatives") = true, py::arg("hessian") = false)
        .def("compute_rpy", &FrameKinematics::compute_rpy)
        .def_readonly("chain", &FrameKinematics::chain)
        .def_readonly("dofs", &FrameKinematics::dofs)
        .def_property_readonly("position", [](const FrameKinematics& f) { return f.position; })
        .def_property_readonly("rotation", [](const FrameKinematics& f) { return f.rotation; })
        .def_property_readonly("jacobian_position",
                               [](const FrameKinematics& f) { return f.jacobian_position; })
        .def_property_readonly("jacobian_rotation",
                               [](const FrameKinematics& f) { return f.jacobian_rotation; })
        .def_property_readonly(
            "hessian_position",
            [](const FrameKinematics& f) {
                return stack_matrices(f.hessian_position, 3, f.model->nv(), f.model->nv());
            },
            "(3, nv, nv): [r] = d2 p_r / dq dq")
        .def_property_readonly(
            "hessian_rotation",
            [](const FrameKinematics& f) {
                return stack_matrices(f.hessian_rotation, 9, f.model->nv(), f.model->nv());
            },
            "(9, nv, nv): [r + 3 c] = d2 R[r, c] / dq dq")
        .def_property_readonly("rpy", [](const FrameKinematics& f) { return f.rpy; })
        .def_property_readonly("jacobian_rpy",
                               [](const FrameKinematics& f) { return f.jacobian_rpy; });
}

}  // namespace python
}  // namespace RAPTOR
