#include "MeshCover.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "RaptorError.h"
#include "TriangleDistance.h"
#include "Utils.h"

namespace RAPTOR {

namespace {

using Vec3 = Eigen::Vector3d;

struct Cluster {
    std::vector<int> samples;
    LocalSphere sphere;
    double excess = 0.0;
    bool splittable = true;
};

}  // namespace

TriangleMesh::TriangleMesh(const std::vector<float>& triangles) {
    if (triangles.empty() || triangles.size() % 9 != 0) {
        throw RaptorError("TriangleMesh: " + std::to_string(triangles.size()) +
                          " numbers, expected a positive multiple of 9 (three corners each)");
    }
    for (size_t k = 0; k < triangles.size(); k += 9) {
        std::array<Vec3, 3> t;
        for (int v = 0; v < 3; v++) {
            t[v] = Vec3(triangles[k + 3 * v], triangles[k + 3 * v + 1], triangles[k + 3 * v + 2]);
            if (!t[v].allFinite()) {
                throw RaptorError("TriangleMesh: triangle " + std::to_string(k / 9) +
                                  " has a corner that is not finite");
            }
        }
        corners_.push_back(t);
    }
}

TriangleMesh::TriangleMesh(std::vector<std::array<Vec3, 3>> triangles)
    : corners_(std::move(triangles)) {
    if (corners_.empty()) {
        throw RaptorError("TriangleMesh: no triangles");
    }
    for (size_t k = 0; k < corners_.size(); k++) {
        for (const Vec3& corner : corners_[k]) {
            if (!corner.allFinite()) {
                throw RaptorError("TriangleMesh: triangle " + std::to_string(k) +
                                  " has a corner that is not finite");
            }
        }
    }
}

double TriangleMesh::distance(const Vec3& p) const {
    double best = std::numeric_limits<double>::infinity();
    for (const auto& t : corners_) {
        best = std::min(best, (closest_point_on_triangle(p, t[0], t[1], t[2]) - p).squaredNorm());
    }
    return std::sqrt(best);
}

double TriangleMesh::winding_number(const Vec3& p) const {
    // Van Oosterom and Strackee's solid angle of each triangle seen from p.
    double total = 0.0;
    for (const auto& t : corners_) {
        const Vec3 a = t[0] - p, b = t[1] - p, c = t[2] - p;
        const double la = a.norm(), lb = b.norm(), lc = c.norm();
        const double det = a.dot(b.cross(c));
        const double div = la * lb * lc + a.dot(b) * lc + a.dot(c) * lb + b.dot(c) * la;
        total += 2.0 * std::atan2(det, div);
    }
    return total / (4.0 * M_PI);
}

bool TriangleMesh::contains(const Vec3& p) const {
    return std::abs(winding_number(p)) >= 0.5;
}

std::vector<Vec3> TriangleMesh::surface_samples(double spacing, double* covering_radius,
                                                std::vector<Vec3>* normals,
                                                std::vector<int>* triangle_of) const {
    if (!(spacing > 0.0)) {
        throw RaptorError("TriangleMesh::surface_samples: spacing " + to_string(spacing) +
                          " must be > 0");
    }
    std::vector<Vec3> out;
    double radius = 0.0;
    for (size_t index = 0; index < corners_.size(); index++) {
        const auto& t = corners_[index];
        const double longest =
            std::max({(t[1] - t[0]).norm(), (t[2] - t[1]).norm(), (t[0] - t[2]).norm()});
        const int k = std::max(1, static_cast<int>(std::ceil(longest / spacing)));
        // The k^2 pieces are copies of the triangle scaled by 1 / k; any point of an acute
        // triangle is within its circumradius <= longest / sqrt(3) of a corner, of an obtuse
        // one within half its longest edge.
        radius = std::max(radius, longest / k / std::sqrt(3.0));
        Vec3 normal = (t[1] - t[0]).cross(t[2] - t[0]);
        normal = normal.norm() > 0.0 ? Vec3(normal.normalized()) : Vec3::Zero();
        for (int i = 0; i <= k; i++) {
            for (int j = 0; i + j <= k; j++) {
                out.push_back(t[0] + (t[1] - t[0]) * (static_cast<double>(i) / k) +
                              (t[2] - t[0]) * (static_cast<double>(j) / k));
                if (normals != nullptr) {
                    normals->push_back(normal);
                }
                if (triangle_of != nullptr) {
                    triangle_of->push_back(static_cast<int>(index));
                }
            }
        }
    }
    if (covering_radius != nullptr) {
        // Rounding of the corners: a margin far below any use of the radius.
        *covering_radius = radius * (1.0 + 1e-9) + 1e-12;
    }
    return out;
}

std::vector<LocalSphere> cover_mesh(const TriangleMesh& mesh, double max_excess, int max_count,
                                    double* excess) {
    if (!(max_excess > 0.0) || max_count < 1) {
        throw RaptorError("cover_mesh: max_excess " + to_string(max_excess) + " and max_count " +
                          std::to_string(max_count) + " must be > 0");
    }
    double h = 0.0;
    std::vector<Vec3> normals;
    // The covering radius adds to every sphere's reach: keep it a quarter of the allowance.
    std::vector<Vec3> samples;
    {
        // Corners shared by triangles once (the first triangle's normal), in a fixed order.
        std::vector<Vec3> normals_all;
        // No finer than a hundredth of the mesh's size: a tiny max_excess would ask for
        // billions of samples (the bound below counts the covering radius either way).
        Vec3 lo = mesh.triangle(0)[0], hi = lo;
        for (int k = 0; k < mesh.size(); k++) {
            for (const Vec3& corner : mesh.triangle(k)) {
                lo = lo.cwiseMin(corner);
                hi = hi.cwiseMax(corner);
            }
        }
        const double spacing = std::max(0.25 * max_excess * std::sqrt(3.0), (hi - lo).norm() / 100);
        const std::vector<Vec3> all = mesh.surface_samples(spacing, &h, &normals_all);
        std::vector<int> order(all.size());
        for (size_t k = 0; k < order.size(); k++) {
            order[k] = static_cast<int>(k);
        }
        auto less = [&](int i, int j) {
            return std::lexicographical_compare(all[i].data(), all[i].data() + 3, all[j].data(),
                                                all[j].data() + 3) ||
                   (all[i] == all[j] && i < j);
        };
        std::sort(order.begin(), order.end(), less);
        for (size_t k = 0; k < order.size(); k++) {
            if (k == 0 || all[order[k]] != all[order[k - 1]]) {
                samples.push_back(all[order[k]]);
                normals.push_back(normals_all[order[k]]);
            }
        }
    }

    auto farthest = [&](const std::vector<int>& members, const Vec3& c) {
        double r = 0.0;
        for (int s : members) {
            r = std::max(r, (samples[s] - c).norm());
        }
        return r;
    };
    auto fit = [&](Cluster& cluster) {
        const std::vector<int>& members = cluster.samples;
        // Badoiu and Clarkson's minimum enclosing ball iteration: step towards the farthest
        // point by 1 / (i + 1).
        Vec3 c = Vec3::Zero();
        Vec3 normal = Vec3::Zero();
        for (int s : members) {
            c += samples[s];
            normal += normals[s];
        }
        c /= static_cast<double>(members.size());
        for (int i = 1; i <= 100; i++) {
            int far = members.front();
            double best = -1.0;
            for (int s : members) {
                const double d = (samples[s] - c).squaredNorm();
                if (d > best) {
                    best = d;
                    far = s;
                }
            }
            c += (samples[far] - c) / (i + 1.0);
        }
        const double r0 = farthest(members, c);
        // Inward along the cluster's mean normal (meshes are oriented outward) the sphere grows
        // but its centre gains depth: keep the move that lowers r - depth most.
        const bool has_normal = normal.norm() > 0.3 * members.size();
        const Vec3 inward = has_normal ? Vec3(-normal.normalized()) : Vec3::Zero();
        cluster.excess = std::numeric_limits<double>::infinity();
        for (double step : {0.0, 0.25, 0.5, 1.0, 1.5, 2.5}) {
            if (step > 0.0 && !has_normal) {
                break;
            }
            const Vec3 center = c + step * r0 * inward;
            const double r = farthest(members, center) + h;
            const double depth = mesh.distance(center);
            const double reach = mesh.contains(center) ? r - depth : r + depth;
            if (reach < cluster.excess) {
                cluster.excess = std::max(0.0, reach);
                cluster.sphere = {center, r};
            }
        }
        cluster.splittable = members.size() >= 2;
    };

    std::vector<Cluster> clusters(1);
    for (int s = 0; s < static_cast<int>(samples.size()); s++) {
        clusters[0].samples.push_back(s);
    }
    fit(clusters[0]);
    while (static_cast<int>(clusters.size()) < max_count) {
        int worst = -1;
        for (int k = 0; k < static_cast<int>(clusters.size()); k++) {
            if (clusters[k].splittable &&
                (worst < 0 || clusters[k].excess > clusters[worst].excess)) {
                worst = k;
            }
        }
        if (worst < 0 || clusters[worst].excess <= max_excess) {
            break;
        }
        // Split at the middle of the cluster's extent along one of its principal axes: the
        // one whose halves reach least beyond the solid (a thin plate's two faces are best
        // kept in one sphere, split across the plate).
        Cluster& cluster = clusters[worst];
        Vec3 mean = Vec3::Zero();
        for (int s : cluster.samples) {
            mean += samples[s];
        }
        mean /= static_cast<double>(cluster.samples.size());
        Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
        for (int s : cluster.samples) {
            covariance += (samples[s] - mean) * (samples[s] - mean).transpose();
        }
        const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(covariance);
        Cluster a, b;
        double best = std::numeric_limits<double>::infinity();
        for (int column = 2; column >= 0; column--) {
            const Vec3 axis = eigen.eigenvectors().col(column);
            double lo = std::numeric_limits<double>::infinity(), hi = -lo;
            for (int s : cluster.samples) {
                const double x = axis.dot(samples[s]);
                lo = std::min(lo, x);
                hi = std::max(hi, x);
            }
            Cluster first, second;
            for (int s : cluster.samples) {
                (axis.dot(samples[s]) <= 0.5 * (lo + hi) ? first : second).samples.push_back(s);
            }
            if (first.samples.empty() || second.samples.empty()) {
                continue;
            }
            fit(first);
            fit(second);
            const double reach = std::max(first.excess, second.excess);
            if (reach < best) {
                best = reach;
                a = std::move(first);
                b = std::move(second);
            }
        }
        if (a.samples.empty()) {
            cluster.splittable = false;  // coincident samples
            continue;
        }
        cluster = std::move(a);
        clusters.push_back(std::move(b));
    }
    std::vector<LocalSphere> out;
    double reach = 0.0;
    for (const Cluster& cluster : clusters) {
        out.push_back(cluster.sphere);
        reach = std::max(reach, cluster.excess);
    }
    if (excess != nullptr) {
        *excess = reach;
    }
    return out;
}

double grow_to_contain(std::vector<LocalSphere>& spheres, const TriangleMesh& mesh, double spacing,
                       std::vector<std::vector<Vec3>>* shares, double* covering_radius,
                       std::vector<std::vector<int>>* share_triangles) {
    if (spheres.empty()) {
        throw RaptorError("grow_to_contain: no spheres to grow");
    }
    double h = 0.0;
    std::vector<int> triangle_of;
    const std::vector<Vec3> samples = mesh.surface_samples(spacing, &h, nullptr, &triangle_of);
    // Each sample goes to the sphere that needs the least growth to hold it; each sphere grows
    // by the most its samples need. Growing one at a time instead would let a grown sphere win
    // every later sample and snowball. The largest growth is the cover's deficiency plus the
    // covering radius, the least any growth of these spheres can be.
    std::vector<double> original, need(spheres.size(), 0.0);
    if (shares != nullptr) {
        shares->assign(spheres.size(), {});
    }
    if (share_triangles != nullptr) {
        share_triangles->assign(spheres.size(), {});
    }
    for (const LocalSphere& s : spheres) {
        original.push_back(s.radius);
    }
    for (size_t i = 0; i < samples.size(); i++) {
        const Vec3& p = samples[i];
        int best = 0;
        double least = std::numeric_limits<double>::infinity();
        for (int k = 0; k < static_cast<int>(spheres.size()); k++) {
            const double d = (p - spheres[k].center).norm() + h - spheres[k].radius;
            if (d < least) {
                least = d;
                best = k;
            }
        }
        need[best] = std::max(need[best], least);
        if (shares != nullptr) {
            (*shares)[best].push_back(p);
        }
        // Samples come triangle by triangle: the list stays ascending without duplicates.
        if (share_triangles != nullptr && ((*share_triangles)[best].empty() ||
                                           (*share_triangles)[best].back() != triangle_of[i])) {
            (*share_triangles)[best].push_back(triangle_of[i]);
        }
    }
    if (covering_radius != nullptr) {
        *covering_radius = h;
    }
    for (size_t k = 0; k < spheres.size(); k++) {
        spheres[k].radius += need[k];
    }
    double growth = 0.0;
    for (size_t k = 0; k < spheres.size(); k++) {
        growth = std::max(growth, spheres[k].radius - original[k]);
    }
    return growth;
}

}  // namespace RAPTOR
