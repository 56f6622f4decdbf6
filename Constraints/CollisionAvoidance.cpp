#include "CollisionAvoidance.h"

#include <algorithm>
#include <limits>
#include <set>

namespace RAPTOR {

namespace {

int body_of(const Model& model, const CollisionSphere& sphere) {
    return model.frames()[model.frame_id(sphere.frame)].body;
}

bool adjacent(const Model& model, int a, int b) {
    return a == b || (a >= 0 && model.parents()[a] == b) || (b >= 0 && model.parents()[b] == a);
}

/// Farthest a sphere centre can get from the base frame's origin, over all configurations: the
/// lengths of the rigid offsets along its chain add up (rotations keep lengths). Infinite when a
/// prismatic joint is on the chain.
double reach(const Model& model, const CollisionSphere& sphere) {
    const Frame& frame = model.frames()[model.frame_id(sphere.frame)];
    double length = sphere.center.norm() + frame.placement.p.norm();
    for (int k = frame.body; k >= 0; k = model.parents()[k]) {
        if (model.joint_types()[k] == JointType::Prismatic) {
            return std::numeric_limits<double>::infinity();
        }
        length += model.joint_placements()[k].p.norm();
    }
    return length;
}

}  // namespace

std::vector<std::pair<int, int>> CollisionAvoidance::reachable_pairs(
    const Model& model, const std::vector<CollisionSphere>& spheres,
    const std::vector<BoxObstacle>& boxes, const std::vector<SphereObstacle>& obstacles,
    double margin) {
    return reachable_pairs(model, spheres, Obstacles{boxes, obstacles, {}}, margin);
}

std::vector<std::pair<int, int>> CollisionAvoidance::reachable_pairs(
    const Model& model, const std::vector<CollisionSphere>& spheres, const Obstacles& obstacles,
    double margin, const AllowedCollisions& allowed, const AllowedCollisions& allowed_spheres) {
    std::vector<std::pair<int, int>> pairs;
    const int no = obstacles.size();
    for (int s = 0; s < static_cast<int>(spheres.size()); s++) {
        const double farthest = reach(model, spheres[s]);
        for (int o = 0; o < no; o++) {
            if (allowed.allowed(spheres[s].frame, obstacles.name(o)) ||
                (!allowed_spheres.empty() &&
                 allowed_spheres.allowed(spheres[s].name, obstacles.name(o)))) {
                continue;
            }
            const double from_origin = obstacles.signed_distance(o, Eigen::Vector3d::Zero());
            // dist(c, o) >= dist(0, o) - |c|: rows that stay above the margin everywhere are left
            // out.
            if (from_origin - farthest - spheres[s].radius > margin + 1e-9) {
                continue;
            }
            pairs.emplace_back(s, o);
        }
    }
    return pairs;
}

std::vector<std::pair<int, int>> CollisionAvoidance::self_pairs(
    const Model& model, const std::vector<CollisionSphere>& spheres,
    const CollisionSettings& settings) {
    std::vector<std::pair<int, int>> pairs;
    for (size_t a = 0; a < spheres.size(); a++) {
        for (size_t b = a + 1; b < spheres.size(); b++) {
            const int body_a = body_of(model, spheres[a]), body_b = body_of(model, spheres[b]);
            if (body_a == body_b ||
                (settings.skip_adjacent_bodies && adjacent(model, body_a, body_b)) ||
                settings.allowed.allowed(spheres[a].frame, spheres[b].frame) ||
                (!settings.allowed_spheres.empty() &&
                 settings.allowed_spheres.allowed(spheres[a].name, spheres[b].name))) {
                continue;
            }
            pairs.emplace_back(static_cast<int>(a), static_cast<int>(b));
        }
    }
    return pairs;
}

namespace {

/// Instance i's fraction of the time span (CollisionSettings::keep_row's s).
double span_fraction(const Trajectories& traj, int i) {
    const double span = traj.tspan(traj.N - 1) - traj.tspan(0);
    return traj.N > 1 && span > 0.0 ? (traj.tspan(i) - traj.tspan(0)) / span : 0.0;
}

int collision_rows(const std::shared_ptr<const Model>& model,
                   const std::shared_ptr<Trajectories>& traj,
                   const std::vector<CollisionSphere>& spheres, const Obstacles& obstacles,
                   const CollisionSettings& settings) {
    const std::string who = "CollisionAvoidance";
    if (!model || !traj) {
        throw RaptorError(who + ": model or trajectory is null");
    }
    if (spheres.empty()) {
        throw RaptorError(who + ": no robot spheres");
    }
    if (!std::isfinite(settings.safety_margin)) {
        throw RaptorError(who + ": safety margin is " + to_string(settings.safety_margin));
    }
    for (size_t s = 0; s < spheres.size(); s++) {
        model->frame_id(spheres[s].frame);  // throws for an unknown frame
        if (!(spheres[s].radius >= 0.0) || !spheres[s].center.allFinite()) {
            throw RaptorError(who + ": sphere " + std::to_string(s) + " (" + spheres[s].name +
                              ") needs a finite centre and a radius >= 0");
        }
    }
    obstacles.validate(who);
    const auto reachable =
        CollisionAvoidance::reachable_pairs(*model, spheres, obstacles, settings.safety_margin,
                                            settings.allowed, settings.allowed_spheres);
    const auto pairs = settings.self_collision
                           ? CollisionAvoidance::self_pairs(*model, spheres, settings)
                           : std::vector<std::pair<int, int>>();
    if (!settings.keep_row) {
        return static_cast<int>(reachable.size() + pairs.size()) * traj->N;
    }
    int rows = 0;
    for (int i = 0; i < traj->N; i++) {
        const double s = span_fraction(*traj, i);
        for (const auto& [a, o] : reachable) {
            rows += settings.keep_row(s, a, o, -1);
        }
        for (const auto& [a, b] : pairs) {
            rows += settings.keep_row(s, a, -1, b);
        }
    }
    return rows;
}

CollisionSettings settings_of(double safety_margin, bool self_collision) {
    CollisionSettings settings;
    settings.safety_margin = safety_margin;
    settings.self_collision = self_collision;
    return settings;
}

}  // namespace

CollisionAvoidance::CollisionAvoidance(std::shared_ptr<const Model> model_in,
                                       std::shared_ptr<Trajectories> traj_in,
                                       std::vector<CollisionSphere> spheres_in,
                                       std::vector<BoxObstacle> boxes_in,
                                       std::vector<SphereObstacle> sphere_obstacles_in,
                                       double safety_margin_in, bool self_collision_in)
    : CollisionAvoidance(std::move(model_in), std::move(traj_in), std::move(spheres_in),
                         Obstacles{std::move(boxes_in), std::move(sphere_obstacles_in), {}},
                         settings_of(safety_margin_in, self_collision_in)) {}

CollisionAvoidance::CollisionAvoidance(std::shared_ptr<const Model> model_in,
                                       std::shared_ptr<Trajectories> traj_in,
                                       std::vector<CollisionSphere> spheres_in,
                                       Obstacles obstacles_in, CollisionSettings settings_in)
    : Constraints("CollisionAvoidance",
                  collision_rows(model_in, traj_in, spheres_in, obstacles_in, settings_in),
                  traj_in->varLength),
      model(std::move(model_in)),
      traj(std::move(traj_in)),
      spheres(std::move(spheres_in)),
      obstacles(std::move(obstacles_in)),
      settings(std::move(settings_in)),
      safety_margin(settings.safety_margin),
      self_collision(settings.self_collision) {
    for (size_t s = 0; s < spheres.size(); s++) {
        if (spheres[s].name.empty()) {
            spheres[s].name = spheres[s].frame + "#" + std::to_string(s);
        }
        // Without z-Jacobians: rows are chained one by one (evaluate).
        centers.push_back(std::make_shared<ForwardKinematics>(
            model, traj, spheres[s].frame,
            Transform(Eigen::Matrix3d::Identity(), spheres[s].center), true, false));
    }
    // A row at instance i depends on its spheres' chain joints' entries at that instance.
    std::vector<std::vector<int>> joint_columns(traj->Nact), columns(spheres.size());
    auto instance_columns = [&](int i) {
        for (int j = 0; j < traj->Nact; j++) {
            joint_columns[j] = traj->instance_dependencies(i, j);
        }
        for (size_t s = 0; s < spheres.size(); s++) {
            columns[s].clear();
            for (int joint : centers[s]->frame.dofs) {
                columns[s].insert(columns[s].end(), joint_columns[joint].begin(),
                                  joint_columns[joint].end());
            }
        }
    };
    const auto reachable = reachable_pairs(*model, spheres, obstacles, safety_margin,
                                           settings.allowed, settings.allowed_spheres);
    const auto pairs =
        self_collision ? self_pairs(*model, spheres, settings) : std::vector<std::pair<int, int>>();
    const auto& keep = settings.keep_row;
    instance_union_.resize(traj->N);
    for (int i = 0; i < traj->N; i++) {
        instance_columns(i);
        std::vector<int>& all = instance_union_[i];
        for (const std::vector<int>& joint : joint_columns) {
            all.insert(all.end(), joint.begin(), joint.end());
        }
        std::sort(all.begin(), all.end());
        all.erase(std::unique(all.begin(), all.end()), all.end());
        const double s_i = span_fraction(*traj, i);
        for (const auto& [s, o] : reachable) {
            if (keep && !keep(s_i, s, o, -1)) {
                continue;
            }
            declare_row(static_cast<int>(rows.size()), columns[s]);
            rows.push_back(Row{i, s, o, -1});
        }
        for (const auto& [a, b] : pairs) {
            if (keep && !keep(s_i, a, -1, b)) {
                continue;
            }
            declare_row(static_cast<int>(rows.size()), columns[a]);
            declare_row(static_cast<int>(rows.size()), columns[b]);
            rows.push_back(Row{i, a, -1, b});
        }
    }
    finish_pattern();
    sphere_has_rows_.assign(spheres.size(), false);
    // Each centre only at the instances of its rows (rows come in instance order).
    std::vector<std::vector<int>> row_instances(spheres.size());
    for (const Row& row : rows) {
        for (int s : {row.a, row.b}) {
            if (s < 0) {
                continue;
            }
            sphere_has_rows_[s] = true;
            if (row_instances[s].empty() || row_instances[s].back() != row.instance) {
                row_instances[s].push_back(row.instance);
            }
        }
    }
    for (size_t s = 0; s < spheres.size(); s++) {
        if (static_cast<int>(row_instances[s].size()) < traj->N) {
            centers[s]->set_instances(std::move(row_instances[s]));
        }
    }
    gq_ = VecX::Zero(model->nv());
    D_ = MatX::Zero(3, varLength);
    WD_ = MatX::Zero(3, varLength);
    // Rows are ordered by instance: the first row of each, and one past the last.
    instance_rows_.assign(traj->N + 1, m);
    for (int k = m - 1; k >= 0; k--) {
        instance_rows_[rows[k].instance] = k;
    }
    for (int i = traj->N - 1; i >= 0; i--) {
        instance_rows_[i] = std::min(instance_rows_[i], instance_rows_[i + 1]);
    }
    instance_active_.assign(traj->N, false);
    for (size_t s = 0; s < spheres.size(); s++) {
        if (sphere_has_rows_[s]) {
            spheres_with_rows_.push_back(static_cast<int>(s));
        }
    }
    set_num_threads(1);
}

CollisionAvoidance::Workspace::Workspace(int nv, const Trajectories& traj)
    : D_q(MatX::Zero(3, nv)),
      WJ(MatX::Zero(3, nv)),
      Hq(MatX::Zero(nv, nv)),
      gq(VecX::Zero(nv)),
      scratch(traj.hessian_chain_rule_scratch()) {}

void CollisionAvoidance::compute_centers(const VecX& z, bool compute_derivatives,
                                         bool compute_hessian) {
    // The trajectory first, on this thread: the centres then only read its cached results.
    traj->compute(z, compute_derivatives || compute_hessian,
                  compute_hessian && !traj->position_hessian_is_zero());
    pool_->run(static_cast<int>(spheres_with_rows_.size()), [&](int index, int) {
        centers[spheres_with_rows_[index]]->compute(z, compute_derivatives, compute_hessian);
    });
}

double CollisionAvoidance::row_distance(const Row& row, Eigen::Vector3d& gradient,
                                        Eigen::Matrix3d& hessian) const {
    const Eigen::Vector3d& c = centers[row.a]->position(row.instance);
    if (row.obstacle < 0) {
        const SphereObstacle other{centers[row.b]->position(row.instance),
                                   spheres[row.b].self_collision_radius(), ""};
        return signed_distance(c, other, &gradient, &hessian) -
               spheres[row.a].self_collision_radius();
    }
    return obstacles.signed_distance(row.obstacle, c, &gradient, &hessian) - spheres[row.a].radius;
}

void CollisionAvoidance::evaluate(const VecX& z, bool compute_derivatives, bool compute_hessian) {
    compute_centers(z, compute_derivatives, compute_hessian);
    Eigen::Vector3d n;
    Eigen::Matrix3d Hd;
    for (int k = 0; k < m; k++) {
        const Row& row = rows[k];
        const int i = row.instance;
        g(k) = row_distance(row, n, Hd);
        if (!compute_derivatives) {
            continue;
        }
        // In joint space, then one row of the chain rule (pg_pz is zeroed): nv products and
        // the row's pattern entries, instead of a 3 x varLength Jacobian per sphere centre.
        const ForwardKinematics& A = *centers[row.a];
        gq_.noalias() = A.pp_pq(i).transpose() * n;
        if (row.obstacle < 0) {
            gq_.noalias() -= centers[row.b]->pp_pq(i).transpose() * n;
        }
        traj->chain_rule_add_row(i, gq_, pg_pz, k);
        if (!compute_hessian) {
            continue;
        }
        if (row.obstacle < 0) {
            D_ = A.pp_pz(i) - centers[row.b]->pp_pz(i);
        } else {
            D_ = A.pp_pz(i);
        }
        WD_.noalias() = Hd * D_;
        pg_pz_pz(k).noalias() = D_.transpose() * WD_;
        for (int r = 0; r < 3; r++) {
            pg_pz_pz(k) += n(r) * A.pp_pz_pz(r, i);
            if (row.obstacle < 0) {
                pg_pz_pz(k) -= n(r) * centers[row.b]->pp_pz_pz(r, i);
            }
        }
    }
}

void CollisionAvoidance::add_sphere_terms(int sphere, int i, const Eigen::Matrix3d& W,
                                          const Eigen::Vector3d& gamma, Workspace& ws) const {
    // d2/dq2 of sum_k lambda_k d_k(c(q)) = J^T W J + sum_r gamma_r d2c_r/dq2, with W and gamma the
    // lambda-weighted distance Hessians and gradients of the rows on this centre.
    const ForwardKinematics& A = *centers[sphere];
    const MatX& J = A.pp_pq(i);
    ws.WJ.noalias() = W * J;
    ws.Hq.noalias() += J.transpose() * ws.WJ;
    add_weighted_position_hessian(*model, A.frame.chain, A.body_pp_pq(i), A.body_pw_pq(i), gamma,
                                  ws.Hq);
    ws.gq.noalias() += J.transpose() * gamma;
}

void CollisionAvoidance::weighted_instance(int i, const VecX& lambda, Workspace& ws) {
    ws.Hq.setZero();
    ws.gq.setZero();
    bool active = false;
    Eigen::Vector3d n;
    Eigen::Matrix3d Hd;
    int k = instance_rows_[i];
    const int end = instance_rows_[i + 1];
    while (k < end) {
        const Row& first = rows[k];
        if (first.obstacle < 0) {
            // Self collision: the distance depends on c_a - c_b.
            const double w = lambda(k);
            if (w != 0.0) {
                row_distance(first, n, Hd);
                const ForwardKinematics &A = *centers[first.a], &B = *centers[first.b];
                ws.D_q = A.pp_pq(i) - B.pp_pq(i);
                ws.WJ.noalias() = (w * Hd) * ws.D_q;
                ws.Hq.noalias() += ws.D_q.transpose() * ws.WJ;
                add_weighted_position_hessian(*model, A.frame.chain, A.body_pp_pq(i),
                                              A.body_pw_pq(i), w * n, ws.Hq);
                add_weighted_position_hessian(*model, B.frame.chain, B.body_pp_pq(i),
                                              B.body_pw_pq(i), -w * n, ws.Hq);
                ws.gq.noalias() += ws.D_q.transpose() * (w * n);
                active = true;
            }
            k++;
            continue;
        }
        // Rows of one (instance, sphere) against obstacles share the centre: sum first.
        Eigen::Matrix3d W = Eigen::Matrix3d::Zero();
        Eigen::Vector3d gamma = Eigen::Vector3d::Zero();
        bool any = false;
        while (k < end && rows[k].obstacle >= 0 && rows[k].a == first.a) {
            if (lambda(k) != 0.0) {
                row_distance(rows[k], n, Hd);
                W += lambda(k) * Hd;
                gamma += lambda(k) * n;
                any = true;
            }
            k++;
        }
        if (any) {
            add_sphere_terms(first.a, i, W, gamma, ws);
            active = true;
        }
    }
    instance_active_[i] = active;
    if (!active) {
        return;
    }
    // Only the instance's columns are summed into H (weighted_hessian), and the chain rule
    // touches no others: zeroing those is enough.
    MatX& C = contributions_[i];
    for (int b : instance_union_[i]) {
        for (int a : instance_union_[i]) {
            C(a, b) = 0.0;
        }
    }
    traj->add_hessian_chain_rule(i, ws.Hq, C, ws.scratch);
    if (!traj->position_hessian_is_zero()) {  // the centres depend on q only
        for (int j = 0; j < model->nv(); j++) {
            if (ws.gq(j) != 0.0) {
                C += ws.gq(j) * traj->pq_pz_pz(j, i);
            }
        }
    }
}

void CollisionAvoidance::weighted_hessian(const VecX& z, const VecX& lambda, MatX& H) {
    if (lambda.size() != m) {
        check_size(name + "::weighted_hessian", "lambda", lambda.size(), m);
    }
    // Joint space first: per instance, the rows' weighted Hessian in q (nv x nv), then one
    // chain rule through the trajectory. The centres' z-space Hessians are never formed.
    traj->compute(z, true, !traj->position_hessian_is_zero());
    compute_centers(z, true, false);
    const int N = traj->N;
    if (static_cast<int>(contributions_.size()) != N) {
        contributions_.assign(N, MatX::Zero(varLength, varLength));
    }
    pool_->run(N, [&](int i, int worker) { weighted_instance(i, lambda, workspaces_[worker]); });
    // Summed in instance order whatever the number of threads: identical results. Each
    // contribution on its instance's columns only (zero elsewhere: the chain rule's pattern).
    for (int i = 0; i < N; i++) {
        if (!instance_active_[i]) {
            continue;
        }
        const MatX& C = contributions_[i];
        for (int b : instance_union_[i]) {
            for (int a : instance_union_[i]) {
                H(a, b) += C(a, b);
            }
        }
    }
}

std::shared_ptr<Constraints> CollisionAvoidance::on_grid(Regrid& grid) const {
    std::shared_ptr<Trajectories> moved = grid.trajectory(traj);
    if (!moved) {
        return nullptr;
    }
    auto block = std::make_shared<CollisionAvoidance>(model, moved, spheres, obstacles, settings);
    block->set_num_threads(num_threads());
    return block;
}

void CollisionAvoidance::set_num_threads(int threads) {
    pool_ = std::make_unique<ParallelFor>(threads);
    workspaces_.clear();
    for (int t = 0; t < threads; t++) {
        workspaces_.emplace_back(model->nv(), *traj);
    }
}

void CollisionAvoidance::fill_bounds() {
    g_lb.setConstant(safety_margin);
    g_ub.setConstant(std::numeric_limits<double>::infinity());
}

double CollisionAvoidance::row_fraction(int k) const {
    return span_fraction(*traj, rows[k].instance);
}

std::string CollisionAvoidance::row_description(int k) const {
    const Row& row = rows[k];
    std::string what = "sphere " + spheres[row.a].name + " vs ";
    what += row.obstacle < 0 ? "sphere " + spheres[row.b].name + " (self collision)"
                             : obstacles.description(row.obstacle);
    return what + " at time instance " + std::to_string(row.instance) +
           " (t = " + to_string(traj->tspan(row.instance)) + ")";
}

}  // namespace RAPTOR
