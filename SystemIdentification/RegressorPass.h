#ifndef RAPTOR_REGRESSOR_PASS_H
#define RAPTOR_REGRESSOR_PASS_H

// The regressor's recursive pass, templated on the scalar type so that dual numbers carry
// exact derivatives through it (Regressor, ExcitationCost). Internal: not part of the API.

#include <unsupported/Eigen/AutoDiff>
#include <vector>

#include "Model.h"
#include "Regressor.h"

namespace RAPTOR {
namespace regressor_detail {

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

inline double value_of(double x) {
    return x;
}
/// The plain value of a (possibly nested) dual number.
template <typename T>
double value_of(const T& x) {
    return value_of(x.value());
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

/// Y (nv x P) and the body-level rows Yb (nb x P); q, v, a at DOF level. The Coulomb column is
/// sign(v), or tanh(v / coulomb_smoothing) when that is positive (smooth, for ExcitationCost).
template <typename S>
void regressor_pass(const Model& model, const VecS<S>& q, const VecS<S>& v, const VecS<S>& a,
                    bool with_gravity, JointColumns joint_columns, Workspace<S>& w, MatS<S>& Yb,
                    MatS<S>& Y, double coulomb_smoothing = 0.0) {
    const int nb = model.nb(), nv = model.nv();
    const std::vector<int>& parents = model.parents();
    const std::vector<int>& body_dofs = model.body_dofs();
    w.resize(nb);
    for (int b = 0; b < nb; b++) {
        const S k(model.body_multipliers()(b));
        w.qb(b) = k * q(body_dofs[b]) + S(model.body_offsets()(b));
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
        Y.row(body_dofs[b]) += S(model.body_multipliers()(b)) * Yb.row(b);
    }
    const int first_joint_column = kBodyParameters * nb;
    for (int j = 0; j < nv; j++) {
        const int c = first_joint_column + kJointParameters * j;
        if (joint_columns == JointColumns::Dynamics) {
            if (coulomb_smoothing > 0.0) {
                using std::tanh;
                Y(j, c) = tanh(v(j) / S(coulomb_smoothing));
            } else {
                const double sv = value_of(v(j));
                Y(j, c) = S(sv > 0.0 ? 1.0 : (sv < 0.0 ? -1.0 : 0.0));
            }
            Y(j, c + 1) = v(j);
            Y(j, c + 2) = a(j);
            Y(j, c + 3) = S(1.0);
        } else if (joint_columns == JointColumns::Momentum) {
            Y(j, c + 2) = a(j);  // the momentum pass takes v as its "acceleration"
        }
    }
}

}  // namespace regressor_detail
}  // namespace RAPTOR

#endif
