#include "JointSamples.h"

#include <boost/test/unit_test.hpp>
#include <cmath>
#include <fstream>

// One suite per file: the files are compiled together into raptor_tests (tests/CMakeLists.txt),
// and ctest runs each suite as the test of that name.
BOOST_AUTO_TEST_SUITE(test_JointSamples)

using namespace RAPTOR;

namespace {

std::string write(const std::string& name, const std::string& text) {
    const std::string path = "/tmp/raptor_test_" + name + ".csv";
    std::ofstream(path) << text;
    return path;
}

void check_error(const std::string& text, int nv, const std::string& expected) {
    const std::string path = write("bad_samples", text);
    BOOST_CHECK_EXCEPTION(read_joint_samples(path, nv), RaptorError, [&](const RaptorError& e) {
        const bool ok = std::string(e.what()).find(expected) != std::string::npos;
        if (!ok) {
            BOOST_TEST_MESSAGE("message: " << e.what());
        }
        return ok;
    });
}

}  // namespace

BOOST_AUTO_TEST_CASE(reads_and_writes_every_layout) {
    JointSamples s;
    s.t = VecX::LinSpaced(5, 0.0, 0.4);
    s.q = MatX::Random(5, 2);
    s.tau = MatX::Random(5, 2);
    for (int layout = 0; layout < 3; layout++) {
        s.has_velocities = layout >= 1;
        s.has_accelerations = layout == 2;
        s.q_d = s.has_velocities ? MatX(MatX::Random(5, 2)) : MatX();
        s.q_dd = s.has_accelerations ? MatX(MatX::Random(5, 2)) : MatX();
        const std::string path = "/tmp/raptor_test_samples.csv";
        write_joint_samples(path, s, "a comment\non two lines");
        const JointSamples back = read_joint_samples(path, 2);
        BOOST_TEST(back.size() == 5);
        BOOST_TEST(back.has_velocities == s.has_velocities);
        BOOST_TEST(back.has_accelerations == s.has_accelerations);
        BOOST_TEST((back.q - s.q).cwiseAbs().maxCoeff() < 1e-9);
        BOOST_TEST((back.tau - s.tau).cwiseAbs().maxCoeff() < 1e-9);
        if (s.has_velocities) {
            BOOST_TEST((back.q_d - s.q_d).cwiseAbs().maxCoeff() < 1e-9);
        }
        if (s.has_accelerations) {
            BOOST_TEST((back.q_dd - s.q_dd).cwiseAbs().maxCoeff() < 1e-9);
        }
    }
}

BOOST_AUTO_TEST_CASE(bad_files_name_the_line_and_column) {
    const std::string header = "t,q1,q2,tau1,tau2\n";
    check_error("t,q1,tau1\n0,1,2\n", 2, "line 1: the header must be 't,q1,q2,tau1,tau2'");
    check_error(header + "0,1,2,3,4\n0.1,1,2,3\n", 2, "line 3: 4 fields, the header has 5");
    check_error(header + "0,1,2,3,4\n0.1,1,abc,3,4\n", 2,
                "line 3, column 3 (q2): not a finite number: 'abc'");
    check_error(header + "0,1,2,3,4\n0.1,1,2,nan,4\n", 2, "line 3, column 4 (tau1)");
    check_error(header + "0,1,2,3,4\n0,1,2,3,4\n", 2,
                "line 3, column 1 (t): time 0 does not increase");
    check_error(header + "0,1,2,3,4\n0.1,1,2,3,\n", 2, "column 5 (tau2): not a finite number: ''");
    check_error("# only a comment\n", 2, "no header line");
    check_error(header + "0,1,2,3,4\n", 2, "1 samples; at least 3 are needed");
    BOOST_CHECK_THROW(read_joint_samples("/nonexistent/samples.csv", 2), RaptorError);
}

BOOST_AUTO_TEST_CASE(zero_phase_filter_keeps_slow_signals_and_removes_fast_ones) {
    const double rate = 200.0;
    const int S = 2001;
    MatX x(S, 2);
    for (int s = 0; s < S; s++) {
        const double t = s / rate;
        x(s, 0) = std::sin(2 * M_PI * 0.5 * t);   // 0.5 Hz, an eighth of the cutoff
        x(s, 1) = std::sin(2 * M_PI * 40.0 * t);  // 40 Hz, ten times the cutoff
    }
    const MatX y = zero_phase_lowpass(x, rate, 4.0);
    // No delay: the slow sine comes back in phase (a causal filter would lag ~0.06 s).
    double slow = 0.0;
    for (int s = 200; s < S - 200; s++) {
        slow = std::max(slow, std::abs(y(s, 0) - x(s, 0)));
    }
    BOOST_TEST(slow < 1e-3);
    BOOST_TEST(y.col(1).segment(200, S - 400).cwiseAbs().maxCoeff() < 2e-4);  // -80 dB
    // The ends: the odd padding keeps the slow signal there too.
    BOOST_TEST(std::abs(y(0, 0) - x(0, 0)) < 2e-3);
    BOOST_TEST(std::abs(y(S - 1, 0) - x(S - 1, 0)) < 2e-3);
    BOOST_CHECK_THROW(zero_phase_lowpass(x, rate, 150.0), RaptorError);
}

BOOST_AUTO_TEST_CASE(derivatives_of_quantized_positions) {
    // q = sin(w t) read by an encoder in 1e-4 rad steps at 200 Hz: velocity and acceleration
    // from the filtered positions.
    const double rate = 200.0, w = 2.0 * M_PI * 0.4;
    JointSamples s;
    const int S = 2001;
    s.t.resize(S);
    s.q.resize(S, 1);
    s.tau = MatX::Zero(S, 1);
    for (int k = 0; k < S; k++) {
        s.t(k) = k / rate;
        s.q(k, 0) = 1e-4 * std::round(std::sin(w * s.t(k)) / 1e-4);
    }
    const JointSamples d = estimate_derivatives(s, 4.0);
    BOOST_TEST(d.size() == S - 2 * 50);  // one cutoff period trimmed at each end
    double dv = 0.0, da = 0.0;
    for (int k = 0; k < d.size(); k++) {
        dv = std::max(dv, std::abs(d.q_d(k, 0) - w * std::cos(w * d.t(k))));
        da = std::max(da, std::abs(d.q_dd(k, 0) + w * w * std::sin(w * d.t(k))));
    }
    BOOST_TEST_MESSAGE("velocity error " << dv << " rad/s, acceleration error " << da
                                         << " rad/s^2");
    BOOST_TEST(dv < 5e-3);
    BOOST_TEST(da < 5e-2);
    // Non-uniform sampling is refused, naming the sample.
    s.t(10) += 1e-3;
    BOOST_CHECK_EXCEPTION(estimate_derivatives(s, 4.0), RaptorError, [](const RaptorError& e) {
        return std::string(e.what()).find("sample 10") != std::string::npos;
    });
}

BOOST_AUTO_TEST_SUITE_END()
