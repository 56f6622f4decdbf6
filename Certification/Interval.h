#ifndef RAPTOR_INTERVAL_H
#define RAPTOR_INTERVAL_H

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

namespace RAPTOR {

/// A closed interval [lo, hi] of reals with outward rounding: every operation is computed in
/// the default round-to-nearest mode and its bounds are then moved one unit in the last place
/// outward (the next double, as std::nextafter). Round to nearest is within half a unit of the
/// exact result, so the exact result of the operation on any reals in the operands lies inside. No
/// rounding-mode switching (thread-safe, no compiler flags, a contracted multiply-add is only more
/// exact). Boost.Interval does the same with directed rounding; this one is small enough to read
/// whole.
struct Interval {
    double lo = 0.0, hi = 0.0;

    Interval() = default;
    /// The point x: exact (a double is a real).
    Interval(double x) : lo(x), hi(x) {}  // NOLINT: implicit, so that 2.0 * I reads as math
    Interval(double lower, double upper) : lo(lower), hi(upper) {}

    double mid() const { return 0.5 * lo + 0.5 * hi; }
    double width() const { return hi - lo; }
    bool contains(double x) const { return lo <= x && x <= hi; }
    /// NaN anywhere (an operation on infinities of opposite signs, or a NaN input).
    bool is_nan() const { return std::isnan(lo) || std::isnan(hi); }
};

namespace interval_detail {
/// The next double below x (std::nextafter(x, -inf), inlined on the bit pattern: every interval
/// operation calls it twice, and the library call was most of certification's time).
inline double down(double x) {
    if (x == 0.0) {
        return -std::numeric_limits<double>::denorm_min();
    }
    if (std::isnan(x) || x == -std::numeric_limits<double>::infinity()) {
        return x;
    }
    std::uint64_t bits;
    std::memcpy(&bits, &x, sizeof bits);
    bits = x > 0.0 ? bits - 1 : bits + 1;  // IEEE doubles are ordered like their magnitudes
    std::memcpy(&x, &bits, sizeof bits);
    return x;
}
inline double up(double x) {
    return -down(-x);
}
}  // namespace interval_detail

inline Interval operator+(const Interval& a, const Interval& b) {
    return {interval_detail::down(a.lo + b.lo), interval_detail::up(a.hi + b.hi)};
}
inline Interval operator-(const Interval& a, const Interval& b) {
    return {interval_detail::down(a.lo - b.hi), interval_detail::up(a.hi - b.lo)};
}
inline Interval operator-(const Interval& a) {
    return {-a.hi, -a.lo};
}  // exact
inline Interval operator*(const Interval& a, const Interval& b) {
    const double p[4] = {a.lo * b.lo, a.lo * b.hi, a.hi * b.lo, a.hi * b.hi};
    return {interval_detail::down(*std::min_element(p, p + 4)),
            interval_detail::up(*std::max_element(p, p + 4))};
}
/// An interval times an exact double: two products instead of four (the same enclosure).
inline Interval operator*(const Interval& a, double d) {
    return d >= 0.0 ? Interval(interval_detail::down(a.lo * d), interval_detail::up(a.hi * d))
                    : Interval(interval_detail::down(a.hi * d), interval_detail::up(a.lo * d));
}
inline Interval operator*(double d, const Interval& a) {
    return a * d;
}
/// a / b for b not containing 0; a b containing 0 gives [-inf, inf] (no information).
inline Interval operator/(const Interval& a, const Interval& b) {
    if (b.lo <= 0.0 && b.hi >= 0.0) {
        return {-std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
    }
    const double p[4] = {a.lo / b.lo, a.lo / b.hi, a.hi / b.lo, a.hi / b.hi};
    return {interval_detail::down(*std::min_element(p, p + 4)),
            interval_detail::up(*std::max_element(p, p + 4))};
}
inline Interval& operator+=(Interval& a, const Interval& b) {
    return a = a + b;
}
inline Interval& operator-=(Interval& a, const Interval& b) {
    return a = a - b;
}
inline Interval& operator*=(Interval& a, const Interval& b) {
    return a = a * b;
}

/// a - b rounded down and up: the exact difference of two doubles lies in
/// [sub_down(a, b), sub_up(a, b)], and both are a - b itself when that is exact (TwoSum's error
/// term says so), so a margin of exactly 0 stays 0.
inline double difference_error(double a, double b, double s) {
    const double bp = s - a, ap = s - bp;
    return (a - ap) + (-b - bp);  // exact - s (Knuth's TwoSum), for finite values
}
inline double sub_down(double a, double b) {
    const double s = a - b;
    if (!std::isfinite(s)) {
        return s;
    }
    return difference_error(a, b, s) >= 0.0 ? s : interval_detail::down(s);
}
inline double sub_up(double a, double b) {
    const double s = a - b;
    if (!std::isfinite(s)) {
        return s;
    }
    return difference_error(a, b, s) <= 0.0 ? s : interval_detail::up(s);
}

/// The smallest interval holding both.
inline Interval hull(const Interval& a, const Interval& b) {
    return {std::min(a.lo, b.lo), std::max(a.hi, b.hi)};
}

}  // namespace RAPTOR

#endif
