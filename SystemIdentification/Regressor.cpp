#include "Regressor.h"

#include <unsupported/Eigen/AutoDiff>

namespace RAPTOR {

namespace {

/// A number with one directional derivative, exact to rounding (forward-mode AD).
using Dual = Eigen::AutoDiffScalar<Eigen::Matrix<double, 1, 1>>;

template <typename S>
using V3 = Eigen::Matrix<S, 3, 1>;
template <typename S>
using M3 = Eigen::Matrix<S, 3, 3>;
template <typename S>
using V6 = Eigen::Matrix<S, 6, 1>;
template <typename S>
using Block = Eigen::Matrix<S, 6, kBodyParameters>;
template <typename S>
using VecS = Eigen::Matrix<S, Eigen::Dynamic, 1>;
template <typename S>
using MatS = Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic>;

double value_of(double x) {
    return x;
}
double value_of(const Dual& x) {
    return x.value();
}

/// Which joint-space columns a pass fills: those of tau (sign(v), v, a, 1), those of the
/// momentum M v (armature: v), or none.
enum class JointColumns { Dynamics, Momentum, None };

template <typename S>
struct Pose {
    M3<S> R;
    V3<S> p;
};

template <typename S>
M3<S> skew(const V3<S>& w) {
    M3<S> K;
    K << S(0), -w.z(), w.y(), w.z(), S(0), -w.x(), -w.y(), w.x(), S(0);
    return K;
}

/// Body i in its parent at the body-level joint value qi (as joint_transform).
template <typename S>
Pose<S> joint_pose(const Model& model, int i, const S& qi) {
    const Transform& P = model.joint_placements()[i];
    const V3<S> axis = model.joint_axes()[i].cast<S>();
    Pose<S> X;
    if (model.joint_types()[i] == JointType::Prismatic) {
        X.R = P.R.cast<S>();
        X.p = P.p.cast<S>() + P.R.cast<S>() * (axis * qi);
        return X;
    }
    using std::cos;
    using std::sin;
    const M3<S> K = skew(axis);
    X.R = P.R.cast<S>() * (M3<S>::Identity() + sin(qi) * K + (S(1) - cos(qi)) * (K * K));
    X.p = P.p.cast<S>();
    return X;
}

/// The spatial momentum I v of a body with the unit parameter vector e_k (column k of the
/// 6 x 10 map pi -> I v), v = (w, u) in the body frame.
template <typename S>
V6<S> unit_momentum(int k, const V6<S>& v) {
    const V3<S> w = v.template head<3>(), u = v.template tail<3>();
    V6<S> out = V6<S>::Zero();
    if (k == 0) {  // mass
        out.template tail<3>() = u;
    } else if (k <= 3) {  // first moment h = e_(k-1): n = h x u, f = -h x w
        V3<S> h = V3<S>::Zero();
        h(k - 1) = S(1);
        out.template head<3>() = h.cross(u);
        out.template tail<3>() = -h.cross(w);
    } else {  // Ixx, Ixy, Ixz, Iyy, Iyz, Izz: n = I w
        static const int rows[6] = {0, 0, 0, 1, 1, 2}, cols[6] = {0, 1, 2, 1, 2, 2};
        const int r = rows[k - 4], c = cols[k - 4];
        out(r) = w(c);
        if (r != c) {
            out(c) = w(r);
        }
    }
    return out;
}

template <typename S>
V6<S> cross_force_s(const V6<S>& v, const V6<S>& f) {
    V6<S> out;
    out.template head<3>() = v.template head<3>().cross(f.template head<3>()) +
                             v.template tail<3>().cross(f.template tail<3>());
    out.template tail<3>() = v.template head<3>().cross(f.template tail<3>());
    return out;
}

template <typename S>
struct Workspace {
    std::vector<Pose<S>> X;
    std::vector<V6<S>> v, a;
    VecS<S> qb, vb, ab;
    void resize(int nb) {
        X.resize(nb);
        v.resize(nb);
        a.resize(nb);
        qb.resize(nb);
        vb.resize(nb);
        ab.resize(nb);
    }
};

/// Y (nv x P) and the body-level rows Yb (nb x P); q, v, a at DOF level.
template <typename S>
void regressor_pass(const Model& model, const VecS<S>& q, const VecS<S>& v, const VecS<S>& a,
                    bool with_gravity, JointColumns joint_columns, Workspace<S>& w, MatS<S>& Yb,
                    MatS<S>& Y) {
    const int nb = model.nb(), nv = model.nv();
    const std::vector<int>& parents = model.parents();
    const std::vector<int>& body_dofs = model.body_dofs();
    w.resize(nb);
    for (int b = 0; b < nb; b++) {
        const double k = model.body_multipliers()(b);
        w.qb(b) = k * q(body_dofs[b]) + model.body_offsets()(b);
        w.vb(b) = k * v(body_dofs[b]);
        w.ab(b) = k * a(body_dofs[b]);
    }
    V6<S> a_base = V6<S>::Zero();
    if (with_gravity) {
        a_base.template tail<3>() = -model.gravity().cast<S>();
    }
    Yb.setZero();
    for (int i = 0; i < nb; i++) {
        const Pose<S> X = joint_pose(model, i, w.qb(i));
        w.X[i] = X;
        const int p = parents[i];
        V6<S> v_parent = V6<S>::Zero(), a_parent = a_base;
        if (p >= 0) {
            v_parent = w.v[p];
            a_parent = w.a[p];
        }
        // A parent motion (w, u) seen in body i: (R^T w, R^T (u - p x w)).
        auto to_child = [&X](const V6<S>& m) {
            V6<S> out;
            out.template head<3>() = X.R.transpose() * m.template head<3>();
            out.template tail<3>() =
                X.R.transpose() * (m.template tail<3>() - X.p.cross(m.template head<3>()));
            return out;
        };
        V6<S> s = V6<S>::Zero();
        const V3<S> axis = model.joint_axes()[i].cast<S>();
        if (model.joint_types()[i] == JointType::Prismatic) {
            s.template tail<3>() = axis;
        } else {
            s.template head<3>() = axis;
        }
        const V6<S> vj = s * w.vb(i);
        w.v[i] = to_child(v_parent) + vj;
        V6<S> cross_term;  // v_i x (S v_j), a motion cross product
        cross_term.template head<3>() = w.v[i].template head<3>().cross(vj.template head<3>());
        cross_term.template tail<3>() = w.v[i].template head<3>().cross(vj.template tail<3>()) +
                                        w.v[i].template tail<3>().cross(vj.template head<3>());
        w.a[i] = to_child(a_parent) + s * w.ab(i) + cross_term;
    }
    for (int i = 0; i < nb; i++) {
        // F_i = I_i a_i + v_i x* (I_i v_i), one column per unit parameter.
        Block<S> B;
        for (int k = 0; k < kBodyParameters; k++) {
            B.col(k) = unit_momentum(k, w.a[i]) + cross_force_s(w.v[i], unit_momentum(k, w.v[i]));
        }
        for (int j = i;;) {
            const V3<S> axis = model.joint_axes()[j].cast<S>();
            const int row_block = model.joint_types()[j] == JointType::Prismatic ? 3 : 0;
            Yb.block(j, kBodyParameters * i, 1, kBodyParameters) =
                axis.transpose() * B.template middleRows<3>(row_block);
            const int p = parents[j];
            if (p < 0) {
                break;
            }
            // The forces expressed in the parent: f' = R f, n' = R n + p x f'.
            const Pose<S>& X = w.X[j];
            for (int k = 0; k < kBodyParameters; k++) {
                const V3<S> f = X.R * B.col(k).template tail<3>();
                const V3<S> n = X.R * B.col(k).template head<3>() + X.p.cross(f);
                B.col(k) << n, f;
            }
            j = p;
        }
    }
    Y.setZero();
    for (int b = 0; b < nb; b++) {
        Y.row(body_dofs[b]) += model.body_multipliers()(b) * Yb.row(b);
    }
    const int first_joint_column = kBodyParameters * nb;
    for (int j = 0; j < nv; j++) {
        const int c = first_joint_column + kJointParameters * j;
        if (joint_columns == JointColumns::Dynamics) {
            const double sv = value_of(v(j));
            Y(j, c) = S(sv > 0.0 ? 1.0 : (sv < 0.0 ? -1.0 : 0.0));
            Y(j, c + 1) = v(j);
            Y(j, c + 2) = a(j);
            Y(j, c + 3) = S(1.0);
        } else if (joint_columns == JointColumns::Momentum) {
            Y(j, c + 2) = a(j);  // the momentum pass takes v as its "acceleration"
        }
    }
}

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

struct Regressor::Workspace : RAPTOR::Workspace<double> {};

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
    RAPTOR::Workspace<Dual> w;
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
    RAPTOR::Workspace<Dual> w;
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
