#include "JointSamples.h"

#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <vector>

namespace RAPTOR {

JointSamples JointSamples::segment(int begin, int count) const {
    if (begin < 0 || count < 0 || begin + count > size()) {
        throw RaptorError("JointSamples::segment: samples [" + std::to_string(begin) + ", " +
                          std::to_string(begin + count) + ") outside [0, " +
                          std::to_string(size()) + ")");
    }
    JointSamples out;
    out.t = t.segment(begin, count);
    out.q = q.middleRows(begin, count);
    out.tau = tau.middleRows(begin, count);
    out.has_velocities = has_velocities;
    out.has_accelerations = has_accelerations;
    if (has_velocities) {
        out.q_d = q_d.middleRows(begin, count);
    }
    if (has_accelerations) {
        out.q_dd = q_dd.middleRows(begin, count);
    }
    return out;
}

namespace {

std::vector<std::string> split_fields(const std::string& line) {
    std::vector<std::string> fields;
    std::stringstream in(line);
    std::string field;
    while (std::getline(in, field, ',')) {
        const size_t first = field.find_first_not_of(" \t\r");
        const size_t last = field.find_last_not_of(" \t\r");
        fields.push_back(first == std::string::npos ? "" : field.substr(first, last - first + 1));
    }
    if (!line.empty() && line.back() == ',') {
        fields.push_back("");
    }
    return fields;
}

std::vector<std::string> expected_header(int nv, bool velocities, bool accelerations) {
    std::vector<std::string> names = {"t"};
    const auto add = [&](const std::string& prefix) {
        for (int j = 1; j <= nv; j++) {
            names.push_back(prefix + std::to_string(j));
        }
    };
    add("q");
    if (velocities) {
        add("qd");
    }
    if (accelerations) {
        add("qdd");
    }
    add("tau");
    return names;
}

std::string join(const std::vector<std::string>& names) {
    std::string out;
    for (size_t i = 0; i < names.size(); i++) {
        out += (i ? "," : "") + names[i];
    }
    return out;
}

}  // namespace

JointSamples read_joint_samples(const std::string& path, int nv) {
    if (nv < 1) {
        throw RaptorError("read_joint_samples: nv must be positive, got " + std::to_string(nv));
    }
    std::ifstream in(path);
    if (!in) {
        throw RaptorError(path + ": cannot open the file");
    }
    std::string line;
    int line_number = 0;
    std::vector<std::string> header;
    std::vector<std::vector<double>> rows;
    bool velocities = false, accelerations = false;
    while (std::getline(in, line)) {
        line_number++;
        if (!line.empty() && line.back() == '\r') {
            line.pop_back();
        }
        if (line.find_first_not_of(" \t") == std::string::npos || line[0] == '#') {
            continue;
        }
        const std::vector<std::string> fields = split_fields(line);
        const std::string where = path + " line " + std::to_string(line_number);
        if (header.empty()) {
            for (const bool v : {false, true}) {
                for (const bool a : {false, true}) {
                    if ((!a || v) && fields == expected_header(nv, v, a)) {
                        velocities = v;
                        accelerations = a;
                        header = fields;
                    }
                }
            }
            if (header.empty()) {
                throw RaptorError(where + ": the header must be '" +
                                  join(expected_header(nv, false, false)) + "' for " +
                                  std::to_string(nv) + " joints, optionally with qd1..qd" +
                                  std::to_string(nv) + " and qdd1..qdd" + std::to_string(nv) +
                                  " after the positions; got '" + line + "'");
            }
            continue;
        }
        if (fields.size() != header.size()) {
            throw RaptorError(where + ": " + std::to_string(fields.size()) +
                              " fields, the header has " + std::to_string(header.size()));
        }
        std::vector<double> row(fields.size());
        for (size_t c = 0; c < fields.size(); c++) {
            const char* begin = fields[c].c_str();
            char* end = nullptr;
            row[c] = std::strtod(begin, &end);
            if (fields[c].empty() || *end != '\0' || !std::isfinite(row[c])) {
                throw RaptorError(where + ", column " + std::to_string(c + 1) + " (" + header[c] +
                                  "): not a finite number: '" + fields[c] + "'");
            }
        }
        if (!rows.empty() && !(row[0] > rows.back()[0])) {
            throw RaptorError(where + ", column 1 (t): time " + fields[0] +
                              " does not increase (previous sample at " +
                              std::to_string(rows.back()[0]) + ")");
        }
        rows.push_back(std::move(row));
    }
    if (header.empty()) {
        throw RaptorError(path + ": no header line (expected '" +
                          join(expected_header(nv, false, false)) + "')");
    }
    if (rows.size() < 3) {
        throw RaptorError(path + ": " + std::to_string(rows.size()) +
                          " samples; at least 3 are needed");
    }
    const int S = static_cast<int>(rows.size());
    JointSamples out;
    out.has_velocities = velocities;
    out.has_accelerations = accelerations;
    out.t.resize(S);
    out.q.resize(S, nv);
    out.tau.resize(S, nv);
    if (velocities) {
        out.q_d.resize(S, nv);
    }
    if (accelerations) {
        out.q_dd.resize(S, nv);
    }
    for (int s = 0; s < S; s++) {
        const std::vector<double>& r = rows[s];
        out.t(s) = r[0];
        int c = 1;
        for (int j = 0; j < nv; j++) {
            out.q(s, j) = r[c + j];
        }
        c += nv;
        if (velocities) {
            for (int j = 0; j < nv; j++) {
                out.q_d(s, j) = r[c + j];
            }
            c += nv;
        }
        if (accelerations) {
            for (int j = 0; j < nv; j++) {
                out.q_dd(s, j) = r[c + j];
            }
            c += nv;
        }
        for (int j = 0; j < nv; j++) {
            out.tau(s, j) = r[c + j];
        }
    }
    return out;
}

void write_joint_samples(const std::string& path, const JointSamples& samples,
                         const std::string& comment) {
    const int S = samples.size(), nv = samples.nv();
    check_size("write_joint_samples", "tau rows", samples.tau.rows(), S);
    check_size("write_joint_samples", "tau columns", samples.tau.cols(), nv);
    std::ofstream out(path);
    if (!out) {
        throw RaptorError(path + ": cannot write the file");
    }
    std::istringstream lines(comment);
    for (std::string line; std::getline(lines, line);) {
        out << "# " << line << "\n";
    }
    out << join(expected_header(nv, samples.has_velocities,
                                samples.has_velocities && samples.has_accelerations))
        << "\n";
    out << std::setprecision(10);
    for (int s = 0; s < S; s++) {
        out << samples.t(s);
        const auto write = [&](const MatX& m) {
            for (int j = 0; j < nv; j++) {
                out << "," << m(s, j);
            }
        };
        write(samples.q);
        if (samples.has_velocities) {
            write(samples.q_d);
            if (samples.has_accelerations) {
                write(samples.q_dd);
            }
        }
        write(samples.tau);
        out << "\n";
    }
}

MatX zero_phase_lowpass(const MatX& x, double sample_rate, double cutoff) {
    if (!(sample_rate > 0.0) || !(cutoff > 0.0) || !(cutoff < 0.5 * sample_rate)) {
        throw RaptorError("zero_phase_lowpass: need 0 < cutoff < sample_rate / 2, got cutoff " +
                          std::to_string(cutoff) + " Hz at " + std::to_string(sample_rate) + " Hz");
    }
    const int S = static_cast<int>(x.rows());
    if (S < 2) {
        return x;
    }
    // Second-order Butterworth by the bilinear transform, cutoff pre-warped.
    const double k = std::tan(M_PI * cutoff / sample_rate), k2 = k * k;
    const double norm = 1.0 / (1.0 + std::sqrt(2.0) * k + k2);
    const double b0 = k2 * norm, b1 = 2.0 * b0, b2 = b0;
    const double a1 = 2.0 * (k2 - 1.0) * norm, a2 = (1.0 - std::sqrt(2.0) * k + k2) * norm;
    const int pad =
        std::min(S - 1, std::max(1, static_cast<int>(std::lround(3.0 * sample_rate / cutoff))));
    MatX out(S, x.cols());
    VecX ext(S + 2 * pad);
    for (int c = 0; c < x.cols(); c++) {
        // Odd reflection about the end values: 2 x0 - x(pad..1), x, 2 xN - x(N-2..N-1-pad).
        for (int i = 0; i < pad; i++) {
            ext(i) = 2.0 * x(0, c) - x(pad - i, c);
            ext(pad + S + i) = 2.0 * x(S - 1, c) - x(S - 2 - i, c);
        }
        ext.segment(pad, S) = x.col(c);
        // Direct form II transposed, started in the steady state of its first input.
        const auto run = [&](VecX& y) {
            double z1 = (b1 - a1) * y(0) + (b2 - a2) * y(0), z2 = (b2 - a2) * y(0);
            for (int i = 0; i < y.size(); i++) {
                const double in = y(i), o = b0 * in + z1;
                z1 = b1 * in - a1 * o + z2;
                z2 = b2 * in - a2 * o;
                y(i) = o;
            }
        };
        run(ext);
        ext.reverseInPlace();
        run(ext);
        ext.reverseInPlace();
        out.col(c) = ext.segment(pad, S);
    }
    return out;
}

namespace {

/// Central differences in the interior, second-order one-sided at the ends.
MatX differentiate(const MatX& x, double h) {
    const int S = static_cast<int>(x.rows());
    MatX d(S, x.cols());
    for (int s = 1; s + 1 < S; s++) {
        d.row(s) = (x.row(s + 1) - x.row(s - 1)) / (2.0 * h);
    }
    d.row(0) = (-3.0 * x.row(0) + 4.0 * x.row(1) - x.row(2)) / (2.0 * h);
    d.row(S - 1) = (3.0 * x.row(S - 1) - 4.0 * x.row(S - 2) + x.row(S - 3)) / (2.0 * h);
    return d;
}

}  // namespace

JointSamples estimate_derivatives(const JointSamples& samples, double cutoff, int trim,
                                  bool filter_torques) {
    const int S = samples.size();
    if (S < 3) {
        throw RaptorError("estimate_derivatives: " + std::to_string(S) +
                          " samples; at least 3 are needed");
    }
    const double h = (samples.t(S - 1) - samples.t(0)) / (S - 1);
    for (int s = 1; s < S; s++) {
        const double dt = samples.t(s) - samples.t(s - 1);
        if (std::abs(dt - h) > 1e-6 * h) {
            throw RaptorError("estimate_derivatives: sample " + std::to_string(s) +
                              " (t = " + std::to_string(samples.t(s)) + "): interval " +
                              std::to_string(dt) + " s differs from the mean " + std::to_string(h) +
                              " s; filtering needs uniform sampling");
        }
    }
    const double rate = 1.0 / h;
    if (trim < 0) {
        trim = static_cast<int>(std::lround(rate / cutoff));
    }
    if (2 * trim + 3 > S) {
        throw RaptorError("estimate_derivatives: trimming " + std::to_string(trim) +
                          " samples at each end leaves fewer than 3 of " + std::to_string(S));
    }
    JointSamples out = samples;
    out.q = zero_phase_lowpass(samples.q, rate, cutoff);
    if (filter_torques) {
        out.tau = zero_phase_lowpass(samples.tau, rate, cutoff);
    }
    if (!samples.has_velocities) {
        out.q_d = differentiate(out.q, h);
        out.q_dd = differentiate(out.q_d, h);
        // The second difference of q directly (same stencil width as q_d in the interior).
        for (int s = 1; s + 1 < S; s++) {
            out.q_dd.row(s) = (out.q.row(s + 1) - 2.0 * out.q.row(s) + out.q.row(s - 1)) / (h * h);
        }
    } else if (!samples.has_accelerations) {
        out.q_d = zero_phase_lowpass(samples.q_d, rate, cutoff);
        out.q_dd = differentiate(out.q_d, h);
    } else {
        out.q_d = zero_phase_lowpass(samples.q_d, rate, cutoff);
        out.q_dd = zero_phase_lowpass(samples.q_dd, rate, cutoff);
    }
    out.has_velocities = out.has_accelerations = true;
    return out.segment(trim, S - 2 * trim);
}

}  // namespace RAPTOR
