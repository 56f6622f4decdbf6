// What certification for every t costs against what it replaces, in one run (ratios; the
// machines are shared): for each example problem, the solve (Ipopt with the fine-grid repair),
// the 1000-sample fine-grid check of its solution (Optimizer::verify_on_fine_grid) and
// certify(problem, solution), the last two repeated and their medians taken.
//
//   raptor_certification_cost [--repeats R] [--problems a,b] [--clearance-tolerance M]
//                             [--torque-tolerance NM] [--families]
//
// --families prints each family's sub-intervals and verdict under its problem's row.
// Problems: armour, polynomial (the main Kinova example), minimum_torque, panda_task,
// kinova_task (the URDF planner's tasks). See benchmarks/README.md, "Certification".
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <sstream>

#include "Certify.h"
#include "KinovaProblems.h"
#include "PlannerProblems.h"

using namespace RAPTOR;

namespace {

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

template <class F>
double seconds(F&& f) {
    const auto start = std::chrono::steady_clock::now();
    f();
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

int main(int argc, char** argv) {
    int repeats = 5;
    bool families = false;
    CertifySettings certify_settings;
    std::vector<std::string> names = {"armour", "polynomial", "minimum_torque", "panda_task",
                                      "kinova_task"};
    for (int k = 1; k < argc; k++) {
        const std::string a = argv[k];
        if (a == "--repeats" && k + 1 < argc) {
            repeats = std::max(1, std::atoi(argv[++k]));
        } else if (a == "--problems" && k + 1 < argc) {
            names.clear();
            std::stringstream list(argv[++k]);
            for (std::string name; std::getline(list, name, ',');) {
                names.push_back(name);
            }
        } else if (a == "--clearance-tolerance" && k + 1 < argc) {
            certify_settings.clearance_tolerance = std::atof(argv[++k]);
        } else if (a == "--torque-tolerance" && k + 1 < argc) {
            certify_settings.torque_tolerance = std::atof(argv[++k]);
        } else if (a == "--families") {
            families = true;
        } else {
            std::cerr << "usage: raptor_certification_cost [--repeats R] [--problems a,b] "
                         "[--clearance-tolerance M] [--torque-tolerance NM] [--families]\n";
            return 2;
        }
    }
    try {
        auto model = std::make_shared<const Model>(
            Model::from_urdf(std::string(RAPTOR_ROBOTS_DIR) + "/kinova-gen3/gen3.urdf"));
        std::printf("%-15s %9s %12s %12s %9s %9s %8s  %s\n", "problem", "solve ms", "1000-sample",
                    "certify ms", "cert/chk", "cert/sol", "sub-int", "verdict");
        for (const std::string& name : names) {
            double tol = 1e-6;
            Ipopt::SmartPtr<Optimizer> problem = name == "panda_task" || name == "kinova_task"
                                                     ? bench::planner_problem(name)
                                                     : bench::kinova_problem(name, model, tol);
            SolverSettings settings;
            settings.quiet = true;
            settings.tol = tol;
            RepairSettings repair;
            Ipopt::ApplicationReturnStatus status = Ipopt::Internal_Error;
            const double solve = seconds([&] { status = problem->solve(settings, repair); });
            const VecX z = problem->solution;
            std::vector<double> check, cert;
            CertificationReport report;
            for (int r = 0; r < repeats; r++) {
                check.push_back(seconds([&] { problem->verify_on_fine_grid(z, repair); }));
                cert.push_back(seconds([&] { report = certify(*problem, z, certify_settings); }));
            }
            std::string verdict = std::to_string(report.count(Verdict::Certified)) +
                                  " certified, " + std::to_string(report.count(Verdict::Violated)) +
                                  " violated, " + std::to_string(report.count(Verdict::Undecided)) +
                                  " undecided";
            if (status != Ipopt::Solve_Succeeded) {
                verdict += " (Ipopt status " + std::to_string(static_cast<int>(status)) + ")";
            }
            std::printf("%-15s %9.1f %12.2f %12.2f %9.2f %9.3f %8d  %s\n", name.c_str(),
                        1e3 * solve, 1e3 * median(check), 1e3 * median(cert),
                        median(cert) / median(check), median(cert) / solve, report.subintervals,
                        verdict.c_str());
            if (families) {
                for (const FamilyCertificate& f : report.families) {
                    std::printf("    %8d  %s\n", f.subintervals, f.describe().c_str());
                }
            }
        }
    } catch (const RaptorError& e) {
        std::cerr << "error: " << e.what() << "\n";
        return 1;
    }
    return 0;
}
