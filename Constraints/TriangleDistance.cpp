#include "TriangleDistance.h"

#include <algorithm>
#include <cmath>

#include "RaptorError.h"

namespace RAPTOR {

namespace {

using Vec3 = Eigen::Vector3d;

/// True when segment [p0, p1] crosses triangle t (Moller-Trumbore with the segment's
/// parameter in [0, 1]). A segment (nearly) parallel to the plane counts as not crossing: it then
/// lies within a rounding error of the plane, where the corner and edge distances find it.
bool segment_crosses(const Vec3& p0, const Vec3& p1, const Triangle& t) {
    const Vec3 e1 = t[1] - t[0], e2 = t[2] - t[0], dir = p1 - p0;
    const Vec3 h = dir.cross(e2);
    const double det = e1.dot(h);
    if (std::abs(det) <= 1e-12 * dir.norm() * e1.norm() * e2.norm()) {
        return false;
    }
    const double inv = 1.0 / det;
    const Vec3 s = p0 - t[0];
    const double u = inv * s.dot(h);
    if (u < 0.0 || u > 1.0) {
        return false;
    }
    const Vec3 qv = s.cross(e1);
    const double v = inv * dir.dot(qv);
    if (v < 0.0 || u + v > 1.0) {
        return false;
    }
    const double along = inv * e2.dot(qv);
    return along >= 0.0 && along <= 1.0;
}

/// True when every corner of t is at least `gap` from the plane through `point` with unit
/// normal `normal`, all on the same side (a zero normal never separates).
bool beyond_plane(const Vec3& point, const Vec3& normal, const Triangle& t, double gap) {
    const double d0 = normal.dot(t[0] - point), d1 = normal.dot(t[1] - point),
                 d2 = normal.dot(t[2] - point);
    return (d0 >= gap && d1 >= gap && d2 >= gap) || (d0 <= -gap && d1 <= -gap && d2 <= -gap);
}

}  // namespace

Vec3 closest_point_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
    const Vec3 ab = b - a, ac = c - a, ap = p - a;
    const double d1 = ab.dot(ap), d2 = ac.dot(ap);
    if (d1 <= 0.0 && d2 <= 0.0) {
        return a;
    }
    const Vec3 bp = p - b;
    const double d3 = ab.dot(bp), d4 = ac.dot(bp);
    if (d3 >= 0.0 && d4 <= d3) {
        return b;
    }
    const double vc = d1 * d4 - d3 * d2;
    if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) {
        return a + d1 / (d1 - d3) * ab;
    }
    const Vec3 cp = p - c;
    const double d5 = ab.dot(cp), d6 = ac.dot(cp);
    if (d6 >= 0.0 && d5 <= d6) {
        return c;
    }
    const double vb = d5 * d2 - d1 * d6;
    if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) {
        return a + d2 / (d2 - d6) * ac;
    }
    const double va = d3 * d6 - d5 * d4;
    if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) {
        return b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b);
    }
    const double denom = 1.0 / (va + vb + vc);
    return a + ab * (vb * denom) + ac * (vc * denom);
}

double segment_distance(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1) {
    // Ericson, Real-Time Collision Detection, 5.1.9: the closest parameters of the two lines,
    // clamped to the segments in turn.
    const Vec3 d1 = p1 - p0, d2 = q1 - q0, r = p0 - q0;
    const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
    constexpr double kPoint = 1e-24;  // a segment shorter than 1e-12 m is a point
    double s = 0.0, t = 0.0;
    if (a <= kPoint && e <= kPoint) {
        return r.norm();
    }
    if (a <= kPoint) {
        t = std::clamp(f / e, 0.0, 1.0);
    } else {
        const double c = d1.dot(r);
        if (e <= kPoint) {
            s = std::clamp(-c / a, 0.0, 1.0);
        } else {
            const double b = d1.dot(d2), denom = a * e - b * b;
            s = denom > 0.0 ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
            t = (b * s + f) / e;
            if (t < 0.0) {
                t = 0.0;
                s = std::clamp(-c / a, 0.0, 1.0);
            } else if (t > 1.0) {
                t = 1.0;
                s = std::clamp((b - c) / a, 0.0, 1.0);
            }
        }
    }
    return (p0 + s * d1 - q0 - t * d2).norm();
}

double triangle_distance(const Triangle& a, const Triangle& b) {
    for (int i = 0; i < 3; i++) {
        if (segment_crosses(a[i], a[(i + 1) % 3], b) || segment_crosses(b[i], b[(i + 1) % 3], a)) {
            return 0.0;
        }
    }
    double best = std::numeric_limits<double>::infinity();
    for (int i = 0; i < 3; i++) {
        for (int j = 0; j < 3; j++) {
            best = std::min(best, segment_distance(a[i], a[(i + 1) % 3], b[j], b[(j + 1) % 3]));
        }
        best = std::min(best, (closest_point_on_triangle(a[i], b[0], b[1], b[2]) - a[i]).norm());
        best = std::min(best, (closest_point_on_triangle(b[i], a[0], a[1], a[2]) - b[i]).norm());
    }
    return best;
}

TriangleTree::TriangleTree(std::vector<Triangle> triangles) : triangles_(std::move(triangles)) {
    for (size_t k = 0; k < triangles_.size(); k++) {
        for (const Vec3& corner : triangles_[k]) {
            if (!corner.allFinite()) {
                throw RaptorError("TriangleTree: triangle " + std::to_string(k) +
                                  " has a corner that is not finite");
            }
        }
    }
    if (!triangles_.empty()) {
        nodes_.reserve(2 * triangles_.size());
        build(0, size());
    }
    for (const Triangle& t : triangles_) {
        const Vec3 center = (t[0] + t[1] + t[2]) / 3.0;
        spheres_.emplace_back(center, std::max({(t[0] - center).norm(), (t[1] - center).norm(),
                                                (t[2] - center).norm()}));
        const Vec3 normal = (t[1] - t[0]).cross(t[2] - t[0]);
        normals_.push_back(normal.norm() > 0.0 ? Vec3(normal.normalized()) : Vec3::Zero());
    }
}

int TriangleTree::build(int begin, int end) {
    const int index = static_cast<int>(nodes_.size());
    nodes_.emplace_back();
    Eigen::AlignedBox3d box, centroids;
    for (int k = begin; k < end; k++) {
        for (const Vec3& corner : triangles_[k]) {
            box.extend(corner);
        }
        centroids.extend((triangles_[k][0] + triangles_[k][1] + triangles_[k][2]) / 3.0);
    }
    Node node;
    node.center = box.center();
    for (int k = begin; k < end; k++) {
        for (const Vec3& corner : triangles_[k]) {
            node.radius = std::max(node.radius, (corner - node.center).norm());
        }
    }
    node.begin = begin;
    node.end = end;
    if (end - begin <= 4) {
        node.first = node.second = -1;
    } else {
        int axis = 0;
        centroids.sizes().maxCoeff(&axis);
        const int middle = begin + (end - begin) / 2;
        std::nth_element(triangles_.begin() + begin, triangles_.begin() + middle,
                         triangles_.begin() + end, [axis](const Triangle& x, const Triangle& y) {
                             return x[0](axis) + x[1](axis) + x[2](axis) <
                                    y[0](axis) + y[1](axis) + y[2](axis);
                         });
        node.first = build(begin, middle);
        node.second = build(middle, end);
    }
    nodes_[index] = node;
    return index;
}

double TriangleTree::distance(const TriangleTree& other, const Transform& other_in_this,
                              double cutoff) const {
    if (nodes_.empty() || other.nodes_.empty() || cutoff <= 0.0) {
        return cutoff;  // a distance is never below 0
    }
    struct Pending {
        double bound;
        int mine, theirs;
    };
    // Depth-first: each step replaces one pair by two, so the stack holds at most one pair per
    // level of the two trees (median splits: depth <= log2(size) + 1 each).
    std::array<Pending, 256> stack;
    int top = 0;
    auto bound = [&](int i, int j) {
        const Node &a = nodes_[i], &b = other.nodes_[j];
        return (a.center - other_in_this.act(b.center)).norm() - a.radius - b.radius;
    };
    double best = cutoff;
    stack[top++] = {bound(0, 0), 0, 0};
    std::array<Triangle, 4> placed;
    std::array<Eigen::Vector3d, 4> placed_centers, placed_normals;
    while (top > 0) {
        const Pending pair = stack[--top];
        if (pair.bound >= best) {
            continue;
        }
        const Node &a = nodes_[pair.mine], &b = other.nodes_[pair.theirs];
        if (a.first < 0 && b.first < 0) {
            for (int j = b.begin; j < b.end; j++) {
                for (int c = 0; c < 3; c++) {
                    placed[j - b.begin][c] = other_in_this.act(other.triangles_[j][c]);
                }
                placed_centers[j - b.begin] = other_in_this.act(other.spheres_[j].first);
                placed_normals[j - b.begin] = other_in_this.R * other.normals_[j];
            }
            for (int i = a.begin; i < a.end; i++) {
                for (int j = b.begin; j < b.end; j++) {
                    if ((spheres_[i].first - placed_centers[j - b.begin]).norm() -
                            spheres_[i].second - other.spheres_[j].second >=
                        best) {
                        continue;
                    }
                    // A plane of one that has the other's corners all farther than best on
                    // one side separates them by at least that.
                    if (beyond_plane(triangles_[i][0], normals_[i], placed[j - b.begin], best) ||
                        beyond_plane(placed[j - b.begin][0], placed_normals[j - b.begin],
                                     triangles_[i], best)) {
                        continue;
                    }
                    best = std::min(best, triangle_distance(triangles_[i], placed[j - b.begin]));
                }
            }
            if (best <= 0.0) {
                return 0.0;
            }
            continue;
        }
        // Split the larger node (the one that is not a leaf); the nearer child goes on top.
        const bool split_mine = b.first < 0 || (a.first >= 0 && a.radius >= b.radius);
        Pending x, y;
        if (split_mine) {
            x = {bound(a.first, pair.theirs), a.first, pair.theirs};
            y = {bound(a.second, pair.theirs), a.second, pair.theirs};
        } else {
            x = {bound(pair.mine, b.first), pair.mine, b.first};
            y = {bound(pair.mine, b.second), pair.mine, b.second};
        }
        if (x.bound < y.bound) {
            std::swap(x, y);
        }
        if (top + 2 > static_cast<int>(stack.size())) {
            throw RaptorError("TriangleTree::distance: trees deeper than " +
                              std::to_string(stack.size() / 2) + " levels");
        }
        stack[top++] = x;
        stack[top++] = y;
    }
    return best;
}

}  // namespace RAPTOR
