#include "CollisionGeometry.h"

#include <cmath>
#include <iostream>
#include <limits>
#include <map>
#include <set>

#include "MeshCover.h"
#include "MeshFiles.h"

namespace RAPTOR {

namespace {

void check_cover_arguments(const std::string& who, double max_excess, int max_count) {
    if (!(max_excess >= 0.0) || !std::isfinite(max_excess)) {
        throw RaptorError(who + ": max_excess = " + to_string(max_excess) +
                          ", expected a finite value >= 0");
    }
    if (max_count < 1) {
        throw RaptorError(who + ": max_count = " + std::to_string(max_count) +
                          ", expected at least 1");
    }
}

}  // namespace

std::vector<LocalSphere> cover_box(const Eigen::Vector3d& size, double max_excess, int max_count,
                                   double* excess) {
    check_cover_arguments("cover_box", max_excess, max_count);
    if (!size.allFinite() || !(size.minCoeff() > 0.0)) {
        throw RaptorError("cover_box: sizes (" + to_string(size(0)) + ", " + to_string(size(1)) +
                          ", " + to_string(size(2)) + ") must be finite and > 0");
    }
    Eigen::Vector3i n(1, 1, 1);
    const auto half_sizes = [&](const Eigen::Vector3i& cells) {
        return Eigen::Vector3d(size.array() / (2.0 * cells.cast<double>().array()));
    };
    Eigen::Vector3d h = half_sizes(n);
    while (h.norm() - h.minCoeff() > max_excess) {
        Eigen::Index longest = 0;
        h.maxCoeff(&longest);
        Eigen::Vector3i more = n;
        more(longest)++;
        if (more.prod() > max_count) {
            break;
        }
        n = more;
        h = half_sizes(n);
    }
    if (excess != nullptr) {
        *excess = h.norm() - h.minCoeff();
    }
    std::vector<LocalSphere> spheres;
    for (int i = 0; i < n(0); i++) {
        for (int j = 0; j < n(1); j++) {
            for (int k = 0; k < n(2); k++) {
                const Eigen::Vector3d index(2 * i + 1, 2 * j + 1, 2 * k + 1);
                spheres.push_back({-0.5 * size + h.cwiseProduct(index), h.norm()});
            }
        }
    }
    return spheres;
}

std::vector<LocalSphere> cover_cylinder(double radius, double length, double max_excess,
                                        int max_count, double* excess) {
    check_cover_arguments("cover_cylinder", max_excess, max_count);
    if (!(radius > 0.0) || !(length > 0.0) || !std::isfinite(radius) || !std::isfinite(length)) {
        throw RaptorError("cover_cylinder: radius " + to_string(radius) + " and length " +
                          to_string(length) + " must be finite and > 0");
    }
    const auto excess_of = [&](int n) {
        const double d = length / n, R = std::sqrt(radius * radius + d * d / 4);
        return std::max(R - radius, R - d / 2);
    };
    int chosen = 1;
    for (int n = 1; n <= max_count; n++) {
        if (excess_of(n) <= max_excess) {
            chosen = n;
            break;
        }
        if (excess_of(n) < excess_of(chosen)) {
            chosen = n;
        }
    }
    if (excess != nullptr) {
        *excess = excess_of(chosen);
    }
    const double d = length / chosen, R = std::sqrt(radius * radius + d * d / 4);
    std::vector<LocalSphere> spheres;
    for (int k = 0; k < chosen; k++) {
        spheres.push_back({Eigen::Vector3d(0.0, 0.0, -length / 2 + d * (k + 0.5)), R});
    }
    return spheres;
}

std::vector<CollisionSphere> segment_spheres(const Model& model, double radius, double spacing,
                                             int only_body) {
    if (!(radius > 0.0) || !(spacing > 0.0)) {
        throw RaptorError("segment_spheres: radius " + to_string(radius) + " and spacing " +
                          to_string(spacing) + " must be > 0");
    }
    std::vector<CollisionSphere> spheres;
    for (int body = 0; body < model.nb(); body++) {
        if (only_body != -2 && body != only_body) {
            continue;
        }
        const std::string& link = model.body_names()[body];
        int count = 0;
        for (const Eigen::Vector3d& end : model.segment_ends(body)) {
            if (end.norm() < 1e-6) {
                continue;
            }
            const int n = static_cast<int>(std::ceil(end.norm() / spacing)) + 1;
            for (int k = count == 0 ? 0 : 1; k < n; k++) {  // the origin sphere once per body
                spheres.push_back({link, end * (static_cast<double>(k) / (n - 1)), radius,
                                   link + "_" + std::to_string(count++)});
            }
        }
        if (count == 0) {
            spheres.push_back({link, Eigen::Vector3d::Zero(), radius, link + "_0"});
        }
    }
    return spheres;
}

SphereCover collision_spheres_from_urdf(const Model& model, const SphereCoverSettings& settings) {
    check_cover_arguments("collision_spheres_from_urdf", settings.max_excess,
                          settings.max_spheres_per_shape);
    SphereCover cover;
    const auto warn = [&](const std::string& message) {
        cover.warnings.push_back(message);
        if (settings.print_warnings) {
            std::cerr << "RAPTOR warning: " << model.source() << ": " << message << "\n";
        }
    };
    std::set<int> fallback_bodies, covered_bodies;
    std::vector<int> counts(model.frames().size(), 0);
    for (const CollisionShape& shape : model.collision_shapes()) {
        const Frame& frame = model.frames()[shape.frame];
        cover.shape_excess.push_back(-1.0);
        if (frame.body < 0 && !settings.include_base) {
            continue;
        }
        std::vector<LocalSphere> local;
        double excess = 0.0;
        Transform placement = shape.origin;
        switch (shape.type) {
            case CollisionShape::Type::Sphere:
                local.push_back({Eigen::Vector3d::Zero(), shape.size(0)});
                break;
            case CollisionShape::Type::Box:
                local = cover_box(shape.size, settings.max_excess, settings.max_spheres_per_shape,
                                  &excess);
                break;
            case CollisionShape::Type::Cylinder:
                local = cover_cylinder(shape.size(0), shape.size(1), settings.max_excess,
                                       settings.max_spheres_per_shape, &excess);
                break;
            case CollisionShape::Type::Mesh: {
                std::string tried;
                const std::string path =
                    resolve_mesh_uri(shape.mesh_uri, model.source(), settings.package_dirs, &tried);
                std::vector<float> triangles;
                std::string problem;
                if (path.empty()) {
                    problem = "cannot be resolved (tried " + tried + ")";
                } else {
                    try {
                        triangles = read_mesh(path, shape.size);
                    } catch (const RaptorError& e) {
                        problem = std::string("cannot be read: ") + e.what();
                    }
                    if (problem.empty() && triangles.empty()) {
                        problem = "has no triangles";
                    }
                }
                if (!problem.empty()) {
                    warn("link '" + frame.name + "': collision mesh '" + shape.mesh_uri + "' " +
                         problem + "; its body gets segment spheres instead");
                    if (frame.body >= 0) {
                        fallback_bodies.insert(frame.body);
                    }
                    continue;
                }
                if (!settings.mesh_bounding_box) {
                    local = cover_mesh(TriangleMesh(triangles), settings.max_excess,
                                       settings.max_spheres_per_shape, &excess);
                    break;
                }
                Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::max());
                Eigen::Vector3d hi = -lo;
                for (size_t v = 0; v + 2 < triangles.size(); v += 3) {
                    const Eigen::Vector3d p(triangles[v], triangles[v + 1], triangles[v + 2]);
                    lo = lo.cwiseMin(p);
                    hi = hi.cwiseMax(p);
                }
                // A flat mesh (a plane) still gets a box: 1 mm thick.
                const Eigen::Vector3d size = (hi - lo).cwiseMax(1e-3);
                local =
                    cover_box(size, settings.max_excess, settings.max_spheres_per_shape, &excess);
                placement = shape.origin * Transform(Eigen::Matrix3d::Identity(), (lo + hi) / 2);
                break;
            }
        }
        cover.shape_excess.back() = excess;
        if (excess > settings.max_excess + 1e-12) {
            warn("link '" + frame.name + "': " + std::to_string(local.size()) + " spheres reach " +
                 to_string(excess) +
                 " m beyond its collision shape, more "
                 "than max_excess " +
                 to_string(settings.max_excess) +
                 (shape.type == CollisionShape::Type::Cylinder
                      ? " (spheres along a cylinder's axis reach at least 0.414 x its radius)"
                      : " (max_spheres_per_shape limits the count)"));
        }
        for (const LocalSphere& sphere : local) {
            cover.spheres.push_back({frame.name, placement.act(sphere.center), sphere.radius,
                                     frame.name + "_c" + std::to_string(counts[shape.frame]++)});
        }
        if (frame.body >= 0) {
            covered_bodies.insert(frame.body);
        }
    }
    for (int body : fallback_bodies) {
        for (CollisionSphere& sphere :
             segment_spheres(model, settings.fallback_radius, settings.fallback_spacing, body)) {
            sphere.name += "_segment";
            cover.spheres.push_back(sphere);
        }
    }
    for (int body = 0; body < model.nb(); body++) {
        if (covered_bodies.count(body) == 0 && fallback_bodies.count(body) == 0) {
            warn("body of joint '" + model.body_joint_names()[body] + "' (link '" +
                 model.body_names()[body] + "') has no <collision> element: no spheres");
        }
    }
    return cover;
}

MeshSamples mesh_samples(const std::vector<CollisionSphere>& spheres, const Model& mesh_model,
                         double spacing, const std::vector<std::string>& package_dirs) {
    MeshSamples out;
    for (const CollisionSphere& sphere : spheres) {
        out.radius.push_back(sphere.radius);
    }
    out.points.resize(spheres.size());
    out.triangles.resize(spheres.size());
    // Each link's meshes, placed in the link's frame (in double precision).
    std::map<std::string, std::vector<std::array<Eigen::Vector3d, 3>>> link_triangles;
    for (const CollisionShape& shape : mesh_model.collision_shapes()) {
        const Frame& frame = mesh_model.frames()[shape.frame];
        if (shape.type != CollisionShape::Type::Mesh) {
            continue;
        }
        std::string tried;
        const std::string path =
            resolve_mesh_uri(shape.mesh_uri, mesh_model.source(), package_dirs, &tried);
        if (path.empty()) {
            throw RaptorError("mesh_samples: " + mesh_model.source() + ", link '" + frame.name +
                              "': mesh '" + shape.mesh_uri + "' cannot be resolved (tried " +
                              tried + ")");
        }
        const std::vector<float> triangles = read_mesh(path, shape.size);
        auto& placed = link_triangles[frame.name];
        for (size_t v = 0; v + 8 < triangles.size(); v += 9) {
            std::array<Eigen::Vector3d, 3> t;
            for (int c = 0; c < 3; c++) {
                t[c] = shape.origin.act(Eigen::Vector3d(
                    triangles[v + 3 * c], triangles[v + 3 * c + 1], triangles[v + 3 * c + 2]));
            }
            placed.push_back(t);
        }
    }
    for (const auto& [link, triangles] : link_triangles) {
        std::vector<int> mine;
        std::vector<LocalSphere> local;
        for (int k = 0; k < static_cast<int>(spheres.size()); k++) {
            if (spheres[k].frame == link) {
                mine.push_back(k);
                local.push_back({spheres[k].center, spheres[k].radius});
            }
        }
        if (mine.empty() && mesh_model.frames()[mesh_model.frame_id(link)].body < 0) {
            continue;  // the fixed base without spheres (SphereCoverSettings::include_base off)
        }
        if (mine.empty()) {
            throw RaptorError("mesh_samples: link '" + link + "' has a collision mesh in " +
                              mesh_model.source() + " but no sphere");
        }
        std::vector<std::vector<Eigen::Vector3d>> shares;
        std::vector<std::vector<int>> share_triangles;
        const double growth = grow_to_contain(local, TriangleMesh(triangles), spacing, &shares,
                                              &out.covering_radius, &share_triangles);
        for (size_t k = 0; k < mine.size(); k++) {
            out.radius[mine[k]] = local[k].radius;
            out.points[mine[k]] = std::move(shares[k]);
            for (int t : share_triangles[k]) {
                out.triangles[mine[k]].push_back(triangles[t]);
            }
        }
        if (growth > 0.0) {
            out.report.push_back(link + ": " + std::to_string(mine.size()) +
                                 " spheres grown by up to " + to_string(1000.0 * growth) + " mm");
        }
    }
    return out;
}

std::vector<std::string> contain_meshes(std::vector<CollisionSphere>& spheres,
                                        const Model& mesh_model, double spacing,
                                        const std::vector<std::string>& package_dirs) {
    const MeshSamples samples = mesh_samples(spheres, mesh_model, spacing, package_dirs);
    for (size_t k = 0; k < spheres.size(); k++) {
        if (spheres[k].self_radius < 0.0) {
            spheres[k].self_radius = spheres[k].radius;
        }
        spheres[k].radius = samples.radius[k];
    }
    return samples.report;
}

}  // namespace RAPTOR
