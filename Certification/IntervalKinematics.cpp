#include "IntervalKinematics.h"

#include <cmath>

namespace RAPTOR {

namespace {

constexpr double kTwoPiDouble = 6.283185307179586;
constexpr double kPiDouble = 3.141592653589793;

double units_down(double x, int units) {
    for (int k = 0; k < units; k++) {
        x = interval_detail::down(x);
    }
    return x;
}
double units_up(double x, int units) {
    for (int k = 0; k < units; k++) {
        x = interval_detail::up(x);
    }
    return x;
}

/// Is there an integer k with offset + 2 k pi in [a - slack, b + slack]?
bool has_point(double a, double b, double offset) {
    const double slack = 1e-12 * (1.0 + std::max(std::abs(a), std::abs(b)));
    const double lo = (a - slack - offset) / kTwoPiDouble, hi = (b + slack - offset) / kTwoPiDouble;
    return std::floor(hi) >= std::ceil(lo);
}

/// f = sin or cos on [a, b], with its maxima at max_at + 2 k pi and minima at min_at + 2 k pi.
Interval periodic(double (*f)(double), const Interval& x, double max_at, double min_at) {
    if (!(x.hi - x.lo < kTwoPiDouble)) {
        return {-1.0, 1.0};
    }
    const double fa = f(x.lo), fb = f(x.hi);
    Interval out(units_down(std::min(fa, fb), 2), units_up(std::max(fa, fb), 2));
    if (has_point(x.lo, x.hi, max_at)) {
        out.hi = 1.0;
    }
    if (has_point(x.lo, x.hi, min_at)) {
        out.lo = -1.0;
    }
    out.lo = std::max(out.lo, -1.0);
    out.hi = std::min(out.hi, 1.0);
    return out;
}

double sin_of(double x) {
    return std::sin(x);
}
double cos_of(double x) {
    return std::cos(x);
}

}  // namespace

Interval interval_sin(const Interval& x) {
    return periodic(sin_of, x, 0.5 * kPiDouble, -0.5 * kPiDouble);
}
Interval interval_cos(const Interval& x) {
    return periodic(cos_of, x, 0.0, kPiDouble);
}

Interval interval_sqrt(const Interval& x) {
    const double lo = std::max(0.0, x.lo), hi = std::max(0.0, x.hi);
    return {std::max(0.0, units_down(std::sqrt(lo), 1)), units_up(std::sqrt(hi), 1)};
}

IntervalKinematics::IntervalKinematics(std::shared_ptr<const Model> model,
                                       const std::vector<CollisionSphere>& spheres)
    : model_(std::move(model)), spheres_(spheres) {
    if (!model_) {
        throw RaptorError("IntervalKinematics: no model");
    }
    for (const CollisionSphere& s : spheres_) {
        sphere_frames_.push_back(model_->frame_id(s.frame));
        // The centre in the body's frame: exact data composed once, in intervals.
        const Frame& f = model_->frames()[sphere_frames_.back()];
        IntervalVector3 local;
        for (int i = 0; i < 3; i++) {
            local[i] = Interval(f.placement.p(i));
            for (int k = 0; k < 3; k++) {
                local[i] += Interval(f.placement.R(i, k)) * Interval(s.center(k));
            }
        }
        local_centers_.push_back(local);
    }
    centers.resize(spheres_.size());
    bodies.resize(model_->nb());
}

void IntervalKinematics::compute(const std::vector<Interval>& q) {
    compute_bodies(q);
    const Model& m = *model_;
    for (size_t s = 0; s < spheres_.size(); s++) {
        const Frame& f = m.frames()[sphere_frames_[s]];
        const IntervalVector3& local = local_centers_[s];
        for (int i = 0; i < 3; i++) {
            if (f.body < 0) {
                centers[s][i] = local[i];
                continue;
            }
            const IntervalTransform& W = bodies[f.body];
            Interval c = W.p[i];
            for (int k = 0; k < 3; k++) {
                c += W.R[i][k] * local[k];
            }
            centers[s][i] = c;
        }
    }
}

void IntervalKinematics::compute_bodies(const std::vector<Interval>& q) {
    const Model& m = *model_;
    if (static_cast<int>(q.size()) != m.nv()) {
        throw RaptorError("IntervalKinematics::compute: q has size " + std::to_string(q.size()) +
                          ", expected nv = " + std::to_string(m.nv()));
    }
    for (int b = 0; b < m.nb(); b++) {
        const Interval qb =
            m.body_multipliers()(b) * q[m.body_dofs()[b]] + Interval(m.body_offsets()(b));
        const Transform& P = m.joint_placements()[b];
        const Eigen::Vector3d& a = m.joint_axes()[b];
        // The joint's own motion: J (rotation), t (translation), in the body's frame.
        Interval J[3][3], t[3];
        if (m.joint_types()[b] == JointType::Prismatic) {
            for (int i = 0; i < 3; i++) {
                for (int j = 0; j < 3; j++) {
                    J[i][j] = Interval(i == j ? 1.0 : 0.0);
                }
                t[i] = a(i) * qb;
            }
        } else {
            // Rodrigues: cos I + sin [a]x + (1 - cos) a a^T.
            const Interval c = interval_cos(qb), s = interval_sin(qb), v = Interval(1.0) - c;
            const double K[3][3] = {{0, -a(2), a(1)}, {a(2), 0, -a(0)}, {-a(1), a(0), 0}};
            for (int i = 0; i < 3; i++) {
                for (int j = 0; j < 3; j++) {
                    J[i][j] = (i == j ? c : Interval(0.0)) + s * K[i][j] +
                              v * (Interval(a(i)) * Interval(a(j)));
                }
                t[i] = Interval(0.0);
            }
        }
        // X_b = P * (J, t): R = P.R J, p = P.p + P.R t.
        IntervalTransform X;
        for (int i = 0; i < 3; i++) {
            for (int j = 0; j < 3; j++) {
                Interval sum(0.0);
                for (int k = 0; k < 3; k++) {
                    sum += P.R(i, k) * J[k][j];
                }
                X.R[i][j] = sum;
            }
            Interval p = Interval(P.p(i));
            for (int k = 0; k < 3; k++) {
                p += P.R(i, k) * t[k];
            }
            X.p[i] = p;
        }
        const int parent = m.parents()[b];
        if (parent < 0) {
            bodies[b] = X;
            continue;
        }
        const IntervalTransform& W = bodies[parent];
        IntervalTransform& out = bodies[b];
        for (int i = 0; i < 3; i++) {
            for (int j = 0; j < 3; j++) {
                Interval sum(0.0);
                for (int k = 0; k < 3; k++) {
                    sum += W.R[i][k] * X.R[k][j];
                }
                out.R[i][j] = sum;
            }
            Interval p = W.p[i];
            for (int k = 0; k < 3; k++) {
                p += W.R[i][k] * X.p[k];
            }
            out.p[i] = p;
        }
    }
}

}  // namespace RAPTOR
