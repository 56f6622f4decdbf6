#include "Regressor.h"

#include "RegressorPass.h"

namespace RAPTOR {

namespace {

using namespace regressor_detail;

/// The value and directional derivative of a dual pass, written into two double matrices.
void split(const MatS<Dual>& Yd, MatX& value, MatX* derivative) {
    for (int c = 0; c < Yd.cols(); c++) {
        for (int r = 0; r < Yd.rows(); r++) {
            value(r, c) = Yd(r, c).value();
            if (derivative) {
                (*derivative)(r, c) =
                    Yd(r, c).derivatives().size() ? Yd(r, c).derivatives()(0) : 0.0;
            }
        }
    }
}

VecS<Dual> dual_vector(const VecX& x, const VecX& dx) {
    VecS<Dual> out(x.size());
    for (int i = 0; i < x.size(); i++) {
        out(i) = Dual(x(i), Eigen::Matrix<double, 1, 1>(dx(i)));
    }
    return out;
}

}  // namespace

struct Regressor::Workspace : regressor_detail::Workspace<double> {};

Regressor::~Regressor() = default;

Regressor::Regressor(std::shared_ptr<const Model> model_in) : model(std::move(model_in)) {
    if (!model) {
        throw RaptorError("Regressor: model is null");
    }
    num_parameters_ = kBodyParameters * model->nb() + kJointParameters * model->nv();
    Y = dY = Y_momentum = Y_momentum_rate = MatX::Zero(model->nv(), num_parameters_);
    Y_body_ = MatX::Zero(model->nb(), num_parameters_);
    work_ = std::make_unique<Workspace>();
    work_->resize(model->nb());
}

void Regressor::compute(const VecX& q, const VecX& v, const VecX& a) {
    check_size("Regressor::compute", "q", q.size(), model->nv());
    check_size("Regressor::compute", "v", v.size(), model->nv());
    check_size("Regressor::compute", "a", a.size(), model->nv());
    regressor_pass<double>(*model, q, v, a, true, JointColumns::Dynamics, *work_, Y_body_, Y);
}

void Regressor::compute_directional_derivative(const VecX& q, const VecX& v, const VecX& a,
                                               const VecX& dq, const VecX& dv, const VecX& da) {
    const char* who = "Regressor::compute_directional_derivative";
    for (const auto& [name, x] : {std::pair<const char*, const VecX*>{"q", &q},
                                  {"v", &v},
                                  {"a", &a},
                                  {"dq", &dq},
                                  {"dv", &dv},
                                  {"da", &da}}) {
        check_size(who, name, x->size(), model->nv());
    }
    regressor_detail::Workspace<Dual> w;
    MatS<Dual> Yb(model->nb(), num_parameters_), Yd(model->nv(), num_parameters_);
    regressor_pass<Dual>(*model, dual_vector(q, dq), dual_vector(v, dv), dual_vector(a, da), true,
                         JointColumns::Dynamics, w, Yb, Yd);
    split(Yd, Y, &dY);
}

void Regressor::compute_momentum(const VecX& q, const VecX& v) {
    check_size("Regressor::compute_momentum", "q", q.size(), model->nv());
    check_size("Regressor::compute_momentum", "v", v.size(), model->nv());
    const VecX zero = VecX::Zero(model->nv());
    // M(q) v = RNEA(q, 0, v) without gravity; its derivative along q in direction v is Mdot v.
    regressor_detail::Workspace<Dual> w;
    MatS<Dual> Yb(model->nb(), num_parameters_), Yd(model->nv(), num_parameters_);
    regressor_pass<Dual>(*model, dual_vector(q, v), dual_vector(zero, zero), dual_vector(v, zero),
                         false, JointColumns::Momentum, w, Yb, Yd);
    split(Yd, Y_momentum, &Y_momentum_rate);
    // C v + g = RNEA(q, v, 0); C^T v - g = Mdot v - (C v + g).
    regressor_pass<double>(*model, q, v, zero, true, JointColumns::None, *work_, Y_body_, dY);
    Y_momentum_rate -= dY;
    dY.setZero();
}

VecX body_parameters(const RigidBodyInertia& inertia) {
    const Eigen::Matrix3d I = inertia.inertia_origin();
    VecX out(kBodyParameters);
    out << inertia.mass, inertia.mass * inertia.com, I(0, 0), I(0, 1), I(0, 2), I(1, 1), I(1, 2),
        I(2, 2);
    return out;
}

RigidBodyInertia inertia_from_parameters(const VecX& p) {
    check_size("inertia_from_parameters", "body_parameters", p.size(), kBodyParameters);
    if (!(p(0) > 0.0)) {
        throw RaptorError("inertia_from_parameters: the mass must be positive, got " +
                          std::to_string(p(0)));
    }
    RigidBodyInertia out;
    out.mass = p(0);
    out.com = p.segment<3>(1) / p(0);
    Eigen::Matrix3d I_origin;
    I_origin << p(4), p(5), p(6), p(5), p(7), p(8), p(6), p(8), p(9);
    const Eigen::Vector3d& c = out.com;
    out.inertia_com =
        I_origin - out.mass * (c.squaredNorm() * Eigen::Matrix3d::Identity() - c * c.transpose());
    return out;
}

VecX model_parameters(const Model& model, const VecX& offsets) {
    const int nb = model.nb(), nv = model.nv();
    if (offsets.size() != 0) {
        check_size("model_parameters", "offsets", offsets.size(), nv);
    }
    VecX pi(kBodyParameters * nb + kJointParameters * nv);
    for (int b = 0; b < nb; b++) {
        pi.segment(kBodyParameters * b, kBodyParameters) = body_parameters(model.inertias()[b]);
    }
    for (int j = 0; j < nv; j++) {
        pi.segment(kBodyParameters * nb + kJointParameters * j, kJointParameters)
            << model.friction()(j),
            model.damping()(j), model.armature()(j), offsets.size() ? offsets(j) : 0.0;
    }
    return pi;
}

std::vector<std::string> parameter_names(const Model& model) {
    static const char* body[kBodyParameters] = {"m",   "hx",  "hy",  "hz",  "Ixx",
                                                "Ixy", "Ixz", "Iyy", "Iyz", "Izz"};
    static const char* joint[kJointParameters] = {"coulomb", "viscous", "armature", "offset"};
    std::vector<std::string> names;
    for (int b = 0; b < model.nb(); b++) {
        for (const char* n : body) {
            names.push_back(model.body_names()[b] + "." + n);
        }
    }
    for (int j = 0; j < model.nv(); j++) {
        for (const char* n : joint) {
            names.push_back(model.joint_names()[j] + "." + n);
        }
    }
    return names;
}

}  // namespace RAPTOR
