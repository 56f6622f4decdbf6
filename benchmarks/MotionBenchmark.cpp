// Runs a MoveIt-format benchmark (MotionBenchMaker's problem sets and any set in that layout)
// through RAPTOR's MotionPlanner, for any arm given its URDF and SRDF.
//
//   raptor_motion_benchmark --robot URDF --srdf SRDF [--dynamics URDF] [--meshes URDF]
//       --problems DIR --output DIR [--threads N] [--time-limit S] [--seed-time-limit S]
//       [--lock JOINT=VALUE]... [--max-problems N] [--families A,B]
//       [--acceleration-limits a1,...,an] [--hull-duration] [--sphere-self-pairs]
//       [--duration-cost-weight W] [--duration-proximity-weight W]
//       [--duration-max-iterations N] [--duration-rounds N]
//       [--optimize-sampled-paths-first] [--sampled-path-duration-ratio R]
//       [--shortcut-attempts N]
//       [--coarse-check-samples N] [--instances N]
//       [--control-points N] [--activation-distance M] [--activation-window S]
//       [--duration-activation-window S] [--cold-repairs]
//       [--quiet] [--verbose]
//
// DIR holds sceneNNNN.yaml / requestNNNN.yaml pairs or folders of them (one per family). For
// each problem: OUTPUT/<family>/<NNNN>.csv when it succeeds (t, q1..qn, q_d1..q_dn, q_dd1..q_ddn,
// tau1..taun, joints in the request's goal order, 1000 rows); at the end OUTPUT/summary.json,
// OUTPUT/summary.md and, with gnuplot, OUTPUT/<family>_plan_time.png. See benchmarks/README.md.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>

#include "Ma27Adapter.h"
#include "MotionPlanner.h"

using namespace RAPTOR;
namespace fs = std::filesystem;

namespace {

struct Problem {
    std::string family, id;
    fs::path scene, request;
};

struct Entry {
    Problem problem;
    bool success = false;
    std::string failure;
    double plan_time = 0.0, motion_time = 0.0, path_length = 0.0, max_jerk = 0.0;
    double min_clearance = 0.0, torque_ratio = 0.0, velocity_ratio = 0.0, acceleration_ratio = 0.0;
    int seeds = 0;
    std::string seed;
};

std::vector<Problem> find_problems(const fs::path& dir, const std::vector<std::string>& families) {
    std::vector<Problem> problems;
    auto scan = [&](const fs::path& folder, const std::string& family) {
        std::vector<fs::path> scenes;
        for (const auto& entry : fs::directory_iterator(folder)) {
            const std::string name = entry.path().filename().string();
            if (entry.is_regular_file() && name.rfind("scene", 0) == 0 &&
                entry.path().extension() == ".yaml") {
                scenes.push_back(entry.path());
            }
        }
        std::sort(scenes.begin(), scenes.end());
        for (const fs::path& scene : scenes) {
            const std::string id = scene.stem().string().substr(5);
            const fs::path request = folder / ("request" + id + ".yaml");
            if (fs::exists(request)) {
                problems.push_back({family, id, scene, request});
            }
        }
    };
    if (!fs::is_directory(dir)) {
        throw RaptorError("--problems " + dir.string() + ": not a folder");
    }
    std::vector<fs::path> folders;
    for (const auto& entry : fs::directory_iterator(dir)) {
        if (entry.is_directory()) {
            folders.push_back(entry.path());
        }
    }
    std::sort(folders.begin(), folders.end());
    scan(dir, dir.filename().string());
    for (const fs::path& folder : folders) {
        const std::string family = folder.filename().string();
        if (families.empty() ||
            std::find(families.begin(), families.end(), family) != families.end()) {
            scan(folder, family);
        }
    }
    if (problems.empty()) {
        throw RaptorError("--problems " + dir.string() +
                          ": no sceneNNNN.yaml / requestNNNN.yaml pairs in it or its folders");
    }
    return problems;
}

std::vector<std::string> split(const std::string& text, char by) {
    std::vector<std::string> parts;
    std::stringstream in(text);
    std::string part;
    while (std::getline(in, part, by)) {
        if (!part.empty()) {
            parts.push_back(part);
        }
    }
    return parts;
}

std::string json_string(const std::string& s) {
    std::string out = "\"";
    for (char c : s) {
        if (c == '"' || c == '\\') {
            out += '\\';
            out += c;
        } else if (c == '\n') {
            out += "\\n";
        } else if (static_cast<unsigned char>(c) < 0x20) {
            out += ' ';
        } else {
            out += c;
        }
    }
    return out + "\"";
}

std::string number(double v, int digits = 6) {
    if (!std::isfinite(v)) {
        return "null";
    }
    std::ostringstream out;
    out << std::setprecision(digits) << v;
    return out.str();
}

/// Linear interpolation between order statistics (numpy's default).
double percentile(std::vector<double> v, double p) {
    if (v.empty()) {
        return NAN;
    }
    std::sort(v.begin(), v.end());
    const double x = p / 100.0 * (v.size() - 1);
    const size_t lo = static_cast<size_t>(std::floor(x)), hi = std::min(lo + 1, v.size() - 1);
    return v[lo] + (x - lo) * (v[hi] - v[lo]);
}

double mean(const std::vector<double>& v) {
    if (v.empty()) {
        return NAN;
    }
    double s = 0.0;
    for (double x : v) {
        s += x;
    }
    return s / v.size();
}

struct Stats {
    int problems = 0, solved = 0;
    std::vector<double> plan, motion, length, jerk;
};

Stats stats_of(const std::vector<Entry>& entries, const std::string& family) {
    Stats s;
    for (const Entry& e : entries) {
        if (!family.empty() && e.problem.family != family) {
            continue;
        }
        s.problems++;
        if (e.success) {
            s.solved++;
            s.plan.push_back(e.plan_time);
            s.motion.push_back(e.motion_time);
            s.length.push_back(e.path_length);
            s.jerk.push_back(e.max_jerk);
        }
    }
    return s;
}

void write_summary(const fs::path& output, const std::vector<Entry>& entries,
                   const std::vector<std::string>& families, const std::string& header) {
    std::ofstream json(output / "summary.json");
    json << "{\n  \"setup\": " << json_string(header) << ",\n  \"problems\": [\n";
    for (size_t k = 0; k < entries.size(); k++) {
        const Entry& e = entries[k];
        json << "    {\"family\": " << json_string(e.problem.family)
             << ", \"id\": " << json_string(e.problem.id)
             << ", \"success\": " << (e.success ? "true" : "false")
             << ", \"plan_time_s\": " << number(e.plan_time)
             << ", \"motion_time_s\": " << (e.success ? number(e.motion_time) : "null")
             << ", \"path_length\": " << (e.success ? number(e.path_length) : "null")
             << ", \"max_jerk\": " << (e.success ? number(e.max_jerk) : "null")
             << ", \"min_clearance_m\": " << (e.success ? number(e.min_clearance) : "null")
             << ", \"torque_ratio\": " << (e.success ? number(e.torque_ratio) : "null")
             << ", \"velocity_ratio\": " << (e.success ? number(e.velocity_ratio) : "null")
             << ", \"acceleration_ratio\": " << (e.success ? number(e.acceleration_ratio) : "null")
             << ", \"seeds_tried\": " << e.seeds << ", \"seed\": " << json_string(e.seed)
             << ", \"failure\": " << (e.success ? "null" : json_string(e.failure)) << "}"
             << (k + 1 < entries.size() ? "," : "") << "\n";
    }
    json << "  ]\n}\n";

    std::ofstream md(output / "summary.md");
    md << "# Motion benchmark\n\n"
       << header << "\n\n"
       << "Plan time, motion time, path length and jerk over the solved problems. Plan time: "
          "wall time from reading the problem to the checked trajectory.\n\n"
       << "| family | problems | success % | plan time mean (s) | median | 75th | 98th | motion "
          "time mean (s) | path length mean (rad) | max jerk mean (rad/s^3) |\n"
       << "|---|---|---|---|---|---|---|---|---|---|\n";
    std::vector<std::string> rows = families;
    rows.push_back("");
    for (const std::string& family : rows) {
        const Stats s = stats_of(entries, family);
        md << "| " << (family.empty() ? "**all**" : family) << " | " << s.problems << " | "
           << std::fixed << std::setprecision(1) << 100.0 * s.solved / std::max(1, s.problems)
           << " | " << std::setprecision(3) << mean(s.plan) << " | " << percentile(s.plan, 50)
           << " | " << percentile(s.plan, 75) << " | " << percentile(s.plan, 98) << " | "
           << mean(s.motion) << " | " << mean(s.length) << " | " << std::setprecision(1)
           << mean(s.jerk) << " |\n";
    }
    md << "\n## Failures\n\n";
    int failures = 0;
    for (const Entry& e : entries) {
        if (!e.success) {
            md << "- " << e.problem.family << "/" << e.problem.id << ": " << e.failure << "\n";
            failures++;
        }
    }
    if (failures == 0) {
        md << "None.\n";
    }
}

void plot_family(const fs::path& output, const std::vector<Entry>& entries,
                 const std::string& family) {
    if (std::system("command -v gnuplot > /dev/null 2>&1") != 0) {
        return;
    }
    const fs::path data = output / (family + "_plan_time.dat");
    const fs::path script = output / (family + "_plan_time.gp");
    std::ofstream out(data);
    std::vector<double> times;
    for (const Entry& e : entries) {
        if (e.problem.family == family && e.success) {
            times.push_back(1000.0 * e.plan_time);
        }
    }
    std::sort(times.begin(), times.end());
    for (size_t k = 0; k < times.size(); k++) {
        out << times[k] << " "
            << 100.0 * (k + 1) / std::max<size_t>(1, stats_of(entries, family).problems) << "\n";
    }
    out.close();
    std::ofstream gp(script);
    gp << "set terminal pngcairo size 800,500\nset output '"
       << (output / (family + "_plan_time.png")).string() << "'\nset title '" << family
       << ": plan time of the solved problems'\n"
       << "set xlabel 'plan time (ms)'\nset ylabel 'problems solved within it (%)'\n"
       << "set logscale x\nset yrange [0:100]\nset grid\n"
       << "plot '" << data.string() << "' using 1:2 with steps lw 2 title 'solved (%)'\n";
    gp.close();
    if (!times.empty()) {
        const std::string command = "gnuplot '" + script.string() + "' > /dev/null 2>&1";
        if (std::system(command.c_str()) != 0) {
            std::cerr << "warning: gnuplot failed on " << script << "\n";
        }
    }
}

}  // namespace

int main(int argc, char** argv) {
    std::string robot, srdf_path, dynamics_path, meshes_path, problems_dir, output_dir;
    std::vector<std::string> families;
    std::map<std::string, double> locks;
    std::string acceleration_text;
    int max_problems = 0;
    bool quiet = false;
    MotionPlannerSettings settings;
    settings.threads = 1;
    for (int k = 1; k < argc; k++) {
        const std::string arg = argv[k];
        const bool has_value = k + 1 < argc;
        if (arg == "--robot" && has_value) {
            robot = argv[++k];
        } else if (arg == "--srdf" && has_value) {
            srdf_path = argv[++k];
        } else if (arg == "--meshes" && has_value) {
            meshes_path = argv[++k];
        } else if (arg == "--dynamics" && has_value) {
            dynamics_path = argv[++k];
        } else if (arg == "--problems" && has_value) {
            problems_dir = argv[++k];
        } else if (arg == "--output" && has_value) {
            output_dir = argv[++k];
        } else if (arg == "--threads" && has_value) {
            settings.threads = std::atoi(argv[++k]);
        } else if (arg == "--time-limit" && has_value) {
            settings.time_limit = std::atof(argv[++k]);
        } else if (arg == "--seed-time-limit" && has_value) {
            settings.seed_time_limit = std::atof(argv[++k]);
        } else if (arg == "--max-problems" && has_value) {
            max_problems = std::atoi(argv[++k]);
        } else if (arg == "--families" && has_value) {
            families = split(argv[++k], ',');
        } else if (arg == "--acceleration-limits" && has_value) {
            acceleration_text = argv[++k];
        } else if (arg == "--lock" && has_value) {
            const std::string lock = argv[++k];
            const size_t eq = lock.find('=');
            if (eq == std::string::npos) {
                std::cerr << "--lock " << lock << ": expected JOINT=VALUE\n";
                return 2;
            }
            locks[lock.substr(0, eq)] = std::atof(lock.substr(eq + 1).c_str());
        } else if (arg == "--quiet") {
            quiet = true;
        } else if (arg == "--mesh-self-pairs") {
            settings.mesh_self_pairs = true;  // the default since self pairs on meshes are cheap
        } else if (arg == "--sphere-self-pairs") {
            settings.mesh_self_pairs = false;
        } else if (arg == "--duration-cost-weight" && has_value) {
            settings.duration_cost_weight = std::atof(argv[++k]);
        } else if (arg == "--duration-proximity-weight" && has_value) {
            settings.duration_proximity_weight = std::atof(argv[++k]);
        } else if (arg == "--shortcut-attempts" && has_value) {
            settings.seed_path.shortcut_attempts = std::atoi(argv[++k]);
        } else if (arg == "--sampled-path-duration-ratio" && has_value) {
            settings.sampled_path_duration_ratio = std::atof(argv[++k]);
        } else if (arg == "--time-sampled-paths-first") {
            settings.time_sampled_paths_first = true;  // the default
        } else if (arg == "--optimize-sampled-paths-first") {
            settings.time_sampled_paths_first = false;
        } else if (arg == "--duration-max-iterations" && has_value) {
            settings.duration_max_iterations = std::atoi(argv[++k]);
        } else if (arg == "--duration-rounds" && has_value) {
            settings.duration_rounds = std::atoi(argv[++k]);
        } else if (arg == "--coarse-check-samples" && has_value) {
            settings.coarse_check_samples = std::atoi(argv[++k]);
        } else if (arg == "--instances" && has_value) {
            settings.instances = std::atoi(argv[++k]);
        } else if (arg == "--control-points" && has_value) {
            settings.control_points = std::atoi(argv[++k]);
        } else if (arg == "--activation-distance" && has_value) {
            settings.activation_distance = std::atof(argv[++k]);
        } else if (arg == "--activation-window" && has_value) {
            settings.activation_window = std::atof(argv[++k]);
        } else if (arg == "--duration-activation-window" && has_value) {
            settings.duration_activation_window = std::atof(argv[++k]);
        } else if (arg == "--cold-repairs") {
            settings.warm_start_repairs = false;
        } else if (arg == "--hull-duration") {
            settings.minimize_duration = false;
        } else if (arg == "--verbose") {
            settings.verbose = true;
        } else {
            robot.clear();
            break;
        }
    }
    if (robot.empty() || srdf_path.empty() || problems_dir.empty() || output_dir.empty()) {
        std::cerr
            << "usage: " << argv[0]
            << " --robot URDF --srdf SRDF [--dynamics URDF] [--meshes URDF] --problems DIR "
               "--output DIR "
               "[--threads N] [--time-limit S] [--seed-time-limit S] [--lock JOINT=VALUE]... "
               "[--max-problems N] "
               "[--families A,B] [--acceleration-limits a1,...,an] [--hull-duration] "
               "[--sphere-self-pairs] [--duration-cost-weight W] [--duration-proximity-weight W] "
               "[--duration-max-iterations N] [--duration-rounds N] "
               "[--optimize-sampled-paths-first] [--sampled-path-duration-ratio R] "
               "[--shortcut-attempts N] "
               "[--coarse-check-samples N] "
               "[--instances N] [--control-points N] [--activation-distance M] "
               "[--activation-window S] [--duration-activation-window S] "
               "[--cold-repairs] [--quiet] [--verbose]\n";
        return 2;
    }
    try {
        MotionPlannerFiles files;
        files.robot = robot;
        files.srdf = srdf_path;
        files.dynamics = dynamics_path;
        files.meshes = meshes_path;
        files.locks = locks;
        if (!acceleration_text.empty()) {
            const std::vector<std::string> parts = split(acceleration_text, ',');
            files.acceleration_limits = VecX(parts.size());
            for (size_t j = 0; j < parts.size(); j++) {
                files.acceleration_limits(j) = std::atof(parts[j].c_str());
            }
        }
        const MotionPlannerSetup setup = make_motion_planner(files, settings);
        for (const std::string& note : setup.notes) {
            std::cerr << "note: " << note << "\n";
        }
        const MotionPlanner& planner = *setup.planner;
        std::vector<Problem> problems = find_problems(problems_dir, families);
        std::vector<std::string> family_names;
        for (const Problem& p : problems) {
            if (std::find(family_names.begin(), family_names.end(), p.family) ==
                family_names.end()) {
                family_names.push_back(p.family);
            }
        }
        if (max_problems > 0) {
            // The first max_problems of each family.
            std::vector<Problem> kept;
            std::map<std::string, int> count;
            for (const Problem& p : problems) {
                if (count[p.family]++ < max_problems) {
                    kept.push_back(p);
                }
            }
            problems = kept;
        }
        std::ostringstream header;
        header << setup.description << "; " << settings.threads << " thread(s), time limit "
               << settings.time_limit << " s per problem";
        if (std::isfinite(settings.seed_time_limit)) {
            header << ", " << settings.seed_time_limit << " s per seed";
        }
        header << "; B-spline degree " << settings.degree << ", " << settings.control_points
               << " control points"
               << (settings.minimize_duration ? ", minimum time" : ", no minimum-time stage")
               << ".";
        std::cout << header.str() << "\n" << problems.size() << " problems\n";
        fs::create_directories(output_dir);
        std::vector<Entry> entries;
        int index = 0;
        for (const Problem& problem : problems) {
            index++;
            Entry entry;
            entry.problem = problem;
            const auto start = std::chrono::steady_clock::now();
            try {
                const PlanningScene scene = read_planning_scene(problem.scene.string());
                const MotionPlanRequest request =
                    read_motion_plan_request(problem.request.string());
                const MotionPlan plan = planner.plan(scene, request);
                entry.success = plan.success;
                entry.failure = plan.failure;
                entry.seeds = plan.seeds_tried;
                entry.seed = plan.seed;
                if (plan.success) {
                    entry.motion_time = plan.duration;
                    entry.path_length = plan.path_length;
                    entry.max_jerk = plan.max_jerk;
                    entry.min_clearance = plan.min_clearance;
                    entry.torque_ratio = plan.torque_ratio;
                    entry.velocity_ratio = plan.velocity_ratio;
                    entry.acceleration_ratio = plan.acceleration_ratio;
                }
                entry.plan_time =
                    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
                if (plan.success) {
                    const fs::path folder = fs::path(output_dir) / problem.family;
                    fs::create_directories(folder);
                    planner.write_csv(plan, (folder / (problem.id + ".csv")).string(), 1000);
                }
            } catch (const std::exception& e) {
                entry.success = false;
                entry.failure = std::string("error: ") + e.what();
                entry.plan_time =
                    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
            }
            entries.push_back(entry);
            if (settings.verbose) {
                // The problem's factorizations (the counters are process-wide; problems run one
                // after another).
                const KktSolverCounters kkt = kkt_solver_counters();
                std::cerr << "KKT solver: " << kkt.factorizations << " factorizations, "
                          << kkt.solves << " solves, dense blocks of order "
                          << kkt.dense_size_sum / std::max(1L, kkt.factorizations)
                          << " on average, " << kkt.dense_size_max << " at most\n";
                reset_kkt_solver_counters();
            }
            if (!quiet || !entry.success) {
                std::cout << "[" << index << "/" << problems.size() << "] " << problem.family << "/"
                          << problem.id << ": ";
                if (entry.success) {
                    std::cout << std::fixed << std::setprecision(3) << "solved in "
                              << entry.plan_time << " s, motion " << entry.motion_time
                              << " s, seed " << entry.seed << " (" << entry.seeds << " tried)";
                } else {
                    std::cout << "FAILED after " << std::fixed << std::setprecision(3)
                              << entry.plan_time << " s: " << entry.failure;
                }
                std::cout << std::defaultfloat << "\n" << std::flush;
            }
        }
        write_summary(output_dir, entries, family_names, header.str());
        for (const std::string& family : family_names) {
            plot_family(output_dir, entries, family);
        }
        const Stats all = stats_of(entries, "");
        std::cout << std::fixed << std::setprecision(1) << "solved " << all.solved << " of "
                  << all.problems << " (" << 100.0 * all.solved / std::max(1, all.problems)
                  << " %); plan time median " << std::setprecision(3) << percentile(all.plan, 50)
                  << " s, 98th percentile " << percentile(all.plan, 98) << " s; motion time mean "
                  << mean(all.motion) << " s; " << (fs::path(output_dir) / "summary.md").string()
                  << "\n";
        return 0;
    } catch (const std::exception& e) {
        std::cerr << "error: " << e.what() << "\n";
        return 1;
    }
}
