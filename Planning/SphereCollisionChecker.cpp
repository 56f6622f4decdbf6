#include "SphereCollisionChecker.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <map>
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
    motion_coefficients();
    make_self_units();
    // is_clear's groups: each body's spheres against one obstacle, bounded by one sphere
    // (centred at the mean of their centres).
    std::map<std::pair<int, int>, int> group_of;
    for (const auto& [s, o] : obstacle_pairs) {
        const auto key = std::make_pair(sphere_body_[s], o);
        auto found = group_of.find(key);
        if (found == group_of.end()) {
            found = group_of.emplace(key, static_cast<int>(body_groups_.size())).first;
            BodyObstacleGroup group;
            group.body = key.first;
            group.obstacle = o;
            body_groups_.push_back(group);
        }
        body_groups_[found->second].spheres.push_back(s);
    }
    for (BodyObstacleGroup& group : body_groups_) {
        for (int s : group.spheres) {
            group.center += sphere_local_[s];
        }
        group.center /= static_cast<double>(group.spheres.size());
        for (int s : group.spheres) {
            group.radius = std::max(group.radius,
                                    (sphere_local_[s] - group.center).norm() + spheres[s].radius);
        }
    }
}

void SphereCollisionChecker::make_self_units() {
    self_units_.clear();
    const bool on_links = shares_ && mesh_self_pairs_;
    auto has_triangles = [&](int k) { return on_links && shares_->triangles[k].size() > 0; };
    // The unordered body pair of a sphere pair (by value: std::minmax returns references).
    auto bodies_of = [&](int a, int b) {
        return std::pair<int, int>(std::minmax(sphere_body_[a], sphere_body_[b]));
    };
    // Two links are measured on their whole meshes only when every pair of their spheres with
    // triangles is checked (an allowed sphere pair leaves them pair by pair): the unit's
    // motion bound, the largest of its pairs', must cover every point of both meshes.
    std::map<int, int> spheres_with_triangles;  // by body
    for (size_t k = 0; k < spheres.size(); k++) {
        spheres_with_triangles[sphere_body_[k]] += has_triangles(static_cast<int>(k));
    }
    std::map<std::pair<int, int>, int> checked_pairs;
    for (const auto& [a, b] : self_pairs) {
        if (has_triangles(a) && has_triangles(b)) {
            checked_pairs[bodies_of(a, b)]++;
        }
    }
    auto complete = [&](const std::pair<int, int>& bodies) {
        return checked_pairs[bodies] ==
               spheres_with_triangles[bodies.first] * spheres_with_triangles[bodies.second];
    };
    std::map<std::pair<int, int>, int> unit_of_bodies;
    for (size_t p = 0; p < self_pairs.size(); p++) {
        const auto [a, b] = self_pairs[p];
        const std::pair<int, int> key = bodies_of(a, b);
        if (!has_triangles(a) || !has_triangles(b) || !complete(key)) {
            SelfUnit unit;
            unit.pairs = {static_cast<int>(p)};
            self_units_.push_back(unit);
            continue;
        }
        const auto found = unit_of_bodies.find(key);
        if (found != unit_of_bodies.end()) {
            self_units_[found->second].pairs.push_back(static_cast<int>(p));
            continue;
        }
        SelfUnit unit;
        unit.pairs = {static_cast<int>(p)};
        unit.body_a = key.first;
        unit.body_b = key.second;
        unit.on_links = true;
        unit_of_bodies[key] = static_cast<int>(self_units_.size());
        self_units_.push_back(unit);
    }
}

void SphereCollisionChecker::pair_motions(const VecX& qa, const VecX& qb,
                                          std::vector<double>& self_motion) {
    if (qa.size() != model->nv() || qb.size() != model->nv()) {
        throw RaptorError(
            "SphereCollisionChecker::clearance_change_bound: configurations of dims " +
            std::to_string(qa.size()) + " and " + std::to_string(qb.size()) +
            ", the model has nv = " + std::to_string(model->nv()));
    }
    body_rates(*model, qb - qa, body_step_);
    body_step_ = body_step_.cwiseAbs();
    const auto finite = [](double motion) {
        return std::isfinite(motion) ? motion : std::numeric_limits<double>::infinity();
    };
    motion_.noalias() = sphere_coefficients_ * body_step_;
    for (size_t k = 0; k < spheres.size(); k++) {
        sphere_motion_[k] = finite(motion_(static_cast<Eigen::Index>(k)));
    }
    self_motion.resize(self_levers_.size());
    motion_.noalias() = self_coefficients_ * body_step_;
    for (size_t p = 0; p < self_levers_.size(); p++) {
        self_motion[p] = finite(motion_(static_cast<Eigen::Index>(p)));
    }
}

void SphereCollisionChecker::motion_coefficients() {
    // A point of a share lies within radius[k] of the centre: its lever is that much longer.
    auto extra = [&](int k, bool on_shares) {
        return on_shares && shares_ ? std::max(0.0, shares_->samples->radius[k]) : 0.0;
    };
    const int bodies = model->nb();
    sphere_coefficients_ = MatX::Zero(static_cast<Eigen::Index>(spheres.size()), bodies);
    for (size_t k = 0; k < spheres.size(); k++) {
        for (const auto& [b, lever] : sphere_levers_[k]) {
            sphere_coefficients_(static_cast<Eigen::Index>(k), b) +=
                lever < 0.0 ? 1.0 : lever + extra(static_cast<int>(k), true);
        }
    }
    self_coefficients_ = MatX::Zero(static_cast<Eigen::Index>(self_levers_.size()), bodies);
    for (size_t p = 0; p < self_levers_.size(); p++) {
        for (const SelfLever& l : self_levers_[p]) {
            self_coefficients_(static_cast<Eigen::Index>(p), l.body) +=
                l.lever < 0.0 ? 1.0 : l.lever + extra(l.sphere, mesh_self_pairs_);
        }
    }
    prepare_exact_steps();  // check_samples' steps: the shares' reach changes with them
}

namespace {

/// |R1 - R0| in the 2-norm for two rotations: 2 sin(theta / 2), theta the angle of R1 R0^T
/// (its trace is 1 + 2 cos theta and equals the sum of the entries of R1 .* R0).
double turn_between(const Eigen::Matrix3d& R1, const Eigen::Matrix3d& R0) {
    return std::sqrt(std::max(0.0, 3.0 - R1.cwiseProduct(R0).sum()));
}

}  // namespace

void SphereCollisionChecker::prepare_exact_steps() {
    sphere_reach_.assign(spheres.size(), 0.0);
    if (shares_) {
        for (size_t k = 0; k < spheres.size(); k++) {
            sphere_reach_[k] = std::max(0.0, shares_->samples->radius[k]);
        }
    }
    std::map<std::pair<int, int>, int> index;
    self_bodies_.clear();
    self_body_pair_.assign(self_pairs.size(), -1);
    self_reach_.assign(self_pairs.size(), {0.0, 0.0});
    const bool on_meshes = shares_ && mesh_self_pairs_;
    for (size_t p = 0; p < self_pairs.size(); p++) {
        const auto [a, b] = self_pairs[p];
        const std::pair<int, int> bodies{sphere_body_[a], sphere_body_[b]};
        const auto found = index.find(bodies);
        if (found == index.end()) {
            self_body_pair_[p] = index[bodies] = static_cast<int>(self_bodies_.size());
            self_bodies_.push_back(bodies);
        } else {
            self_body_pair_[p] = found->second;
        }
        self_reach_[p] = {sphere_local_[a].norm() + (on_meshes ? sphere_reach_[a] : 0.0),
                          sphere_local_[b].norm() + (on_meshes ? sphere_reach_[b] : 0.0)};
    }
    last_relative_.assign(self_bodies_.size(), Transform());
    pair_turn_.assign(self_bodies_.size(), 0.0);
    pair_shift_ab_.assign(self_bodies_.size(), 0.0);
    pair_shift_ba_.assign(self_bodies_.size(), 0.0);
    body_turn_.assign(static_cast<size_t>(model->nb()), 0.0);
}

void SphereCollisionChecker::exact_step_motions() {
    body_turn_.resize(body_poses_.size());
    for (size_t b = 0; b < body_poses_.size(); b++) {
        body_turn_[b] = turn_between(body_poses_[b].R, last_poses_[b].R);
    }
    for (size_t k = 0; k < spheres.size(); k++) {
        const int b = sphere_body_[k];
        const double step =
            b < 0 ? 0.0
                  : (centers_[k] - last_centers_[k]).norm() + body_turn_[b] * sphere_reach_[k];
        sphere_motion_[k] = std::min(sphere_motion_[k], step);
    }
    auto pose = [&](int body) { return body < 0 ? Transform() : body_poses_[body]; };
    for (size_t u = 0; u < self_bodies_.size(); u++) {
        const auto [a, b] = self_bodies_[u];
        const Transform relative = pose(b).inverse() * pose(a);  // a's frame seen from b's
        const Transform& last = last_relative_[u];
        pair_turn_[u] = turn_between(relative.R, last.R);
        pair_shift_ab_[u] = (relative.p - last.p).norm();
        // b's origin seen from a's frame: -R^T p.
        pair_shift_ba_[u] =
            (relative.R.transpose() * relative.p - last.R.transpose() * last.p).norm();
        last_relative_[u] = relative;
    }
    for (size_t p = 0; p < self_pairs.size(); p++) {
        const int u = self_body_pair_[p];
        const auto [reach_a, reach_b] = self_reach_[p];
        const double step = std::min(pair_shift_ab_[u] + pair_turn_[u] * reach_a,
                                     pair_shift_ba_[u] + pair_turn_[u] * reach_b);
        self_motion_[p] = std::min(self_motion_[p], step);
    }
}

double SphereCollisionChecker::clearance_change_bound(const VecX& qa, const VecX& qb) {
    pair_motions(qa, qb, self_motion_);
    double bound = 0.0;
    for (const auto& [s, o] : shares_ ? mesh_pairs_ : obstacle_pairs) {
        bound = std::max(bound, sphere_motion_[s]);
    }
    for (double motion : self_motion_) {
        bound = std::max(bound, motion);
    }
    return bound;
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
    for (const BodyObstacleGroup& group : body_groups_) {
        const Eigen::Vector3d center =
            group.body < 0 ? group.center : body_poses_[group.body].act(group.center);
        if (group.spheres.size() > 1 &&
            obstacles.signed_distance(group.obstacle, center) - group.radius >= margin) {
            continue;  // every sphere of the group clears by margin
        }
        for (int s : group.spheres) {
            if (obstacles.signed_distance(group.obstacle, centers_[s]) - spheres[s].radius <
                margin) {
                return false;
            }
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
    std::vector<std::vector<Triangle>> body_triangles(model.nb() + 1);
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
        std::vector<Triangle> triangles;
        if (k < meshes->triangles.size()) {
            for (const Triangle& t : meshes->triangles[k]) {
                triangles.push_back({frame.placement.act(t[0]), frame.placement.act(t[1]),
                                     frame.placement.act(t[2])});
            }
        }
        out->triangles.emplace_back(triangles);
        auto& mine = body_triangles[frame.body + 1];
        mine.insert(mine.end(), triangles.begin(), triangles.end());
        out->points.push_back(std::move(points));
        out->runs.push_back(std::move(runs));
        out->blocks.push_back(std::move(blocks));
    }
    // A triangle in the shares of several spheres of one body is one triangle of its mesh.
    for (std::vector<Triangle>& triangles : body_triangles) {
        auto less = [](const Triangle& x, const Triangle& y) {
            for (int c = 0; c < 3; c++) {
                for (int i = 0; i < 3; i++) {
                    if (x[c](i) != y[c](i)) {
                        return x[c](i) < y[c](i);
                    }
                }
            }
            return false;
        };
        std::sort(triangles.begin(), triangles.end(), less);
        triangles.erase(std::unique(triangles.begin(), triangles.end()), triangles.end());
        out->body_triangles.emplace_back(std::move(triangles));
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
    make_self_units();
    if (!shares_) {
        motion_coefficients();
        return;
    }
    if (shares_->points.size() != spheres.size()) {
        throw RaptorError("SphereCollisionChecker::use_meshes: prepared for " +
                          std::to_string(shares_->points.size()) + " spheres, the checker has " +
                          std::to_string(spheres.size()));
    }
    motion_coefficients();  // the shares' radii lengthen the levers
    std::vector<CollisionSphere> grown = spheres;
    for (size_t k = 0; k < spheres.size(); k++) {
        grown[k].radius = std::max(spheres[k].radius, shares_->samples->radius[k]);
    }
    mesh_pairs_ = CollisionAvoidance::reachable_pairs(*model, grown, obstacles, 0.0,
                                                      settings.allowed, settings.allowed_spheres);
}

SampleCheck SphereCollisionChecker::check_samples(const std::vector<VecX>& qs,
                                                  const std::atomic<bool>* stop_request) {
    SampleCheck out;
    out.closest.distance = std::numeric_limits<double>::infinity();
    const auto& checked = shares_ ? mesh_pairs_ : obstacle_pairs;
    const int obstacle_count = static_cast<int>(checked.size());
    const int pair_count = obstacle_count + static_cast<int>(self_units_.size());
    if (pair_count == 0) {
        return out;
    }
    // Per pair, a lower bound of its clearance at the current configuration: measured where it
    // is at most check_resolution, otherwise the last measure less how far the pair's points
    // may have moved since (pair_motions' levers, step by step).
    std::vector<double> lower(pair_count, -std::numeric_limits<double>::infinity());
    int closest_sample = -1, closest_unit = -1;  // where out.closest was measured (a self unit)
    // Narrow phases stop at this: beyond it, an exact value only lets a pair skip a little longer.
    const double cutoff = check_resolution + 0.01;
    for (size_t i = 0; i < qs.size(); i++) {
        if (stop_request != nullptr && stop_request->load(std::memory_order_relaxed)) {
            out.stopped = true;
            return out;
        }
        if (i > 0) {
            pair_motions(qs[i - 1], qs[i], self_motion_);
            // The poses at both samples give tighter steps than the levers (which bound any
            // path between them; the check looks at the samples alone).
            last_poses_ = body_poses_;
            last_centers_ = centers_;
            compute_centers(qs[i]);
            exact_step_motions();
            for (int p = 0; p < obstacle_count; p++) {
                lower[p] -= sphere_motion_[checked[p].first];
            }
            for (size_t u = 0; u < self_units_.size(); u++) {
                double motion = 0.0;
                for (int p : self_units_[u].pairs) {
                    motion = std::max(motion, self_motion_[p]);
                }
                lower[obstacle_count + u] -= motion;
            }
        } else {
            compute_centers(qs[i]);  // throws naming the sizes
            const auto pose = [&](int body) { return body < 0 ? Transform() : body_poses_[body]; };
            for (size_t u = 0; u < self_bodies_.size(); u++) {
                last_relative_[u] =
                    pose(self_bodies_[u].second).inverse() * pose(self_bodies_[u].first);
            }
        }
        bool measured = false;
        SphereContact least;
        least.distance = std::numeric_limits<double>::infinity();
        int least_unit = -1;
        for (int p = 0; p < pair_count; p++) {
            if (lower[p] > check_resolution) {
                continue;
            }
            if (!measured) {
                measured = true;
                out.measured++;
            }
            const SphereContact c =
                p < obstacle_count
                    ? obstacle_pair_contact(checked[p].first, checked[p].second, cutoff)
                    : self_unit_contact(self_units_[p - obstacle_count], cutoff, false);
            lower[p] = c.distance;
            if (c.distance < least.distance) {
                least = c;
                least_unit = p - obstacle_count;
            }
        }
        if (least.distance < 0.0 && least_unit >= 0) {
            name_unit(self_units_[least_unit], least);  // a failing sample's contact
        }
        if (least.distance < out.closest.distance) {
            out.closest = least;
            closest_sample = static_cast<int>(i);
            closest_unit = least_unit;
        }
        if (least.distance < 0.0) {
            out.failing.push_back(static_cast<int>(i));
            out.failing_contacts.push_back(least);
        }
    }
    // A clear closest measure on two links' meshes is named once, at its sample.
    if (closest_unit >= 0 && out.closest.on_mesh && out.closest.distance >= 0.0 &&
        self_units_[closest_unit].on_links) {
        compute_centers(qs[closest_sample]);
        name_unit(self_units_[closest_unit], out.closest);
    }
    return out;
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

SphereContact SphereCollisionChecker::obstacle_pair_contact(int s, int o, double cutoff) {
    if (!shares_) {
        return {s, o, -1, obstacles.signed_distance(o, centers_[s]) - spheres[s].radius, false};
    }
    const MeshShares& shares = *shares_;
    const double h = shares.samples->covering_radius;
    const double broad = obstacles.signed_distance(o, centers_[s]) -
                         std::max(spheres[s].radius, shares.samples->radius[s]);
    if (broad >= 0.0 || shares.points[s].empty()) {
        return {s, o, -1, broad, false};
    }
    const int b = sphere_body_[s];
    // The obstacle seen from the share's body: one transform per point, distance only.
    const ObstacleInFrame seen =
        b < 0 ? ObstacleInFrame(obstacles, o, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero())
              : ObstacleInFrame(obstacles, o, body_poses_[b].R, body_poses_[b].p);
    // The least signed distance of the share's points; a block or run whose bounding sphere is
    // farther than the least so far cannot lower it. Only values below the cutoff matter.
    double d = std::isfinite(cutoff) ? cutoff + h : std::numeric_limits<double>::infinity();
    const auto& runs = shares.runs[s];
    const auto& points = shares.points[s];
    for (const MeshShares::Bound& block : shares.blocks[s]) {
        if (seen.distance(block.center) - block.radius >= d) {
            continue;
        }
        for (int r = block.begin; r < block.end; r++) {
            if (seen.distance(runs[r].center) - runs[r].radius >= d) {
                continue;
            }
            for (int i = runs[r].begin; i < runs[r].end; i++) {
                d = std::min(d, seen.distance(points[i]));
            }
        }
    }
    return {s, o, -1, d - h, true};
}

SphereContact SphereCollisionChecker::self_pair_contact(int a, int b, double cutoff) {
    if (shares_ && mesh_self_pairs_ && shares_->triangles[a].size() > 0 &&
        shares_->triangles[b].size() > 0) {
        // The grown spheres hold the shares: clear by d >= 0, a lower bound of the meshes'.
        const double broad = (centers_[a] - centers_[b]).norm() - shares_->samples->radius[a] -
                             shares_->samples->radius[b];
        if (broad >= 0.0) {
            return {a, -1, b, broad, false};
        }
        return {a, -1, b, mesh_self_clearance(a, b, cutoff), true};
    }
    return {a, -1, b,
            (centers_[a] - centers_[b]).norm() - spheres[a].self_collision_radius() -
                spheres[b].self_collision_radius(),
            false};
}

SphereContact SphereCollisionChecker::self_unit_contact(const SelfUnit& unit, double cutoff,
                                                        bool name) {
    if (!unit.on_links) {
        return self_pair_contact(self_pairs[unit.pairs[0]].first, self_pairs[unit.pairs[0]].second,
                                 cutoff);
    }
    // Every point of a link's mesh lies in one of its grown spheres: the least clearance of
    // the grown sphere pairs bounds the meshes' (clear by d >= 0).
    const std::vector<double>& grown = shares_->samples->radius;
    SphereContact c;
    c.distance = std::numeric_limits<double>::infinity();
    for (int p : unit.pairs) {
        const auto [a, b] = self_pairs[p];
        const double d = (centers_[a] - centers_[b]).norm() - grown[a] - grown[b];
        if (d < c.distance) {
            c = {a, -1, b, d, false};
        }
    }
    if (c.distance >= 0.0) {
        return c;
    }
    const Transform pose_a = unit.body_a < 0 ? Transform() : body_poses_[unit.body_a];
    const Transform pose_b = unit.body_b < 0 ? Transform() : body_poses_[unit.body_b];
    const double d = shares_->body_triangles[unit.body_a + 1].distance(
        shares_->body_triangles[unit.body_b + 1], pose_a.inverse() * pose_b,
        std::max(cutoff, 1e-9));
    c.distance = std::min(d > 0.0 ? d : -kMeshCrossing, cutoff);
    c.on_mesh = true;
    if (name) {
        name_unit(unit, c);
    }
    return c;
}

void SphereCollisionChecker::name_unit(const SelfUnit& unit, SphereContact& contact) {
    if (!unit.on_links || !contact.on_mesh) {
        return;
    }
    const std::vector<double>& grown = shares_->samples->radius;
    double least = std::numeric_limits<double>::infinity();
    for (int p : unit.pairs) {
        const auto [a, b] = self_pairs[p];
        if ((centers_[a] - centers_[b]).norm() - grown[a] - grown[b] >= 0.0) {
            continue;
        }
        const double d = mesh_self_clearance(a, b, least);  // below the least so far only
        if (d < least) {
            least = d;
            contact.sphere = a;
            contact.other = b;
        }
    }
}

SphereContact SphereCollisionChecker::closest(const VecX& q) {
    compute_centers(q);
    SphereContact best;
    best.distance = std::numeric_limits<double>::infinity();
    // The least so far is each narrow phase's cutoff: only values below it matter.
    for (const auto& [s, o] : shares_ ? mesh_pairs_ : obstacle_pairs) {
        const SphereContact c = obstacle_pair_contact(s, o, best.distance);
        if (c.distance < best.distance) {
            best = c;
        }
    }
    for (const SelfUnit& unit : self_units_) {
        const SphereContact c = self_unit_contact(unit, best.distance, true);
        if (c.distance < best.distance) {
            best = c;
        }
    }
    return best;
}

double SphereCollisionChecker::mesh_self_clearance(int a, int b, double cutoff) {
    const int body_a = sphere_body_[a], body_b = sphere_body_[b];
    const Transform pose_a = body_a < 0 ? Transform() : body_poses_[body_a];
    const Transform pose_b = body_b < 0 ? Transform() : body_poses_[body_b];
    // Surfaces give no depth: touching or crossing is a contact of kMeshCrossing. The tree
    // looks for a crossing even when the cutoff is not positive (a contact found before).
    const double d = shares_->triangles[a].distance(
        shares_->triangles[b], pose_a.inverse() * pose_b, std::max(cutoff, 1e-9));
    return std::min(d > 0.0 ? d : -kMeshCrossing, cutoff);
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

std::vector<std::vector<int>> SphereCollisionChecker::near_configurations(
    const std::vector<VecX>& configurations, double distance) {
    const size_t pairs = obstacle_pairs.size() + self_pairs.size();
    std::vector<std::vector<int>> near(pairs);
    for (size_t c = 0; c < configurations.size(); c++) {
        compute_centers(configurations[c]);
        for (size_t k = 0; k < obstacle_pairs.size(); k++) {
            const auto [s, o] = obstacle_pairs[k];
            if (obstacles.signed_distance(o, centers_[s]) - spheres[s].radius <= distance) {
                near[k].push_back(static_cast<int>(c));
            }
        }
        for (size_t k = 0; k < self_pairs.size(); k++) {
            const auto [a, b] = self_pairs[k];
            if ((centers_[a] - centers_[b]).norm() - spheres[a].self_collision_radius() -
                    spheres[b].self_collision_radius() <=
                distance) {
                near[obstacle_pairs.size() + k].push_back(static_cast<int>(c));
            }
        }
    }
    return near;
}

AllowedCollisions SphereCollisionChecker::far_pairs(const std::vector<VecX>& configurations,
                                                    double distance) {
    const std::vector<std::vector<int>> near = near_configurations(configurations, distance);
    AllowedCollisions far;
    for (size_t k = 0; k < obstacle_pairs.size(); k++) {
        if (near[k].empty()) {
            far.allow(spheres[obstacle_pairs[k].first].name,
                      obstacles.name(obstacle_pairs[k].second));
        }
    }
    for (size_t k = 0; k < self_pairs.size(); k++) {
        if (near[obstacle_pairs.size() + k].empty()) {
            far.allow(spheres[self_pairs[k].first].name, spheres[self_pairs[k].second].name);
        }
    }
    return far;
}

}  // namespace RAPTOR
