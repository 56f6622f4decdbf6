#include "IntervalRnea.h"

namespace RAPTOR {

namespace {

using V3 = IntervalVector3;

V3 add(const V3& a, const V3& b) {
    return {a[0] + b[0], a[1] + b[1], a[2] + b[2]};
}
V3 sub(const V3& a, const V3& b) {
    return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
V3 scale(const V3& a, const Interval& s) {
    return {a[0] * s, a[1] * s, a[2] * s};
}
V3 cross(const V3& a, const V3& b) {
    return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
Interval dot(const V3& a, const V3& b) {
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
V3 zero() {
    return {Interval(0.0), Interval(0.0), Interval(0.0)};
}
/// R x for a world <- body rotation and a body-frame vector.
V3 rotate(const IntervalTransform& X, const Eigen::Vector3d& x) {
    V3 out = zero();
    for (int i = 0; i < 3; i++) {
        for (int k = 0; k < 3; k++) {
            out[i] += X.R[i][k] * x(k);
        }
    }
    return out;
}
V3 origin(const IntervalTransform& X) {
    return {X.p[0], X.p[1], X.p[2]};
}

}  // namespace

IntervalRnea::IntervalRnea(std::shared_ptr<const Model> model, InertiaUncertainty uncertainty)
    : model_(std::move(model)), uncertainty_(uncertainty), kinematics_(model_, {}) {
    if (uncertainty_.fraction < 0.0 || uncertainty_.fraction >= 1.0 ||
        uncertainty_.payload_mass_lo < 0.0 ||
        uncertainty_.payload_mass_hi < uncertainty_.payload_mass_lo ||
        uncertainty_.payload_body >= model_->nb()) {
        throw RaptorError("IntervalRnea: inertia uncertainty: fraction " +
                          std::to_string(uncertainty_.fraction) + " (expected [0, 1)), payload [" +
                          std::to_string(uncertainty_.payload_mass_lo) + ", " +
                          std::to_string(uncertainty_.payload_mass_hi) + "] kg on body " +
                          std::to_string(uncertainty_.payload_body));
    }
    tau.resize(model_->nv());
}

void IntervalRnea::compute(const std::vector<Interval>& q, const std::vector<Interval>& v,
                           const std::vector<Interval>& a) {
    const Model& m = *model_;
    const int nb = m.nb(), nv = m.nv();
    if (static_cast<int>(v.size()) != nv || static_cast<int>(a.size()) != nv) {
        throw RaptorError("IntervalRnea::compute: v has size " + std::to_string(v.size()) +
                          " and a " + std::to_string(a.size()) +
                          ", expected nv = " + std::to_string(nv));
    }
    kinematics_.compute_bodies(q);
    const std::vector<IntervalTransform>& X = kinematics_.bodies;
    const Interval factor(1.0 - uncertainty_.fraction, 1.0 + uncertainty_.fraction);
    const bool uncertain = uncertainty_.fraction > 0.0;
    std::vector<V3> omega(nb), alpha(nb), accel(nb), f(nb), n(nb), p(nb), axis(nb);
    // Forward: angular velocity and acceleration, acceleration of each body's origin.
    for (int b = 0; b < nb; b++) {
        const int parent = m.parents()[b];
        const Interval qd = m.body_multipliers()(b) * v[m.body_dofs()[b]];
        const Interval qdd = m.body_multipliers()(b) * a[m.body_dofs()[b]];
        p[b] = origin(X[b]);
        axis[b] = rotate(X[b], m.joint_axes()[b]);
        const V3 w_p = parent < 0 ? zero() : omega[parent];
        const V3 al_p = parent < 0 ? zero() : alpha[parent];
        const Eigen::Vector3d g = -m.gravity();  // gravity as an upward base acceleration
        const V3 acc_p =
            parent < 0 ? V3{Interval(g(0)), Interval(g(1)), Interval(g(2))} : accel[parent];
        const V3 r = parent < 0 ? p[b] : sub(p[b], p[parent]);
        V3 acc = add(add(acc_p, cross(al_p, r)), cross(w_p, cross(w_p, r)));
        if (m.joint_types()[b] == JointType::Prismatic) {
            omega[b] = w_p;
            alpha[b] = al_p;
            acc =
                add(add(acc, scale(cross(w_p, axis[b]), Interval(2.0) * qd)), scale(axis[b], qdd));
        } else {
            omega[b] = add(w_p, scale(axis[b], qd));
            alpha[b] = add(add(al_p, scale(axis[b], qdd)), scale(cross(w_p, axis[b]), qd));
        }
        accel[b] = acc;
    }
    // Each body's force at its centre of mass and moment about it, then backward.
    for (int b = 0; b < nb; b++) {
        const RigidBodyInertia& I = m.inertias()[b];
        const Interval mass = uncertain ? Interval(I.mass) * factor : Interval(I.mass);
        const V3 rc = rotate(X[b], I.com);  // the COM from the body's origin
        const V3 acc_c =
            add(add(accel[b], cross(alpha[b], rc)), cross(omega[b], cross(omega[b], rc)));
        V3 force = scale(acc_c, mass);
        // The world inertia about the COM applied to x: R (I_com (R^T x)), three products of a
        // matrix and a vector (tighter and cheaper than forming R I_com R^T), then the factor.
        auto world_inertia_times = [&](const V3& x) {
            V3 body = zero(), out = zero();
            for (int k = 0; k < 3; k++) {
                for (int i = 0; i < 3; i++) {
                    body[k] += X[b].R[i][k] * x[i];
                }
            }
            for (int i = 0; i < 3; i++) {
                Interval sum(0.0);
                for (int k = 0; k < 3; k++) {
                    sum += I.inertia_com(i, k) * body[k];
                }
                for (int r = 0; r < 3; r++) {
                    out[r] += X[b].R[r][i] * sum;
                }
            }
            return uncertain ? scale(out, factor) : out;
        };
        const V3 Iw_alpha = world_inertia_times(alpha[b]);
        const V3 Iw_omega = world_inertia_times(omega[b]);
        V3 moment = add(add(Iw_alpha, cross(omega[b], Iw_omega)), cross(rc, force));
        if (b == uncertainty_.payload_body && uncertainty_.payload_mass_hi > 0.0) {
            // A point mass: force m a_point, moment about the origin (point - origin) x force.
            const Interval pm(uncertainty_.payload_mass_lo, uncertainty_.payload_mass_hi);
            const V3 rp = rotate(X[b], uncertainty_.payload_offset);
            const V3 acc_point =
                add(add(accel[b], cross(alpha[b], rp)), cross(omega[b], cross(omega[b], rp)));
            const V3 payload = scale(acc_point, pm);
            force = add(force, payload);
            moment = add(moment, cross(rp, payload));
        }
        f[b] = force;
        n[b] = moment;  // about the body's origin p[b]
    }
    for (Interval& t : tau) {
        t = Interval(0.0);
    }
    for (int b = nb - 1; b >= 0; b--) {
        const Interval body_tau =
            m.joint_types()[b] == JointType::Prismatic ? dot(axis[b], f[b]) : dot(axis[b], n[b]);
        tau[m.body_dofs()[b]] += m.body_multipliers()(b) * body_tau;
        const int parent = m.parents()[b];
        if (parent >= 0) {
            f[parent] = add(f[parent], f[b]);
            n[parent] = add(n[parent], add(n[b], cross(sub(p[b], p[parent]), f[b])));
        }
    }
    for (int j = 0; j < nv; j++) {
        const Interval sign = v[j].lo > 0.0                      ? Interval(1.0)
                              : v[j].hi < 0.0                    ? Interval(-1.0)
                              : v[j].lo == 0.0 && v[j].hi == 0.0 ? Interval(0.0)
                                                                 : Interval(-1.0, 1.0);
        tau[j] += m.damping()(j) * v[j] + m.armature()(j) * a[j] + m.friction()(j) * sign;
    }
}

}  // namespace RAPTOR
