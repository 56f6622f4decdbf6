#include "SphereCollisionChecker.h"

#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

#include "JointTransforms.h"

namespace RAPTOR {

SphereCollisionChecker::SphereCollisionChecker(std::shared_ptr<const Model> model_in,
                                               std::vector<CollisionSphere> spheres_in,
                                               Obstacles obstacles_in,
                                               CollisionSettings settings_in)
    : model(std::move(model_in)),
      spheres(std::move(spheres_in)),
      obstacles(std::move(obstacles_in)),
      settings(std::move(settings_in)) {
    if (!model) {
        throw RaptorError("SphereCollisionChecker: the model is null");
    }
    obstacles.validate("SphereCollisionChecker");
    for (const CollisionSphere& sphere : spheres) {
        const int id = model->frame_id(sphere.frame);  // throws naming an unknown frame
        const Frame& frame = model->frames()[id];
        sphere_body_.push_back(frame.body);
        sphere_local_.push_back(frame.placement.act(sphere.center));
    }
    obstacle_pairs = CollisionAvoidance::reachable_pairs(
        *model, spheres, obstacles, 0.0, settings.allowed, settings.allowed_spheres);
    if (settings.self_collision) {
        self_pairs = CollisionAvoidance::self_pairs(*model, spheres, settings);
    }
    centers_.resize(spheres.size());
}

void SphereCollisionChecker::compute_centers(const VecX& q) {
    if (q.size() != model->nv()) {
        throw RaptorError("SphereCollisionChecker: q has dim " + std::to_string(q.size()) +
                          ", the model has nv = " + std::to_string(model->nv()));
    }
    compute_body_poses(*model, q, body_poses_);
    for (size_t s = 0; s < spheres.size(); s++) {
        const int b = sphere_body_[s];
        centers_[s] = b < 0 ? sphere_local_[s] : body_poses_[b].act(sphere_local_[s]);
    }
    queries++;
}

bool SphereCollisionChecker::is_clear(const VecX& q, double margin) {
    compute_centers(q);
    for (const auto& [s, o] : obstacle_pairs) {
        if (obstacles.signed_distance(o, centers_[s]) - spheres[s].radius < margin) {
            return false;
        }
    }
    for (const auto& [a, b] : self_pairs) {
        const double reach =
            spheres[a].self_collision_radius() + spheres[b].self_collision_radius() + margin;
        if ((centers_[a] - centers_[b]).squaredNorm() < reach * reach) {
            return false;
        }
    }
    return true;
}

SphereContact SphereCollisionChecker::closest(const VecX& q) {
    compute_centers(q);
    SphereContact best;
    best.distance = std::numeric_limits<double>::infinity();
    for (const auto& [s, o] : obstacle_pairs) {
        const double d = obstacles.signed_distance(o, centers_[s]) - spheres[s].radius;
        if (d < best.distance) {
            best = {s, o, -1, d};
        }
    }
    for (const auto& [a, b] : self_pairs) {
        const double d = (centers_[a] - centers_[b]).norm() - spheres[a].self_collision_radius() -
                         spheres[b].self_collision_radius();
        if (d < best.distance) {
            best = {a, -1, b, d};
        }
    }
    return best;
}

std::string SphereCollisionChecker::describe(const SphereContact& contact) const {
    if (contact.sphere < 0) {
        return "no pair is checked";
    }
    std::ostringstream out;
    const CollisionSphere& a = spheres[contact.sphere];
    out << a.frame << " (sphere " << a.name << ") against ";
    if (contact.obstacle >= 0) {
        out << obstacles.description(contact.obstacle);
    } else {
        const CollisionSphere& b = spheres[contact.other];
        out << b.frame << " (sphere " << b.name << ")";
    }
    out << std::fixed << std::setprecision(1) << ", " << 1000.0 * std::abs(contact.distance)
        << " mm " << (contact.distance < 0.0 ? "deep" : "clear");
    return out.str();
}

AllowedCollisions SphereCollisionChecker::far_pairs(const std::vector<VecX>& configurations,
                                                    double distance) {
    // The smallest clearance of each checked pair over the configurations.
    std::vector<double> nearest_obstacle(obstacle_pairs.size(),
                                         std::numeric_limits<double>::infinity());
    std::vector<double> nearest_self(self_pairs.size(), std::numeric_limits<double>::infinity());
    for (const VecX& q : configurations) {
        compute_centers(q);
        for (size_t k = 0; k < obstacle_pairs.size(); k++) {
            const auto [s, o] = obstacle_pairs[k];
            nearest_obstacle[k] = std::min(
                nearest_obstacle[k], obstacles.signed_distance(o, centers_[s]) - spheres[s].radius);
        }
        for (size_t k = 0; k < self_pairs.size(); k++) {
            const auto [a, b] = self_pairs[k];
            nearest_self[k] = std::min(nearest_self[k], (centers_[a] - centers_[b]).norm() -
                                                            spheres[a].self_collision_radius() -
                                                            spheres[b].self_collision_radius());
        }
    }
    AllowedCollisions far;
    for (size_t k = 0; k < obstacle_pairs.size(); k++) {
        if (nearest_obstacle[k] > distance) {
            far.allow(spheres[obstacle_pairs[k].first].name,
                      obstacles.name(obstacle_pairs[k].second));
        }
    }
    for (size_t k = 0; k < self_pairs.size(); k++) {
        if (nearest_self[k] > distance) {
            far.allow(spheres[self_pairs[k].first].name, spheres[self_pairs[k].second].name);
        }
    }
    return far;
}

}  // namespace RAPTOR
