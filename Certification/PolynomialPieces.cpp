#include "PolynomialPieces.h"

#include "ArmourBezierCurves.h"
#include "BSplineCurves.h"
#include "BezierCurves.h"
#include "FourierCurves.h"
#include "IntervalKinematics.h"
#include "Polynomial.h"
#include "TimeScaled.h"
#include "TrajectoryGroup.h"

#include <cmath>
#include <typeinfo>

namespace RAPTOR {

BernsteinPiece BernsteinPiece::derivative() const {
    if (rate) {
        return *rate;
    }
    if (remainder) {
        throw RaptorError(
            "BernsteinPiece::derivative: this piece encloses its function with a remainder and "
            "carries no enclosure of its derivative (a derivative order its class does not give)");
    }
    BernsteinPiece d{start, length, {}};
    const int n = degree();
    if (n <= 0) {
        d.coefficients = {Interval(0.0)};
        return d;
    }
    d.coefficients.resize(n);
    const Interval scale = Interval(static_cast<double>(n)) / length;
    for (int i = 0; i < n; i++) {
        d.coefficients[i] = scale * (coefficients[i + 1] - coefficients[i]);
    }
    return d;
}

Interval BernsteinPiece::at(double u) const {
    std::vector<Interval> b = coefficients;
    const Interval v(u), one_minus = Interval(1.0) - Interval(u);
    for (int level = 1; level < static_cast<int>(b.size()); level++) {
        for (int i = 0; i + level < static_cast<int>(b.size()); i++) {
            b[i] = one_minus * b[i] + v * b[i + 1];
        }
    }
    return b[0];
}

void BernsteinPiece::split(BernsteinPiece& left, BernsteinPiece& right) const {
    const int n = degree();
    std::vector<Interval> b = coefficients;
    left.coefficients.resize(n + 1);
    right.coefficients.resize(n + 1);
    left.coefficients[0] = b[0];
    right.coefficients[n] = b[n];
    for (int level = 1; level <= n; level++) {
        for (int i = 0; i + level <= n; i++) {
            b[i] = Interval(0.5) * (b[i] + b[i + 1]);
        }
        left.coefficients[level] = b[0];
        right.coefficients[n - level] = b[n - level];
    }
    const Interval half = Interval(0.5) * length;
    left.start = start;
    left.length = half;
    right.start = start + half;
    right.length = half;
    left.remainder = right.remainder = remainder;
    left.rate.reset();
    right.rate.reset();
    if (rate) {
        auto l = std::make_shared<BernsteinPiece>(), r = std::make_shared<BernsteinPiece>();
        rate->split(*l, *r);
        left.rate = std::move(l);
        right.rate = std::move(r);
    }
}

BernsteinPiece BernsteinPiece::retimed(const Interval& scale, const Interval& shift,
                                       const Interval& factor) const {
    BernsteinPiece p = *this;
    p.start = start * scale + shift;
    p.length = length * scale;
    if (!(factor.lo == 1.0 && factor.hi == 1.0)) {
        for (Interval& c : p.coefficients) {
            c = c * factor;
        }
    }
    if (rate) {
        p.rate = std::make_shared<BernsteinPiece>(rate->retimed(scale, shift, factor / scale));
    }
    return p;
}

PolynomialPieces PolynomialPieces::derivative(int order) const {
    PolynomialPieces d = *this;
    for (int k = 0; k < order; k++) {
        for (auto& joint : d.joints) {
            for (BernsteinPiece& piece : joint) {
                piece = piece.derivative();
            }
        }
    }
    return d;
}

namespace {

/// C(n, k) as a double: exact for n < kMaxBasisSize (at most C(31, 15) = 300540195 < 2^53).
double binomial(int n, int k) {
    double c = 1.0;
    for (int i = 1; i <= k; i++) {
        c = c * (n - k + i) / i;  // an integer after each step, so exact
    }
    return c;
}

/// Monomial coefficients in u in [0, 1] to Bernstein ones: b_i = sum_{k<=i} C(i,k)/C(n,k) m_k.
std::vector<Interval> to_bernstein(const std::vector<Interval>& m) {
    const int n = static_cast<int>(m.size()) - 1;
    std::vector<Interval> b(n + 1, Interval(0.0));
    for (int i = 0; i <= n; i++) {
        for (int k = 0; k <= i; k++) {
            b[i] += Interval(binomial(i, k)) / Interval(binomial(n, k)) * m[k];
        }
    }
    return b;
}

void polynomial(const Polynomial& p, const VecX& z, PolynomialPieces& out) {
    const int n = p.degree;
    const Interval T(p.T);
    for (int j = 0; j < p.Nact; j++) {
        // Monomials in u = t / T: m_k = a_k T^k.
        std::vector<Interval> m(n + 1);
        Interval power(1.0);
        for (int k = 0; k <= n; k++) {
            m[k] = Interval(z(j * (n + 1) + k)) * power;
            power = power * T;
        }
        out.joints[j].push_back({Interval(0.0), T, to_bernstein(m)});
    }
}

/// Upper bound of |x|.
double magnitude(const Interval& x) {
    return std::max(std::abs(x.lo), std::abs(x.hi));
}

/// FourierCurves (harmonics n, base frequency w) as enclosing pieces: on [s, s + L] each
/// sin(l w t) and cos(l w t) is its Taylor polynomial in u = (t - s) / L about s, of degree
/// kFourierDegree, plus the Lagrange remainder |l w L|^(N+1) / (N+1)! (every derivative of sin
/// and cos is within [-1, 1]). q, q_d and q_dd are the class's sums of them (FourierCurves.h),
/// each with its own remainder: q's rate is q_d's piece, q_d's rate q_dd's.
std::string fourier(const FourierCurves& f, double w, const VecX& z, PolynomialPieces& out) {
    const int n = f.degree, N = kFourierDegree;
    if (!(w != 0.0) || !std::isfinite(w)) {
        return f.name() + ": base frequency " + std::to_string(w) + " (must be finite, not 0)";
    }
    const double turns = n * std::abs(w) * f.T / kFourierTurn;
    if (!(turns <= 100000.0)) {
        return f.name() + ": n w T = " + std::to_string(n * std::abs(w) * f.T) +
               " needs more than 100000 pieces";
    }
    const int count = std::max(1, static_cast<int>(std::ceil(turns)));
    const Interval W(w), T(f.T);
    // 1 / k! and 1 / (N+1)!, in intervals.
    std::vector<Interval> inverse_factorial(N + 2, Interval(1.0));
    for (int k = 1; k <= N + 1; k++) {
        inverse_factorial[k] = inverse_factorial[k - 1] / Interval(static_cast<double>(k));
    }
    std::vector<std::vector<Interval>> sin_m(n, std::vector<Interval>(N + 1)), cos_m = sin_m;
    std::vector<double> rest(n);
    for (int piece = 0; piece < count; piece++) {
        const Interval start = T * Interval(piece) / Interval(count);
        const Interval end = piece + 1 == count ? T : T * Interval(piece + 1) / Interval(count);
        const Interval length = end - start;
        for (int l = 1; l <= n; l++) {
            const Interval lw = Interval(l) * W;
            const Interval theta = lw * start, x = lw * length;
            const Interval S = interval_sin(theta), C = interval_cos(theta);
            const Interval sin_d[4] = {S, C, -S, -C}, cos_d[4] = {C, -S, -C, S};
            Interval power(1.0);
            for (int k = 0; k <= N; k++) {
                const Interval scale = power * inverse_factorial[k];
                sin_m[l - 1][k] = scale * sin_d[k % 4];
                cos_m[l - 1][k] = scale * cos_d[k % 4];
                power = power * x;
            }
            Interval bound(magnitude(x));
            Interval r(1.0);
            for (int k = 0; k <= N; k++) {
                r = r * bound;
            }
            rest[l - 1] = (r * inverse_factorial[N + 1]).hi;
        }
        for (int j = 0; j < f.Nact; j++) {
            const int o = j * (2 * n + 1);
            std::shared_ptr<BernsteinPiece> next;
            for (int level = 2; level >= 0; level--) {
                std::vector<Interval> m(N + 1, Interval(0.0));
                Interval remainder(0.0);
                if (level == 0) {
                    m[0] = Interval(z(o + 2 * n));
                }
                for (int l = 1; l <= n; l++) {
                    const Interval a(z(o + 2 * (l - 1))), b(z(o + 2 * (l - 1) + 1));
                    const Interval lw = Interval(l) * W;
                    Interval on_sin, on_cos;
                    if (level == 0) {
                        on_sin = a / lw;
                        on_cos = -b / lw;
                    } else if (level == 1) {
                        on_sin = b;
                        on_cos = a;
                    } else {
                        on_sin = -(lw * a);
                        on_cos = lw * b;
                    }
                    for (int k = 0; k <= N; k++) {
                        m[k] += on_sin * sin_m[l - 1][k] + on_cos * cos_m[l - 1][k];
                    }
                    remainder += (Interval(magnitude(on_sin)) + Interval(magnitude(on_cos))) *
                                 Interval(rest[l - 1]);
                }
                auto p = std::make_shared<BernsteinPiece>();
                p->start = start;
                p->length = length;
                p->coefficients = to_bernstein(m);
                const Interval widen(-remainder.hi, remainder.hi);
                for (Interval& c : p->coefficients) {
                    c += widen;
                }
                p->remainder = true;
                p->rate = next;
                next = p;
            }
            out.joints[j].push_back(*next);
        }
    }
    return "";
}

void bezier(const BezierCurves& b, const VecX& z, PolynomialPieces& out) {
    const int n = b.degree;
    for (int j = 0; j < b.Nact; j++) {
        BernsteinPiece piece{Interval(0.0), Interval(b.T), {}};
        for (int i = 0; i <= n; i++) {
            piece.coefficients.push_back(Interval(z(j * (n + 1) + i)));
        }
        out.joints[j].push_back(piece);
    }
}

void armour(const ArmourBezierCurves& a, const VecX& z, PolynomialPieces& out) {
    const Interval T(a.T);
    for (int j = 0; j < a.Nact; j++) {
        const Interval q0(a.q0(j)), v0(a.q_d0(j)), a0(a.q_dd0(j));
        const Interval P1 = q0 + T / Interval(5.0) * v0;
        const Interval P2 =
            q0 + Interval(2.0) * T / Interval(5.0) * v0 + T * T / Interval(20.0) * a0;
        const Interval end(z(j));
        out.joints[j].push_back({Interval(0.0), T, {q0, P1, P2, end, end, end}});
    }
}

/// The blossom of the B-spline at (x_1, ..., x_p) on the span [U(mu), U(mu + 1)): de Boor's
/// algorithm with a different parameter at each level.
Interval blossom(const BSplineCurves& s, const VecX& z, int j, int mu,
                 const std::vector<double>& x) {
    const int p = s.degree;
    const VecX& U = s.knots;
    std::vector<Interval> d(p + 1);
    for (int r = 0; r <= p; r++) {
        d[r] = Interval(z(j * s.control_points + mu - p + r));
    }
    for (int level = 1; level <= p; level++) {
        for (int r = p; r >= level; r--) {
            const int i = mu - p + r;
            const Interval alpha = (Interval(x[level - 1]) - Interval(U(i))) /
                                   (Interval(U(i + p + 1 - level)) - Interval(U(i)));
            d[r] = (Interval(1.0) - alpha) * d[r - 1] + alpha * d[r];
        }
    }
    return d[p];
}

void bspline(const BSplineCurves& s, const VecX& z, PolynomialPieces& out) {
    const int p = s.degree;
    const VecX& U = s.knots;
    const Interval T(s.T);
    for (int mu = p; mu < s.control_points; mu++) {
        if (!(U(mu) < U(mu + 1))) {
            continue;  // an empty span (clamped ends)
        }
        const Interval start = T * Interval(U(mu));
        const Interval length = T * (Interval(U(mu + 1)) - Interval(U(mu)));
        for (int j = 0; j < s.Nact; j++) {
            BernsteinPiece piece{start, length, {}};
            for (int k = 0; k <= p; k++) {
                std::vector<double> x(p - k, U(mu));
                x.insert(x.end(), k, U(mu + 1));
                piece.coefficients.push_back(blossom(s, z, j, mu, x));
            }
            out.joints[j].push_back(piece);
        }
    }
}

/// traj as a T when it is exactly that class: a user's subclass may compute something else.
template <class T>
const T* exactly(const Trajectories& traj) {
    return typeid(traj) == typeid(T) ? static_cast<const T*>(&traj) : nullptr;
}

}  // namespace

PolynomialPieces polynomial_pieces(const Trajectories& traj, const VecX& z) {
    if (z.size() != traj.varLength) {
        throw RaptorError("polynomial_pieces: z has size " + std::to_string(z.size()) + ", " +
                          traj.name() + " expects " + std::to_string(traj.varLength));
    }
    if (!z.allFinite()) {
        throw RaptorError("polynomial_pieces: z holds NaN or infinity (" + traj.name() + ")");
    }
    PolynomialPieces out;
    out.joints.resize(traj.Nact);
    if (const auto* p = exactly<Polynomial>(traj)) {
        polynomial(*p, z, out);
    } else if (const auto* b = exactly<BezierCurves>(traj)) {
        bezier(*b, z, out);
    } else if (const auto* a = exactly<ArmourBezierCurves>(traj)) {
        armour(*a, z, out);
    } else if (const auto* s = exactly<BSplineCurves>(traj)) {
        bspline(*s, z, out);
    } else if (const auto* fixed = exactly<FixedFrequencyFourierCurves>(traj)) {
        out.unsupported = fourier(*fixed, fixed->w(), z, out);
    } else if (const auto* f = exactly<FourierCurves>(traj)) {
        out.unsupported = fourier(*f, z(traj.varLength - 1), z, out);
    } else if (const auto* group = exactly<TrajectoryGroup>(traj)) {
        for (size_t m = 0; m < group->members.size(); m++) {
            const Trajectories& member = *group->members[m];
            const PolynomialPieces part =
                polynomial_pieces(member, z.segment(group->z_offsets[m], member.varLength));
            if (!part.unsupported.empty()) {
                out.unsupported =
                    traj.name() + ": member " + std::to_string(m) + ": " + part.unsupported;
                break;
            }
            const Interval shift(group->time_offsets[m]);
            for (int j = 0; j < traj.Nact; j++) {
                for (const BernsteinPiece& piece : part.joints[j]) {
                    out.joints[j].push_back(piece.retimed(Interval(1.0), shift, Interval(1.0)));
                }
            }
        }
    } else if (const auto* scaled = exactly<TimeScaled>(traj)) {
        const double T = z(scaled->duration_index());
        if (!(T > 0.0)) {
            throw RaptorError("polynomial_pieces: " + traj.name() + ": duration " +
                              std::to_string(T) + " is not positive");
        }
        PolynomialPieces path = polynomial_pieces(*scaled->path, z.head(scaled->path->varLength));
        if (!path.unsupported.empty()) {
            out.joints.clear();
            out.unsupported = traj.name() + ": " + path.unsupported;
            return out;
        }
        for (auto& joint : path.joints) {
            for (BernsteinPiece& piece : joint) {
                piece = piece.retimed(Interval(T), Interval(0.0), Interval(1.0));
            }
        }
        return path;
    } else {
        out.unsupported = traj.name() +
                          ": no piecewise polynomial enclosure in t (certified: Polynomial, "
                          "BezierCurves, ArmourBezierCurves, BSplineCurves, FourierCurves, "
                          "FixedFrequencyFourierCurves, TimeScaled and TrajectoryGroup of them)";
    }
    if (!out.unsupported.empty()) {
        out.joints.clear();
    }
    return out;
}

}  // namespace RAPTOR
