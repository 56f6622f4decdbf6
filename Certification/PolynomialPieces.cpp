#include "PolynomialPieces.h"

#include "ArmourBezierCurves.h"
#include "BSplineCurves.h"
#include "BezierCurves.h"
#include "Polynomial.h"
#include "TimeScaled.h"

#include <typeinfo>

namespace RAPTOR {

BernsteinPiece BernsteinPiece::derivative() const {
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

void polynomial(const Polynomial& p, const VecX& z, PolynomialPieces& out) {
    const int n = p.degree;
    const Interval T(p.T);
    for (int j = 0; j < p.Nact; j++) {
        // Monomials in u = t / T: m_k = a_k T^k; then b_i = sum_{k<=i} C(i,k)/C(n,k) m_k.
        std::vector<Interval> m(n + 1);
        Interval power(1.0);
        for (int k = 0; k <= n; k++) {
            m[k] = Interval(z(j * (n + 1) + k)) * power;
            power = power * T;
        }
        BernsteinPiece piece{Interval(0.0), T, std::vector<Interval>(n + 1, Interval(0.0))};
        for (int i = 0; i <= n; i++) {
            for (int k = 0; k <= i; k++) {
                piece.coefficients[i] += Interval(binomial(i, k)) / Interval(binomial(n, k)) * m[k];
            }
        }
        out.joints[j].push_back(piece);
    }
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
                piece.start = piece.start * Interval(T);
                piece.length = piece.length * Interval(T);
            }
        }
        return path;
    } else {
        out.joints.clear();
        out.unsupported = traj.name() +
                          ": no polynomial form in t (certified by the classes "
                          "Polynomial, BezierCurves, ArmourBezierCurves, "
                          "BSplineCurves and TimeScaled around them)";
    }
    return out;
}

}  // namespace RAPTOR
