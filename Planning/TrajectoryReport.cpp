#include "TrajectoryReport.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <limits>

#include "FrameKinematics.h"
#include "Rnea.h"

namespace RAPTOR {

FineGridReport evaluate_on_fine_grid(std::shared_ptr<const Model> model,
                                     std::shared_ptr<Trajectories> fine, const VecX& z,
                                     const FineGridLimits& limits, const std::string& csv_path) {
    const double inf = std::numeric_limits<double>::infinity();
    FineGridReport report;
    report.samples = fine->N;
    report.position_margin = report.velocity_margin = report.acceleration_margin =
        report.torque_margin = report.min_clearance = inf;
    fine->compute(z, false, false);
    Rnea rnea(model);
    std::vector<std::unique_ptr<FrameKinematics>> centers;
    for (const auto& s : limits.spheres) {
        centers.push_back(std::make_unique<FrameKinematics>(
            model, s.frame, Transform(Eigen::Matrix3d::Identity(), s.center)));
    }
    std::ofstream csv;
    if (!csv_path.empty()) {
        csv.open(csv_path);
        if (!csv) {
            throw RaptorError("cannot write " + csv_path);
        }
        csv << "t";
        for (const char* what : {"q", "q_d", "q_dd", "tau"}) {
            for (int j = 0; j < model->nv(); j++) {
                csv << "," << what << j + 1;
            }
        }
        csv << "\n";
        csv.precision(10);
    }
    const auto at = [&](int i, int j) {
        return model->joint_names()[j] + " at t = " + to_string(fine->tspan(i));
    };
    const Obstacles obstacles(limits.boxes, limits.sphere_obstacles, limits.cylinders);
    for (int i = 0; i < fine->N; i++) {
        const VecX &q = fine->q(i), &v = fine->q_d(i), &a = fine->q_dd(i);
        rnea.compute(q, v, a);
        for (int j = 0; j < model->nv(); j++) {
            if (limits.q_lower.size() > 0) {
                const double margin = std::min(q(j) - limits.q_lower(j), limits.q_upper(j) - q(j));
                if (margin < report.position_margin) {
                    report.position_margin = margin;
                    report.position_where = at(i, j);
                }
            }
            if (limits.velocity.size() > 0 &&
                limits.velocity(j) - std::abs(v(j)) < report.velocity_margin) {
                report.velocity_margin = limits.velocity(j) - std::abs(v(j));
                report.velocity_where = at(i, j);
            }
            if (limits.acceleration.size() > 0 && std::isfinite(limits.acceleration(j)) &&
                limits.acceleration(j) - std::abs(a(j)) < report.acceleration_margin) {
                report.acceleration_margin = limits.acceleration(j) - std::abs(a(j));
                report.acceleration_where = at(i, j);
            }
            if (limits.torque.size() > 0 &&
                limits.torque(j) - std::abs(rnea.tau(j)) < report.torque_margin) {
                report.torque_margin = limits.torque(j) - std::abs(rnea.tau(j));
                report.torque_where = at(i, j);
            }
        }
        for (size_t s = 0; s < centers.size(); s++) {
            centers[s]->compute(q, false);
            const double r = limits.spheres[s].radius;
            const auto check = [&](double distance, const std::string& name) {
                if (distance - r < report.min_clearance) {
                    report.min_clearance = distance - r;
                    report.clearance_where = limits.spheres[s].name + " vs " + name +
                                             " at t = " + to_string(fine->tspan(i));
                }
            };
            for (int o = 0; o < obstacles.size(); o++) {
                check(obstacles.signed_distance(o, centers[s]->position), obstacles.name(o));
            }
        }
        if (csv) {
            csv << fine->tspan(i);
            for (const VecX* x : {&q, &v, &a, static_cast<const VecX*>(&rnea.tau)}) {
                for (int j = 0; j < model->nv(); j++) {
                    csv << "," << (*x)(j);
                }
            }
            csv << "\n";
        }
    }
    return report;
}

void print_fine_grid_report(const FineGridReport& r) {
    std::cout << "Fine-grid check (" << r.samples
              << " uniform samples; margin = distance inside the limit):\n";
    if (std::isfinite(r.position_margin)) {
        std::cout << "  position margin   " << r.position_margin << " rad (" << r.position_where
                  << ")\n";
    }
    if (std::isfinite(r.velocity_margin)) {
        std::cout << "  velocity margin   " << r.velocity_margin << " rad/s (" << r.velocity_where
                  << ")\n";
    }
    if (std::isfinite(r.acceleration_margin)) {
        std::cout << "  acceleration margin " << r.acceleration_margin << " rad/s^2 ("
                  << r.acceleration_where << ")\n";
    }
    if (std::isfinite(r.torque_margin)) {
        std::cout << "  torque margin     " << r.torque_margin << " N m (" << r.torque_where
                  << ")\n";
    }
    if (std::isfinite(r.min_clearance)) {
        std::cout << "  obstacle clearance " << r.min_clearance << " m (" << r.clearance_where
                  << ")\n";
    }
}

std::string plot_with_gnuplot(const std::string& csv_path, const std::string& png_path, int nv,
                              const FineGridLimits& limits) {
    if (std::system("command -v gnuplot > /dev/null 2>&1") != 0) {
        std::cout << "gnuplot is not installed: no plot (the CSV " << csv_path << " is written)\n";
        return "";
    }
    const std::string script_path = png_path + ".gp";
    std::ofstream gp(script_path);
    gp << "set terminal pngcairo size 1500,1000 noenhanced\nset output '" << png_path << "'\n"
       << "set datafile separator ','\nset key outside right font ',8'\nset grid\n"
       << "set multiplot layout 3,1\n";
    const char* titles[3] = {"joint positions (rad)", "joint velocities (rad/s)",
                             "joint torques (N m)"};
    const int first_column[3] = {2, 2 + nv, 2 + 3 * nv};
    for (int panel = 0; panel < 3; panel++) {
        gp << "set title '" << titles[panel] << " and limits (dashed)'\nplot ";
        for (int j = 0; j < nv; j++) {
            gp << "'" << csv_path << "' using 1:" << first_column[panel] + j << " with lines lc "
               << j + 1 << " title 'joint " << j + 1 << "', ";
        }
        for (int j = 0; j < nv; j++) {
            double bound = std::numeric_limits<double>::infinity();
            if (panel == 0 && limits.q_upper.size() > 0) {
                bound = limits.q_upper(j);
            } else if (panel == 1 && limits.velocity.size() > 0) {
                bound = limits.velocity(j);
            } else if (panel == 2 && limits.torque.size() > 0) {
                bound = limits.torque(j);
            }
            if (std::isfinite(bound)) {
                gp << bound << " with lines dt 2 lc " << j + 1 << " notitle, " << -bound
                   << " with lines dt 2 lc " << j + 1 << " notitle, ";
            }
        }
        gp << "1/0 notitle\n";
    }
    gp << "unset multiplot\n";
    gp.close();
    if (std::system(("gnuplot '" + script_path + "'").c_str()) != 0) {
        std::cout << "gnuplot failed on " << script_path << "\n";
        return "";
    }
    return png_path;
}

}  // namespace RAPTOR
