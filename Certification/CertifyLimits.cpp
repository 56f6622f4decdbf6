#include "CertifyLimits.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <sstream>

namespace RAPTOR {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

Interval hull_of(const BernsteinPiece& piece) {
    Interval h = piece.coefficients.front();
    for (const Interval& c : piece.coefficients) {
        h = hull(h, c);
    }
    return h;
}

Interval end_time(const BernsteinPiece& piece) {
    return piece.start + piece.length;
}

struct Node {
    BernsteinPiece piece;
    int depth = 0;
    double key = 0.0;  // the hull's upper end (best-first search for the maximum)
    bool operator<(const Node& other) const { return key < other.key; }
};

/// Best-first branch and bound for max_t x(t): [a value attained, a rigorous bound].
Interval maximum_of(const std::vector<BernsteinPiece>& pieces, const CertifySettings& settings,
                    int& steps) {
    std::priority_queue<Node> queue;
    double attained = -kInf;
    for (const BernsteinPiece& piece : pieces) {
        attained =
            std::max({attained, piece.coefficients.front().lo, piece.coefficients.back().lo});
        queue.push({piece, 0, hull_of(piece).hi});
    }
    for (int budget = settings.max_subintervals; !queue.empty(); budget--) {
        const Node top = queue.top();
        if (top.key - attained <= settings.extremum_tolerance || top.depth >= settings.max_depth ||
            budget <= 0) {
            return {attained, std::max(attained, top.key)};
        }
        queue.pop();
        steps++;
        Node left{{}, top.depth + 1, 0.0}, right{{}, top.depth + 1, 0.0};
        top.piece.split(left.piece, right.piece);
        attained = std::max(attained, left.piece.coefficients.back().lo);
        left.key = hull_of(left.piece).hi;
        right.key = hull_of(right.piece).hi;
        queue.push(left);
        queue.push(right);
    }
    return {attained, attained};
}

/// -x, its rate (a Fourier piece's derivative enclosure) negated with it.
BernsteinPiece negated(const BernsteinPiece& piece) {
    BernsteinPiece out = piece;
    for (Interval& c : out.coefficients) {
        c = -c;  // exact
    }
    if (piece.rate) {
        out.rate = std::make_shared<BernsteinPiece>(negated(*piece.rate));
    }
    return out;
}

std::vector<BernsteinPiece> negated(const std::vector<BernsteinPiece>& pieces) {
    std::vector<BernsteinPiece> out;
    out.reserve(pieces.size());
    for (const BernsteinPiece& piece : pieces) {
        out.push_back(negated(piece));
    }
    return out;
}

std::string number(double x) {
    std::ostringstream s;
    s.precision(6);
    s << x;
    return s.str();
}

}  // namespace

std::string to_string(Verdict verdict) {
    switch (verdict) {
        case Verdict::Certified:
            return "certified";
        case Verdict::Violated:
            return "violated";
        case Verdict::Undecided:
            return "undecided";
    }
    return "?";
}

JointCertificate certify_bounds(const std::vector<BernsteinPiece>& pieces, double lower,
                                double upper, const CertifySettings& settings) {
    JointCertificate c;
    if (pieces.empty()) {
        throw RaptorError("certify_bounds: no pieces");
    }
    // The verdict: split only where the hull straddles a bound, left to right.
    std::vector<std::pair<BernsteinPiece, int>> stack;
    for (auto it = pieces.rbegin(); it != pieces.rend(); ++it) {
        stack.emplace_back(*it, 0);
    }
    bool undecided = false, violated = false;
    while (!stack.empty() && !violated) {
        const auto [piece, depth] = stack.back();
        stack.pop_back();
        c.subintervals++;
        const Interval h = hull_of(piece);
        if (h.lo >= lower && h.hi <= upper) {
            continue;  // within the bounds on the whole sub-interval
        }
        const Interval ends[2] = {piece.coefficients.front(), piece.coefficients.back()};
        const Interval times[2] = {piece.start, end_time(piece)};
        for (int e = 0; e < 2 && !violated; e++) {
            if (ends[e].lo > upper || ends[e].hi < lower) {
                violated = true;
                c.time = times[e].mid();
                c.value = ends[e];
                c.bound = ends[e].lo > upper ? upper : lower;
            }
        }
        if (violated) {
            break;
        }
        if (depth >= settings.max_depth || c.subintervals >= settings.max_subintervals) {
            if (!undecided) {
                undecided = true;
                c.from = piece.start.lo;
                c.to = end_time(piece).hi;
                c.shortfall = std::max({0.0, sub_up(h.hi, upper), sub_up(lower, h.lo)});
            }
            continue;
        }
        BernsteinPiece left, right;
        piece.split(left, right);
        stack.emplace_back(right, depth + 1);
        stack.emplace_back(left, depth + 1);
    }
    c.verdict = violated ? Verdict::Violated : undecided ? Verdict::Undecided : Verdict::Certified;

    // The extremes, refined (the margins and the tightness figures come from them).
    int steps = 0;
    c.maximum = maximum_of(pieces, settings, steps);
    const Interval negative_minimum = maximum_of(negated(pieces), settings, steps);
    c.minimum = -negative_minimum;
    c.subintervals += steps;
    if (c.verdict == Verdict::Certified) {  // proven above: the bounds cap the enclosures
        c.maximum.hi = std::min(c.maximum.hi, upper);
        c.minimum.lo = std::max(c.minimum.lo, lower);
    }
    c.margin = std::min(sub_down(upper, c.maximum.hi), sub_down(c.minimum.lo, lower));
    c.margin_attained = std::min(sub_up(upper, c.maximum.lo), sub_up(c.minimum.hi, lower));
    return c;
}

FamilyCertificate certify_limits(const Trajectories& traj, const VecX& z, LimitedQuantity quantity,
                                 const VecX& lower, const VecX& upper,
                                 const CertifySettings& settings,
                                 const std::vector<std::string>& joint_names,
                                 const std::string& block) {
    FamilyCertificate f;
    f.block = block;
    const int order = quantity == LimitedQuantity::Position   ? 0
                      : quantity == LimitedQuantity::Velocity ? 1
                                                              : 2;
    f.family = order == 0 ? "position" : order == 1 ? "velocity" : "acceleration";
    if (lower.size() != traj.Nact || upper.size() != traj.Nact) {
        throw RaptorError(
            "certify_limits (" + block + "): lower has size " + std::to_string(lower.size()) +
            " and upper " + std::to_string(upper.size()) +
            ", expected Nact = " + std::to_string(traj.Nact) + " (" + traj.name() + ")");
    }
    for (int j = 0; j < traj.Nact; j++) {
        if (std::isnan(lower(j)) || std::isnan(upper(j)) || lower(j) > upper(j)) {
            throw RaptorError("certify_limits (" + block + "): joint " + std::to_string(j) +
                              ": bounds [" + number(lower(j)) + ", " + number(upper(j)) + "]");
        }
    }
    const PolynomialPieces pieces = polynomial_pieces(traj, z);
    if (!pieces.unsupported.empty()) {
        f.reason = pieces.unsupported;
        return f;
    }
    const PolynomialPieces x = pieces.derivative(order);
    bool any_violated = false, any_undecided = false;
    for (int j = 0; j < traj.Nact; j++) {
        if (std::isinf(lower(j)) && std::isinf(upper(j))) {
            continue;  // unbounded (a continuous joint's position): no rows to certify
        }
        JointCertificate c = certify_bounds(x.joints[j], lower(j), upper(j), settings);
        c.joint = j;
        f.subintervals += c.subintervals;
        f.joints.push_back(c);
    }
    const JointCertificate* worst = nullptr;
    for (const JointCertificate& c : f.joints) {
        if (c.verdict == Verdict::Violated) {
            if (!any_violated || c.time < worst->time) {
                worst = &c;
            }
            any_violated = true;
        } else if (!any_violated && c.verdict == Verdict::Undecided) {
            if (!any_undecided) {
                worst = &c;
            }
            any_undecided = true;
        } else if (!any_violated && !any_undecided &&
                   (worst == nullptr || c.margin < worst->margin)) {
            worst = &c;
        }
    }
    f.verdict = any_violated    ? Verdict::Violated
                : any_undecided ? Verdict::Undecided
                                : Verdict::Certified;
    if (worst != nullptr) {
        f.worst = *worst;
        f.joint_name = worst->joint < static_cast<int>(joint_names.size())
                           ? joint_names[worst->joint]
                           : "joint " + std::to_string(worst->joint);
    }
    return f;
}

std::string FamilyCertificate::describe() const {
    std::ostringstream s;
    s << block << " " << family << ": ";
    if (!reason.empty()) {
        return s.str() + "undecided (" + reason + ")";
    }
    switch (verdict) {
        case Verdict::Certified:
            if (joints.empty()) {
                s << "certified (no bounded joint)";
            } else {
                s << "certified for all t, margin >= " << number(worst.margin) << " (" << joint_name
                  << "; attained " << number(worst.margin_attained) << ")";
            }
            break;
        case Verdict::Violated:
            s << "violated at t = " << number(worst.time) << " s: " << joint_name << " = "
              << number(worst.value.mid()) << (worst.value.lo > worst.bound ? " above " : " below ")
              << number(worst.bound) << " (by at least "
              << number(worst.value.lo > worst.bound ? sub_down(worst.value.lo, worst.bound)
                                                     : sub_down(worst.bound, worst.value.hi))
              << ")";
            break;
        case Verdict::Undecided:
            s << "undecided on [" << number(worst.from) << ", " << number(worst.to) << "] s ("
              << joint_name << ")";
            break;
    }
    s << ", " << subintervals << " sub-intervals";
    return s.str();
}

}  // namespace RAPTOR
