#include "CertifyCollisions.h"

#include "TimeSubdivision.h"

#include <algorithm>
#include <limits>

namespace RAPTOR {

namespace {

/// |x| over an interval: [lo, hi].
Interval abs_enclosure(const Interval& x) {
    if (x.lo >= 0.0) {
        return x;
    }
    if (x.hi <= 0.0) {
        return -x;
    }
    return {0.0, std::max(-x.lo, x.hi)};
}

Interval square_enclosure(const Interval& x) {
    const Interval m = abs_enclosure(x);
    return m * m;  // both ends >= 0: the product's bounds are the ends' squares
}

/// The signed distance rule of boxes and cylinders, f(e) = |max(e, 0)| when some e_i > 0, else
/// max_i e_i: non-decreasing in every e_i, so its bounds come from the ends of the e_i.
double excess_rule(const double* e, int n, bool round_up) {
    double largest = -std::numeric_limits<double>::infinity();
    for (int i = 0; i < n; i++) {
        largest = std::max(largest, e[i]);
    }
    if (largest <= 0.0) {
        return largest;
    }
    Interval sum(0.0);
    for (int i = 0; i < n; i++) {
        const double x = std::max(e[i], 0.0);
        sum += Interval(x) * Interval(x);
    }
    const Interval root = interval_sqrt(sum);
    return round_up ? root.hi : root.lo;
}

Interval from_excesses(const Interval* e, int n) {
    double lo[3], hi[3];
    for (int i = 0; i < n; i++) {
        lo[i] = e[i].lo;
        hi[i] = e[i].hi;
    }
    return {excess_rule(lo, n, false), excess_rule(hi, n, true)};
}

/// R^T (c - center), in intervals.
void to_local(const IntervalVector3& c, const Eigen::Vector3d& center, const Eigen::Matrix3d& R,
              Interval* x) {
    for (int i = 0; i < 3; i++) {
        Interval sum(0.0);
        for (int k = 0; k < 3; k++) {
            sum += Interval(R(k, i)) * (c[k] - Interval(center(k)));
        }
        x[i] = sum;
    }
}

Interval distance_between(const IntervalVector3& a, const IntervalVector3& b) {
    Interval sum(0.0);
    for (int i = 0; i < 3; i++) {
        sum += square_enclosure(a[i] - b[i]);
    }
    return interval_sqrt(sum);
}

struct Pair {
    int a, obstacle, b;
};

}  // namespace

Interval clearance_bounds(const IntervalVector3& center, double radius, const Obstacles& obstacles,
                          int obstacle, const IntervalVector3* other, double other_radius) {
    Interval d;
    if (obstacle < 0) {
        d = distance_between(center, *other) - Interval(other_radius);
    } else if (obstacle < static_cast<int>(obstacles.boxes.size())) {
        const BoxObstacle& box = obstacles.boxes[obstacle];
        Interval x[3], e[3];
        to_local(center, box.center, box.rotation, x);
        for (int i = 0; i < 3; i++) {
            e[i] = abs_enclosure(x[i]) - Interval(box.half_sizes(i));
        }
        d = from_excesses(e, 3);
    } else if (obstacle < static_cast<int>(obstacles.boxes.size() + obstacles.spheres.size())) {
        const SphereObstacle& s = obstacles.spheres[obstacle - obstacles.boxes.size()];
        const IntervalVector3 o = {Interval(s.center(0)), Interval(s.center(1)),
                                   Interval(s.center(2))};
        d = distance_between(center, o) - Interval(s.radius);
    } else {
        const CylinderObstacle& c =
            obstacles.cylinders[obstacle - obstacles.boxes.size() - obstacles.spheres.size()];
        Interval x[3];
        to_local(center, c.center, c.rotation, x);
        const Interval e[2] = {
            interval_sqrt(square_enclosure(x[0]) + square_enclosure(x[1])) - Interval(c.radius),
            abs_enclosure(x[2]) - Interval(c.half_length)};
        d = from_excesses(e, 2);
    }
    return d - Interval(radius);
}

FamilyCertificate certify_collisions(const CollisionAvoidance& block, const VecX& z,
                                     const CertifySettings& settings) {
    FamilyCertificate f;
    f.block = block.name;
    f.family = "clearance";
    const PolynomialPieces pieces = polynomial_pieces(*block.traj, z);
    const int nv = block.model->nv();
    f.reason = time_subdivision_problem(pieces, nv);
    if (!f.reason.empty()) {
        return f;
    }
    // The pairs with rows, once each.
    std::vector<Pair> pairs;
    for (const CollisionAvoidance::Row& row : block.rows) {
        const bool seen = std::any_of(pairs.begin(), pairs.end(), [&](const Pair& p) {
            return p.a == row.a && p.obstacle == row.obstacle && p.b == row.b;
        });
        if (!seen) {
            pairs.push_back({row.a, row.obstacle, row.b});
        }
    }
    IntervalKinematics kinematics(block.model, block.spheres);
    std::vector<Interval> q(nv);
    auto clearances = [&](const std::vector<BernsteinPiece>& joints, int where,
                          const std::vector<int>& items, std::vector<Interval>& out) {
        for (int j = 0; j < nv; j++) {
            q[j] = piece_values(joints[j], where);
        }
        kinematics.compute(q);
        out.resize(items.size());
        for (size_t k = 0; k < items.size(); k++) {
            const Pair& p = pairs[items[k]];
            const CollisionSphere& a = block.spheres[p.a];
            if (p.obstacle < 0) {
                const CollisionSphere& b = block.spheres[p.b];
                out[k] = clearance_bounds(kinematics.centers[p.a], a.self_collision_radius(),
                                          block.obstacles, -1, &kinematics.centers[p.b],
                                          b.self_collision_radius());
            } else {
                out[k] = clearance_bounds(kinematics.centers[p.a], a.radius, block.obstacles,
                                          p.obstacle);
            }
        }
    };
    certify_over_time(pieces, static_cast<int>(pairs.size()), clearances, settings,
                      settings.clearance_tolerance, 0.0, f);
    if (!pairs.empty()) {
        auto sphere_name = [&](int s) {
            const CollisionSphere& sphere = block.spheres[s];
            return "sphere " + (sphere.name.empty() ? std::to_string(s) : sphere.name) + " (" +
                   sphere.frame + ")";
        };
        const Pair& p = pairs[f.worst.joint];
        f.joint_name =
            sphere_name(p.a) + " / " +
            (p.obstacle < 0 ? sphere_name(p.b) : block.obstacles.description(p.obstacle));
        f.joints = {f.worst};  // per pair only the family's worst is kept
    }
    return f;
}

}  // namespace RAPTOR
