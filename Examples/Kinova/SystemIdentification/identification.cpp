// Kinova Gen3 identification from data: base parameters with friction, armature and offsets by
// weighted least squares; the payload (physically consistent, log-Cholesky, Ipopt) with every
// joint's friction, armature and offset, from accelerations and from momentum; torque prediction
// on held-out data; the identified URDF written and loaded back.
//
//   kinova_identification [--data CSV [--truth simulated [--payload-mass M]]] [--cutoff 4]
//                         [--window 20] [--output DIR] [--derivative-test]
//   kinova_identification --simulate CSV [--excitation FILE] [--noise SCALE] [--payload-mass M]
//   kinova_identification --noise-study [--excitation FILE]
//
// The default data set (data/gen3_payload.csv) was simulated by --simulate: the Gen3 carrying a
// 1.2 kg payload along the exciting trajectory data/excitation.txt (kinova_exciting_trajectory),
// 10 s at 100 Hz, with the logger noise of KinovaIdentification.h. On it the known answer is
// printed next to the estimates and graded (the exit code). With --data (a user's log) only the
// estimates, their standard errors and the held-out prediction errors are reported: the truth
// of the simulation is not the user's robot; --truth simulated grades a file --simulate wrote.
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <optional>

#include "KinovaIdentification.h"
#include "RAPTOR.h"

using namespace RAPTOR;

namespace {

const std::string kDataDir = RAPTOR_SYSTEM_IDENTIFICATION_DATA_DIR;
constexpr double kSampleRate = 100.0;

JointSamples simulate(const std::string& excitation_path, double noise_scale, unsigned seed,
                      double payload_mass = 1.2) {
    double T = 0.0;
    int harmonics = 0;
    const VecX z = Kinova::read_excitation(excitation_path, T, harmonics);
    const Kinova::SimulatedGen3 truth(std::string(RAPTOR_ROBOTS_DIR) + "/kinova-gen3/gen3.urdf",
                                      payload_mass);
    FixedFrequencyFourierCurves traj(T, 2, 7, Uniform, harmonics, 2.0 * M_PI / T);
    return simulate_experiment(truth.model, traj, z, T, kSampleRate, truth.offsets,
                               Kinova::logger_noise(noise_scale, seed));
}

struct Identified {
    PayloadEstimate payload;
    double mass_error = 0.0, com_error = 0.0;  // relative, metres; against a known truth only
};

Identified identify(std::shared_ptr<const Model> model, const ObservationRows& rows,
                    const Kinova::SimulatedGen3* truth) {
    Identified out;
    out.payload = identify_payload(model, model->nb() - 1, rows);
    if (truth != nullptr) {
        const RigidBodyInertia t = truth->payload_in_last_body(*model);
        out.mass_error = std::abs(out.payload.inertia.mass - t.mass) / t.mass;
        out.com_error = (out.payload.inertia.com - t.com).norm();
    }
    return out;
}

/// The estimate with its standard errors; with a truth, the truth and the error beside it.
void print_payload(const char* method, const Identified& id, const Kinova::SimulatedGen3* truth,
                   const Model& model) {
    const PayloadEstimate& p = id.payload;
    std::cout << std::fixed << std::setprecision(4) << method << " (" << p.iterations
              << " Ipopt iterations, " << std::setprecision(3) << p.solve_time << " s):\n"
              << std::setprecision(4) << "  mass   " << p.inertia.mass << " kg +- "
              << p.standard_error(0);
    if (truth != nullptr) {
        const RigidBodyInertia t = truth->payload_in_last_body(model);
        std::cout << "   (true " << t.mass << ", error " << std::setprecision(2)
                  << 100 * id.mass_error << "%)\n"
                  << std::setprecision(4) << "  com    " << p.inertia.com.transpose() << " m +- "
                  << p.com_standard_error.transpose() << "\n         (true " << t.com.transpose()
                  << ", error " << std::setprecision(2) << 1000 * id.com_error << " mm)\n"
                  << std::setprecision(5) << "  I_com  diag "
                  << p.inertia.inertia_com.diagonal().transpose() << " kg m^2 (true "
                  << t.inertia_com.diagonal().transpose() << ")\n";
    } else {
        std::cout << "\n  com    " << p.inertia.com.transpose() << " m +- "
                  << p.com_standard_error.transpose() << "\n"
                  << std::setprecision(5) << "  I_com  diag "
                  << p.inertia.inertia_com.diagonal().transpose() << " kg m^2\n";
    }
    std::cout << std::setprecision(3)
              << (truth != nullptr ? "  joint   Coulomb (true)     viscous (true)     "
                                     "armature (true)    offset (true)\n"
                                   : "  joint   Coulomb     viscous     armature     offset\n");
    for (int j = 0; j < 7; j++) {
        const VecX phi = p.joint_parameters.segment(4 * j, 4);
        std::cout << "  " << j + 1 << "      " << std::setw(6) << phi(0);
        if (truth != nullptr) {
            std::cout << " (" << truth->coulomb(j) << ")     " << std::setw(6) << phi(1) << " ("
                      << truth->viscous(j) << ")      " << std::setw(6) << phi(2) << " ("
                      << truth->armature(j) << ")      " << std::setw(6) << phi(3) << " ("
                      << truth->offsets(j) << ")\n";
        } else {
            std::cout << "      " << std::setw(6) << phi(1) << "      " << std::setw(6) << phi(2)
                      << "       " << std::setw(6) << phi(3) << "\n";
        }
    }
}

int noise_study(const std::string& excitation_path) {
    const auto model = std::make_shared<const Model>(
        Model::from_urdf(std::string(RAPTOR_ROBOTS_DIR) + "/kinova-gen3/gen3.urdf"));
    const Kinova::SimulatedGen3 truth;
    Regressor regressor(model);
    std::cout << "| noise x | torque rms (N m) | encoder step (rad) | mass error, accelerations | "
                 "CoM error (mm), accelerations | mass error, momentum | CoM error (mm), "
                 "momentum |\n|---|---|---|---|---|---|---|\n";
    for (double scale : {0.5, 1.0, 2.0, 4.0, 8.0, 16.0}) {
        const JointSamples samples = estimate_derivatives(simulate(excitation_path, scale, 7), 4.0);
        const Identified a = identify(model, dynamics_rows(regressor, samples), &truth);
        const Identified m = identify(model, momentum_rows(regressor, samples, 20), &truth);
        const MeasurementNoise noise = Kinova::logger_noise(scale);
        std::cout << std::setprecision(3) << "| " << scale << " | " << noise.torque_std << " | "
                  << noise.position_resolution << " | " << 100 * a.mass_error << "% | "
                  << 1000 * a.com_error << " | " << 100 * m.mass_error << "% | "
                  << 1000 * m.com_error << " |\n";
    }
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    std::string data = kDataDir + "/gen3_payload.csv", excitation = kDataDir + "/excitation.txt";
    std::string output = ".", simulate_to, truth_name;
    double cutoff = 4.0, noise_scale = 1.0, payload_mass = 1.2;
    int window = 20;
    bool study = false, derivative_test = false, user_data = false;
    for (int k = 1; k < argc; k++) {
        const std::string arg = argv[k];
        if (arg == "--data" && k + 1 < argc) {
            data = argv[++k];
            user_data = true;
        } else if (arg == "--truth" && k + 1 < argc) {
            truth_name = argv[++k];
        } else if (arg == "--payload-mass" && k + 1 < argc) {
            payload_mass = std::atof(argv[++k]);
        } else if (arg == "--simulate" && k + 1 < argc) {
            simulate_to = argv[++k];
        } else if (arg == "--excitation" && k + 1 < argc) {
            excitation = argv[++k];
        } else if (arg == "--noise" && k + 1 < argc) {
            noise_scale = std::atof(argv[++k]);
        } else if (arg == "--cutoff" && k + 1 < argc) {
            cutoff = std::atof(argv[++k]);
        } else if (arg == "--window" && k + 1 < argc) {
            window = std::atoi(argv[++k]);
        } else if (arg == "--output" && k + 1 < argc) {
            output = argv[++k];
        } else if (arg == "--derivative-test") {
            derivative_test = true;
        } else if (arg == "--noise-study") {
            study = true;
        } else {
            std::cerr << "usage: " << argv[0]
                      << " [--data CSV [--truth simulated [--payload-mass M]]] [--cutoff HZ] "
                         "[--window SAMPLES] [--output DIR] |"
                         " --simulate CSV [--excitation FILE] [--noise SCALE] [--payload-mass M] |"
                         " --noise-study [--excitation FILE]\n";
            return 2;
        }
    }
    if (!truth_name.empty() && truth_name != "simulated") {
        std::cerr << "--truth: '" << truth_name
                  << "', expected simulated (the robot of --simulate, KinovaIdentification.h)\n";
        return 2;
    }
    try {
        if (study) {
            return noise_study(excitation);
        }
        if (!simulate_to.empty()) {
            const JointSamples samples = simulate(excitation, noise_scale, 7, payload_mass);
            const MeasurementNoise noise = Kinova::logger_noise(noise_scale);
            std::ostringstream comment;
            comment << "Simulated Kinova Gen3 with a " << payload_mass
                    << " kg payload (Examples/Kinova/"
                       "SystemIdentification/KinovaIdentification.h) along "
                    << std::filesystem::path(excitation).filename().string() << ", " << kSampleRate
                    << " Hz.\nNoise: torque " << noise.torque_std << " N m rms, read in "
                    << noise.torque_resolution << " N m steps; encoders in "
                    << noise.position_resolution << " rad steps.";
            write_joint_samples(simulate_to, samples, comment.str());
            std::cout << "wrote " << simulate_to << ": " << samples.size() << " samples\n";
            return 0;
        }
        const std::string urdf = std::string(RAPTOR_ROBOTS_DIR) + "/kinova-gen3/gen3.urdf";
        const auto model = std::make_shared<const Model>(Model::from_urdf(urdf));
        // Graded against a known answer only where there is one: the shipped simulated data set,
        // or a user's file with --truth simulated (what --simulate wrote).
        std::optional<Kinova::SimulatedGen3> known;
        if (!user_data || !truth_name.empty()) {
            known.emplace(urdf, user_data ? payload_mass : 1.2);
        }
        const Kinova::SimulatedGen3* truth = known ? &*known : nullptr;
        const JointSamples raw = read_joint_samples(data, model->nv());
        const JointSamples samples = estimate_derivatives(raw, cutoff);
        const int training = static_cast<int>(0.7 * samples.size());
        const JointSamples train = samples.segment(0, training);
        const JointSamples held_out = samples.segment(training, samples.size() - training);
        std::cout << data << ": " << raw.size() << " samples, positions filtered at " << cutoff
                  << " Hz (zero phase) and differentiated; " << train.size()
                  << " for identification, " << held_out.size() << " held out\n\n";

        // (a) Base parameters with friction, armature and offsets.
        const BaseParameters base(model, 200, 1, Kinova::BASE_THRESHOLD);
        Regressor regressor(model);
        const ObservationRows rows = dynamics_rows(regressor, train);
        const ObservationRows test_rows = dynamics_rows(regressor, held_out);
        const LinearFit fit = fit_base_parameters(base, rows);
        const PredictionError base_error = prediction_error(base, test_rows, fit.estimate);
        std::cout << std::setprecision(3) << "(a) " << base.num_base()
                  << " base parameters by weighted least squares: held-out torque error "
                  << 100 * base_error.total_relative << "% (per joint rms "
                  << base_error.rms.transpose() << " N m)";
        VecX true_base;
        if (truth != nullptr) {
            true_base = base.base_parameters(model_parameters(*truth->model, truth->offsets));
            double worst_z = 0.0;
            for (int k = 0; k < base.num_base(); k++) {
                worst_z = std::max(
                    worst_z, std::abs(fit.estimate(k) - true_base(k)) / fit.standard_error(k));
            }
            std::cout << "; largest |estimate - truth| = " << worst_z << " standard errors";
        }
        std::cout << "\n";
        for (int k = 0; k < base.num_base(); k++) {
            const std::string d = base.describe(k);
            if (d.find("bracelet_link.m") == 0 || d.find("joint_2.coulomb") == 0 ||
                d.find("joint_2.viscous") == 0) {
                std::cout << "    " << std::setw(60) << std::left << d << std::right << " "
                          << fit.estimate(k) << " +- " << fit.standard_error(k);
                if (truth != nullptr) {
                    std::cout << " (true " << true_base(k) << ")";
                }
                std::cout << "\n";
            }
        }
        std::cout << "\n";

        if (derivative_test) {
            // Ipopt's second-order derivative checker on the payload problem (both row kinds).
            PayloadSettings settings;
            settings.solver.quiet = false;
            settings.solver.derivative_test = true;
            // Ipopt's checker differences forward: each problem gets the step that fits its
            // curvature (the integrated rows make the momentum problem's armature terms stiff).
            settings.solver.derivative_test_perturbation = 1e-7;
            identify_payload(model, model->nb() - 1, rows, settings);
            settings.solver.derivative_test_perturbation = 1e-8;
            identify_payload(model, model->nb() - 1, momentum_rows(regressor, train, window),
                             settings);
            return 0;
        }
        // (b) and (c): the payload, physically consistent.
        const Identified by_acceleration = identify(model, rows, truth);
        print_payload("(b) payload from accelerations", by_acceleration, truth, *model);
        const Identified by_momentum =
            identify(model, momentum_rows(regressor, train, window), truth);
        print_payload("(c) payload from momentum (no accelerations)", by_momentum, truth, *model);

        // The result written back and loaded again; its torques against the held-out data.
        IdentifiedChanges changes;
        changes.payload_parent = model->body_names().back();
        changes.payload = by_acceleration.payload.inertia;
        VecX armature(7), offsets(7);
        for (int j = 0; j < 7; j++) {
            const VecX phi = by_acceleration.payload.joint_parameters.segment(4 * j, 4);
            changes.friction[model->joint_names()[j]] = std::max(phi(0), 0.0);
            changes.damping[model->joint_names()[j]] = std::max(phi(1), 0.0);
            armature(j) = std::max(phi(2), 0.0);
            offsets(j) = phi(3);
        }
        std::filesystem::create_directories(output);
        const std::string out_path = output + "/gen3_identified.urdf";
        write_identified_urdf(urdf, changes, out_path);
        const auto identified =
            std::make_shared<const Model>(Model::from_urdf(out_path).with_armature(armature));
        Rnea rnea(identified), nominal(model);
        double err = 0.0, err_nominal = 0.0, norm = 0.0;
        for (int s = 0; s < held_out.size(); s++) {
            const VecX q = held_out.q.row(s).transpose(), v = held_out.q_d.row(s).transpose(),
                       a = held_out.q_dd.row(s).transpose(), tau = held_out.tau.row(s).transpose();
            rnea.compute(q, v, a);
            nominal.compute(q, v, a);
            err += (rnea.tau + offsets - tau).squaredNorm();
            err_nominal += (nominal.tau - tau).squaredNorm();
            norm += tau.squaredNorm();
        }
        std::cout << "\nwrote " << out_path << " (payload link on " << changes.payload_parent
                  << ", friction and damping); loaded back, with the armature and offsets, it "
                     "predicts the held-out torques to "
                  << std::setprecision(3) << 100 * std::sqrt(err / norm)
                  << "% (the published model without payload or friction: "
                  << 100 * std::sqrt(err_nominal / norm) << "%)\n";
        if (truth == nullptr) {
            // A user's data: nothing to grade against; the estimates and the held-out errors
            // above are the result.
            return 0;
        }
        const bool ok = by_acceleration.mass_error < 0.02 && by_acceleration.com_error < 0.005 &&
                        by_momentum.mass_error < 0.02 && by_momentum.com_error < 0.005;
        std::cout << "graded against the simulation's known answer: " << (ok ? "within" : "OUTSIDE")
                  << " 2% mass and 5 mm centre of mass\n";
        return ok ? 0 : 1;
    } catch (const RaptorError& e) {
        std::cerr << "error: " << e.what() << "\n";
        return 1;
    }
}
