#include "SphereCollisionChecker.h"

#include <algorithm>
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
    // The levers: walking up from the sphere's body, the distance from each joint's origin (on
    // its axis) to the centre is at most the offsets below it added up; a prismatic joint on
    // the way adds its longest travel.
    const VecX& lower = model->position_lower();
    const VecX& upper = model->position_upper();
    for (size_t k = 0; k < spheres.size(); k++) {
        std::vector<std::pair<int, double>> levers;
        double reach = sphere_local_[k].norm();
        for (int b = sphere_body_[k]; b >= 0; b = model->parents()[b]) {
            const bool prismatic = model->joint_types()[b] == JointType::Prismatic;
            levers.emplace_back(b, prismatic ? -1.0 : reach);
            reach += model->joint_placements()[b].p.norm();
            if (prismatic) {
                const int dof = model->body_dofs()[b];
                const double k_b = model->body_multipliers()(b), c_b = model->body_offsets()(b);
                reach +=
                    std::max(std::abs(k_b * lower(dof) + c_b), std::abs(k_b * upper(dof) + c_b));
            }
        }
        sphere_levers_.push_back(std::move(levers));
    }
    sphere_motion_.resize(spheres.size());
    for (const auto& [a, b] : self_pairs) {
        std::vector<SelfLever> levers;
        for (const auto& [one, other] : {std::pair<int, int>{a, b}, {b, a}}) {
            for (const auto& [body, lever] : sphere_levers_[one]) {
                bool shared = false;
                for (const auto& above_other : sphere_levers_[other]) {
                    shared = shared || above_other.first == body;
                }
                if (!shared) {
                    levers.push_back({body, one, lever});
                }
            }
        }
        self_levers_.push_back(std::move(levers));
    }
}

void SphereCollisionChecker::change_bounds(const VecX& qa, const VecX& qb, double& obstacle,
                                           double& self) {
    if (qa.size() != model->nv() || qb.size() != model->nv()) {
        throw RaptorError(
            "SphereCollisionChecker::clearance_change_bound: configurations of dims " +
            std::to_string(qa.size()) + " and " + std::to_string(qb.size()) +
            ", the model has nv = " + std::to_string(model->nv()));
    }
    body_rates(*model, qb - qa, body_step_);
    // A point of a share lies within radius[k] of the centre: its lever is that much longer.
    auto extra = [&](int k, bool on_shares) {
        return on_shares && shares_ ? std::max(0.0, shares_->samples->radius[k]) : 0.0;
    };
    obstacle = 0.0;
    for (size_t k = 0; k < spheres.size(); k++) {
        double motion = 0.0;
        for (const auto& [b, lever] : sphere_levers_[k]) {
            motion += (lever < 0.0 ? 1.0 : lever + extra(k, true)) * std::abs(body_step_(b));
        }
        sphere_motion_[k] = motion;
    }
    for (const auto& [s, o] : shares_ ? mesh_pairs_ : obstacle_pairs) {
        obstacle = std::max(obstacle, sphere_motion_[s]);
    }
    self = 0.0;
    for (const auto& levers : self_levers_) {
        double motion = 0.0;
        for (const SelfLever& l : levers) {
            motion += (l.lever < 0.0 ? 1.0 : l.lever + extra(l.sphere, mesh_self_pairs_)) *
                      std::abs(body_step_(l.body));
        }
        self = std::max(self, motion);
    }
    if (!std::isfinite(obstacle)) {
        obstacle = std::numeric_limits<double>::infinity();
    }
    if (!std::isfinite(self)) {
        self = std::numeric_limits<double>::infinity();
    }
}

double SphereCollisionChecker::clearance_change_bound(const VecX& qa, const VecX& qb) {
    double obstacle = 0.0, self = 0.0;
    change_bounds(qa, qb, obstacle, self);
    return std::max(obstacle, self);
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

std::shared_ptr<const SphereCollisionChecker::MeshShares> SphereCollisionChecker::prepare_meshes(
    const Model& model, const std::vector<CollisionSphere>& spheres,
    std::shared_ptr<const MeshSamples> meshes) {
    if (!meshes) {
        return nullptr;
    }
    if (meshes->radius.size() != spheres.size() || meshes->points.size() != spheres.size()) {
        throw RaptorError("SphereCollisionChecker::use_meshes: samples for " +
                          std::to_string(meshes->radius.size()) + " spheres, the checker has " +
                          std::to_string(spheres.size()));
    }
    auto out = std::make_shared<MeshShares>();
    out->samples = meshes;
    // The bounding sphere of items [begin, end): centre the mean, radius the farthest reach.
    auto bound = [](int begin, int end, auto center_of, auto radius_of) {
        MeshShares::Bound b;
        b.begin = begin;
        b.end = end;
        for (int i = begin; i < end; i++) {
            b.center += center_of(i);
        }
        b.center /= end - begin;
        for (int i = begin; i < end; i++) {
            b.radius = std::max(b.radius, (center_of(i) - b.center).norm() + radius_of(i));
        }
        return b;
    };
    for (size_t k = 0; k < spheres.size(); k++) {
        const Frame& frame = model.frames()[model.frame_id(spheres[k].frame)];
        std::vector<Eigen::Vector3d> points;
        for (const Eigen::Vector3d& p : meshes->points[k]) {
            points.push_back(frame.placement.act(p));
        }
        std::vector<MeshShares::Bound> runs, blocks;
        const int n = static_cast<int>(points.size());
        for (int begin = 0; begin < n; begin += 32) {
            runs.push_back(bound(
                begin, std::min(begin + 32, n), [&](int i) { return points[i]; },
                [](int) { return 0.0; }));
        }
        const int r = static_cast<int>(runs.size());
        for (int begin = 0; begin < r; begin += 32) {
            blocks.push_back(bound(
                begin, std::min(begin + 32, r), [&](int i) { return runs[i].center; },
                [&](int i) { return runs[i].radius; }));
        }
        out->points.push_back(std::move(points));
        out->runs.push_back(std::move(runs));
        out->blocks.push_back(std::move(blocks));
    }
    return out;
}

void SphereCollisionChecker::use_meshes(std::shared_ptr<const MeshSamples> meshes,
                                        bool self_pairs) {
    use_meshes(prepare_meshes(*model, spheres, std::move(meshes)), self_pairs);
}

void SphereCollisionChecker::use_meshes(std::shared_ptr<const MeshShares> prepared,
                                        bool self_pairs) {
    shares_ = std::move(prepared);
    mesh_self_pairs_ = self_pairs;
    mesh_pairs_.clear();
    if (!shares_) {
        return;
    }
    if (shares_->points.size() != spheres.size()) {
        throw RaptorError("SphereCollisionChecker::use_meshes: prepared for " +
                          std::to_string(shares_->points.size()) + " spheres, the checker has " +
                          std::to_string(spheres.size()));
    }
    std::vector<CollisionSphere> grown = spheres;
    for (size_t k = 0; k < spheres.size(); k++) {
        grown[k].radius = std::max(spheres[k].radius, shares_->samples->radius[k]);
    }
    mesh_pairs_ = CollisionAvoidance::reachable_pairs(*model, grown, obstacles, 0.0,
                                                      settings.allowed, settings.allowed_spheres);
}

SampleCheck SphereCollisionChecker::check_samples(const std::vector<VecX>& qs) {
    SampleCheck out;
    out.closest.distance = std::numeric_limits<double>::infinity();
    const int count = static_cast<int>(qs.size());
    std::vector<double> lower(count, std::numeric_limits<double>::infinity());
    std::vector<char> failed(count, 0);
    std::vector<SphereContact> contacts(count);
    auto measure = [&](int i) {
        const SphereContact c = closest(qs[i]);
        out.measured++;
        if (c.sphere >= 0 && c.distance < out.closest.distance) {
            out.closest = c;
        }
        if (c.sphere >= 0 && c.distance < 0.0) {
            failed[i] = 1;
            contacts[i] = c;
        }
        return c;
    };
    auto collect = [&]() {
        for (int i = 0; i < count; i++) {
            if (failed[i]) {
                out.failing.push_back(i);
                out.failing_contacts.push_back(contacts[i]);
            }
        }
        return out;
    };
    for (int i = 0; i < count;) {
        const SphereContact c = measure(i);
        if (c.sphere < 0) {
            return collect();  // no pair is checked
        }
        // The obstacle pairs and the self pairs apart: a self pair moves only with the joints
        // between its spheres.
        const double obstacle_clearance = least_obstacle_, self_clearance = least_self_;
        int j = i + 1;
        for (; j < count && c.distance > 0.0; j++) {
            double obstacle = 0.0, self = 0.0;
            change_bounds(qs[i], qs[j], obstacle, self);
            if (!(obstacle < obstacle_clearance) || !(self < self_clearance)) {
                break;
            }
            lower[j] = std::min(obstacle_clearance - obstacle, self_clearance - self);
        }
        i = j;
    }
    // The skipped configurations that might hold the closest pair (none of them fails: each is
    // clear by its lower bound > 0).
    for (int i = 0; i < count; i++) {
        if (std::isfinite(lower[i]) && lower[i] < out.closest.distance) {
            measure(i);
        }
    }
    return collect();
}

double SphereCollisionChecker::self_pair_clearance(const VecX& q, int a, int b) {
    compute_centers(q);
    return (centers_[a] - centers_[b]).norm() - spheres[a].self_collision_radius() -
           spheres[b].self_collision_radius();
}

double SphereCollisionChecker::sphere_clearance(const VecX& q, int k) {
    compute_centers(q);
    double least = std::numeric_limits<double>::infinity();
    for (const auto& [s, o] : obstacle_pairs) {
        if (s == k) {
            least = std::min(least, obstacles.signed_distance(o, centers_[s]) - spheres[s].radius);
        }
    }
    return least;
}

SphereContact SphereCollisionChecker::closest(const VecX& q) {
    compute_centers(q);
    SphereContact best;
    best.distance = std::numeric_limits<double>::infinity();
    if (shares_) {
        const MeshShares& shares = *shares_;
        const double h = shares.samples->covering_radius;
        for (const auto& [s, o] : mesh_pairs_) {
            const double broad = obstacles.signed_distance(o, centers_[s]) -
                                 std::max(spheres[s].radius, shares.samples->radius[s]);
            if (broad >= 0.0 || shares.points[s].empty()) {
                if (broad < best.distance) {
                    best = {s, o, -1, broad, false};
                }
                continue;
            }
            const int b = sphere_body_[s];
            auto place = [&](const Eigen::Vector3d& p) {
                return b < 0 ? p : Eigen::Vector3d(body_poses_[b].act(p));
            };
            // The least signed distance of the share's points; a block or run whose bounding
            // sphere is farther than the least so far cannot lower it.
            // Only values below the least so far matter.
            double d = std::isfinite(best.distance) ? best.distance + h
                                                    : std::numeric_limits<double>::infinity();
            const auto& runs = shares.runs[s];
            const auto& points = shares.points[s];
            for (const MeshShares::Bound& block : shares.blocks[s]) {
                if (obstacles.signed_distance(o, place(block.center)) - block.radius >= d) {
                    continue;
                }
                for (int r = block.begin; r < block.end; r++) {
                    if (obstacles.signed_distance(o, place(runs[r].center)) - runs[r].radius >= d) {
                        continue;
                    }
                    for (int i = runs[r].begin; i < runs[r].end; i++) {
                        d = std::min(d, obstacles.signed_distance(o, place(points[i])));
                    }
                }
            }
            d -= h;
            if (d < best.distance) {
                best = {s, o, -1, d, true};
            }
        }
    } else {
        for (const auto& [s, o] : obstacle_pairs) {
            const double d = obstacles.signed_distance(o, centers_[s]) - spheres[s].radius;
            if (d < best.distance) {
                best = {s, o, -1, d, false};
            }
        }
    }
    least_obstacle_ = best.distance;
    least_self_ = std::numeric_limits<double>::infinity();
    for (const auto& [a, b] : self_pairs) {
        if (shares_ && mesh_self_pairs_ && !shares_->points[a].empty() &&
            !shares_->points[b].empty()) {
            // The grown spheres hold the shares: clear by d >= 0, a lower bound of the meshes'.
            const double broad = (centers_[a] - centers_[b]).norm() - shares_->samples->radius[a] -
                                 shares_->samples->radius[b];
            const bool narrow = broad < 0.0;
            const double d = narrow ? mesh_self_clearance(a, b, best.distance) : broad;
            least_self_ = std::min(least_self_, d);
            if (d < best.distance) {
                best = {a, -1, b, d, narrow};
            }
            continue;
        }
        const double d = (centers_[a] - centers_[b]).norm() - spheres[a].self_collision_radius() -
                         spheres[b].self_collision_radius();
        least_self_ = std::min(least_self_, d);
        if (d < best.distance) {
            best = {a, -1, b, d, false};
        }
    }
    return best;
}

double SphereCollisionChecker::mesh_self_clearance(int a, int b, double cutoff) {
    const MeshShares& shares = *shares_;
    const double h = shares.samples->covering_radius;
    // Every surface point lies within h of a sample: samples 2h + d apart keep the surfaces d
    // apart. Only distances below the caller's cutoff matter. Branch and bound: block pairs in
    // the order of their bounding spheres' distance, stopping at the first that cannot come
    // below the least so far; within a pair, run pairs likewise skipped.
    const int body_a = sphere_body_[a], body_b = sphere_body_[b];
    auto place = [&](int body, const Eigen::Vector3d& p) {
        return body < 0 ? p : Eigen::Vector3d(body_poses_[body].act(p));
    };
    double d = std::isfinite(cutoff) ? cutoff + 2.0 * h : std::numeric_limits<double>::infinity();
    const auto& blocks_a = shares.blocks[a];
    const auto& blocks_b = shares.blocks[b];
    const auto& runs_a = shares.runs[a];
    const auto& runs_b = shares.runs[b];
    const auto& points_a = shares.points[a];
    const auto& points_b = shares.points[b];
    block_pairs_.clear();
    const int nb = static_cast<int>(blocks_b.size());
    for (int ia = 0; ia < static_cast<int>(blocks_a.size()); ia++) {
        const Eigen::Vector3d ca = place(body_a, blocks_a[ia].center);
        for (int ib = 0; ib < nb; ib++) {
            const double bound = (ca - place(body_b, blocks_b[ib].center)).norm() -
                                 blocks_a[ia].radius - blocks_b[ib].radius;
            if (bound < d) {
                block_pairs_.emplace_back(bound, ia * nb + ib);
            }
        }
    }
    std::sort(block_pairs_.begin(), block_pairs_.end());
    for (const auto& [bound, index] : block_pairs_) {
        if (bound >= d) {
            break;
        }
        const MeshShares::Bound& block_a = blocks_a[index / nb];
        const MeshShares::Bound& block_b = blocks_b[index % nb];
        for (int ra = block_a.begin; ra < block_a.end; ra++) {
            const Eigen::Vector3d cra = place(body_a, runs_a[ra].center);
            for (int rb = block_b.begin; rb < block_b.end; rb++) {
                if ((cra - place(body_b, runs_b[rb].center)).norm() - runs_a[ra].radius -
                        runs_b[rb].radius >=
                    d) {
                    continue;
                }
                for (int i = runs_a[ra].begin; i < runs_a[ra].end; i++) {
                    const Eigen::Vector3d pa = place(body_a, points_a[i]);
                    for (int j = runs_b[rb].begin; j < runs_b[rb].end; j++) {
                        d = std::min(d, (pa - place(body_b, points_b[j])).norm());
                    }
                }
            }
        }
    }
    return d - 2.0 * h;
}

std::string SphereCollisionChecker::describe(const SphereContact& contact) const {
    if (contact.sphere < 0) {
        return "no pair is checked";
    }
    std::ostringstream out;
    const CollisionSphere& a = spheres[contact.sphere];
    out << a.frame << (contact.on_mesh ? " (its mesh, the part sphere " : " (sphere ") << a.name
        << (contact.on_mesh ? " holds) against " : ") against ");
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
