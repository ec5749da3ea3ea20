#pragma once
// Two doubles computed side by side (one SSE2 register), for kernels that evaluate two
// independent contacts at once. Every operation is the IEEE operation of each lane, so a lane
// gives the same bits as the scalar code written the same way: add, multiply, divide and
// square root are correctly rounded in packed form too, and nothing here contracts to FMA.
// Comparisons give a lane mask; `select` picks per lane without a branch.
//
// The kernels are written once as templates over the number type D (double or Pd2) with the
// overloads below, so the scalar (walls, meshes) and the two-lane (pairs) evaluations cannot
// drift apart.

#include <cmath>
#include <cstdint>
#include <cstring>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "util/vec3.h"

namespace servodem {

#if defined(__SSE2__)

/// Two doubles, lane 0 and lane 1.
struct Pd2 {
  __m128d v;
  Pd2() : v(_mm_setzero_pd()) {}
  explicit Pd2(__m128d r) : v(r) {}
  /// Both lanes `s` (so that `2.0 * x` reads as in the scalar code).
  Pd2(double s) : v(_mm_set1_pd(s)) {}  // NOLINT(google-explicit-constructor)
  Pd2(double lane0, double lane1) : v(_mm_set_pd(lane1, lane0)) {}
  double lane0() const { return _mm_cvtsd_f64(v); }
  double lane1() const { return _mm_cvtsd_f64(_mm_unpackhi_pd(v, v)); }
  /// Lane 0 from *a, lane 1 from *b (two loads, no shuffle through memory).
  static Pd2 gather(const double* a, const double* b) {
    return Pd2(_mm_loadh_pd(_mm_load_sd(a), b));
  }
  void scatter(double* a, double* b) const {
    _mm_storel_pd(a, v);
    _mm_storeh_pd(b, v);
  }
  /// Two consecutive doubles (p need not be 16-byte aligned).
  static Pd2 load(const double* p) { return Pd2(_mm_loadu_pd(p)); }
  void store(double* p) const { _mm_storeu_pd(p, v); }

  Pd2& operator+=(Pd2 o) { return v = _mm_add_pd(v, o.v), *this; }
  Pd2& operator-=(Pd2 o) { return v = _mm_sub_pd(v, o.v), *this; }
  Pd2& operator*=(Pd2 o) { return v = _mm_mul_pd(v, o.v), *this; }
  Pd2& operator/=(Pd2 o) { return v = _mm_div_pd(v, o.v), *this; }
};

/// Per-lane truth (all bits set or clear).
struct Mask2 {
  __m128d m;
};

inline Pd2 operator+(Pd2 a, Pd2 b) { return Pd2(_mm_add_pd(a.v, b.v)); }
inline Pd2 operator-(Pd2 a, Pd2 b) { return Pd2(_mm_sub_pd(a.v, b.v)); }
inline Pd2 operator*(Pd2 a, Pd2 b) { return Pd2(_mm_mul_pd(a.v, b.v)); }
inline Pd2 operator/(Pd2 a, Pd2 b) { return Pd2(_mm_div_pd(a.v, b.v)); }
/// Sign flip, as scalar unary minus (also of ±0 and NaN).
inline Pd2 operator-(Pd2 a) { return Pd2(_mm_xor_pd(a.v, _mm_set1_pd(-0.0))); }
inline Mask2 operator<(Pd2 a, Pd2 b) { return {_mm_cmplt_pd(a.v, b.v)}; }
inline Mask2 operator>(Pd2 a, Pd2 b) { return {_mm_cmpgt_pd(a.v, b.v)}; }
/// Unordered-or-unequal, as scalar `!=` (true for NaN).
inline Mask2 operator!=(Pd2 a, Pd2 b) { return {_mm_cmpneq_pd(a.v, b.v)}; }
inline Mask2 operator&(Mask2 a, Mask2 b) { return {_mm_and_pd(a.m, b.m)}; }
inline bool any(Mask2 a) { return _mm_movemask_pd(a.m) != 0; }
inline Pd2 select(Mask2 m, Pd2 if_true, Pd2 if_false) {
  return Pd2(_mm_or_pd(_mm_and_pd(m.m, if_true.v), _mm_andnot_pd(m.m, if_false.v)));
}
inline Pd2 lane_sqrt(Pd2 a) { return Pd2(_mm_sqrt_pd(a.v)); }
inline Pd2 lane_abs(Pd2 a) { return Pd2(_mm_andnot_pd(_mm_set1_pd(-0.0), a.v)); }
/// Lane-wise maximum and minimum (for running extremes; NaN handling as maxpd/minpd).
inline Pd2 lane_max(Pd2 a, Pd2 b) { return Pd2(_mm_max_pd(a.v, b.v)); }
inline Pd2 lane_min(Pd2 a, Pd2 b) { return Pd2(_mm_min_pd(a.v, b.v)); }

#else  // no SSE2: the same interface on two plain doubles

struct Pd2 {
  double l[2] = {0.0, 0.0};
  Pd2() = default;
  Pd2(double s) : l{s, s} {}  // NOLINT(google-explicit-constructor)
  Pd2(double lane0, double lane1) : l{lane0, lane1} {}
  double lane0() const { return l[0]; }
  double lane1() const { return l[1]; }
  static Pd2 gather(const double* a, const double* b) { return {*a, *b}; }
  void scatter(double* a, double* b) const { *a = l[0], *b = l[1]; }
  static Pd2 load(const double* p) { return {p[0], p[1]}; }
  void store(double* p) const { p[0] = l[0], p[1] = l[1]; }
  Pd2& operator+=(Pd2 o) { return l[0] += o.l[0], l[1] += o.l[1], *this; }
  Pd2& operator-=(Pd2 o) { return l[0] -= o.l[0], l[1] -= o.l[1], *this; }
  Pd2& operator*=(Pd2 o) { return l[0] *= o.l[0], l[1] *= o.l[1], *this; }
  Pd2& operator/=(Pd2 o) { return l[0] /= o.l[0], l[1] /= o.l[1], *this; }
};
struct Mask2 {
  bool b[2] = {false, false};
};
inline Pd2 operator+(Pd2 a, Pd2 b) { return a += b; }
inline Pd2 operator-(Pd2 a, Pd2 b) { return a -= b; }
inline Pd2 operator*(Pd2 a, Pd2 b) { return a *= b; }
inline Pd2 operator/(Pd2 a, Pd2 b) { return a /= b; }
inline Pd2 operator-(Pd2 a) { return {-a.l[0], -a.l[1]}; }
inline Mask2 operator<(Pd2 a, Pd2 b) { return {{a.l[0] < b.l[0], a.l[1] < b.l[1]}}; }
inline Mask2 operator>(Pd2 a, Pd2 b) { return {{a.l[0] > b.l[0], a.l[1] > b.l[1]}}; }
inline Mask2 operator!=(Pd2 a, Pd2 b) { return {{a.l[0] != b.l[0], a.l[1] != b.l[1]}}; }
inline Mask2 operator&(Mask2 a, Mask2 b) { return {{a.b[0] && b.b[0], a.b[1] && b.b[1]}}; }
inline bool any(Mask2 a) { return a.b[0] || a.b[1]; }
inline Pd2 select(Mask2 m, Pd2 t, Pd2 f) {
  return {m.b[0] ? t.l[0] : f.l[0], m.b[1] ? t.l[1] : f.l[1]};
}
inline Pd2 lane_sqrt(Pd2 a) { return {std::sqrt(a.l[0]), std::sqrt(a.l[1])}; }
inline Pd2 lane_abs(Pd2 a) { return {std::fabs(a.l[0]), std::fabs(a.l[1])}; }
inline Pd2 lane_max(Pd2 a, Pd2 b) {
  return {a.l[0] > b.l[0] ? a.l[0] : b.l[0], a.l[1] > b.l[1] ? a.l[1] : b.l[1]};
}
inline Pd2 lane_min(Pd2 a, Pd2 b) {
  return {a.l[0] < b.l[0] ? a.l[0] : b.l[0], a.l[1] < b.l[1] ? a.l[1] : b.l[1]};
}

#endif

/// Scalar forms of the lane operations, so one template serves both. (Named lane_* so that an
/// unqualified call on a double can never convert it to Pd2.)
inline bool any(bool a) { return a; }
inline double lane_sqrt(double a) { return std::sqrt(a); }
inline double lane_abs(double a) { return std::fabs(a); }
inline double select(bool m, double if_true, double if_false) { return m ? if_true : if_false; }

/// Applies a scalar function to each lane (std::pow and the like, which have no packed form).
template <class F>
Pd2 per_lane(Pd2 a, F&& f) {
  return {f(a.lane0()), f(a.lane1())};
}

/// Three Pd2: lane 0 is one 3-vector, lane 1 another.
struct Vec3x2 {
  Pd2 x, y, z;
  Vec3x2() = default;
  Vec3x2(Pd2 ax, Pd2 ay, Pd2 az) : x(ax), y(ay), z(az) {}
  /// Lane 0 from *a, lane 1 from *b.
  static Vec3x2 gather(const Vec3& a, const Vec3& b) {
    return {Pd2::gather(&a.x, &b.x), Pd2::gather(&a.y, &b.y), Pd2::gather(&a.z, &b.z)};
  }
  /// From three consecutive doubles at each of a and b (history storage).
  static Vec3x2 gather3(const double* a, const double* b) {
    return {Pd2::gather(a, b), Pd2::gather(a + 1, b + 1), Pd2::gather(a + 2, b + 2)};
  }
  void scatter3(double* a, double* b) const {
    x.scatter(a, b);
    y.scatter(a + 1, b + 1);
    z.scatter(a + 2, b + 2);
  }
  Vec3 lane0() const { return {x.lane0(), y.lane0(), z.lane0()}; }
  Vec3 lane1() const { return {x.lane1(), y.lane1(), z.lane1()}; }
  Vec3x2& operator+=(const Vec3x2& o) {
    x += o.x, y += o.y, z += o.z;
    return *this;
  }
  Vec3x2& operator-=(const Vec3x2& o) {
    x -= o.x, y -= o.y, z -= o.z;
    return *this;
  }
  Vec3x2& operator*=(Pd2 s) {
    x *= s, y *= s, z *= s;
    return *this;
  }
};

inline Vec3x2 operator+(Vec3x2 a, const Vec3x2& b) { return a += b; }
inline Vec3x2 operator-(Vec3x2 a, const Vec3x2& b) { return a -= b; }
inline Vec3x2 operator-(const Vec3x2& a) { return {-a.x, -a.y, -a.z}; }
inline Vec3x2 operator*(Vec3x2 a, Pd2 s) { return a *= s; }
inline Vec3x2 operator*(Pd2 s, Vec3x2 a) { return a *= s; }
inline Vec3x2 operator/(const Vec3x2& a, Pd2 s) { return {a.x / s, a.y / s, a.z / s}; }
inline Pd2 dot(const Vec3x2& a, const Vec3x2& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline Vec3x2 cross(const Vec3x2& a, const Vec3x2& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline Pd2 norm2(const Vec3x2& a) { return dot(a, a); }
inline Pd2 norm(const Vec3x2& a) { return lane_sqrt(norm2(a)); }
inline Vec3x2 select(Mask2 m, const Vec3x2& t, const Vec3x2& f) {
  return {select(m, t.x, f.x), select(m, t.y, f.y), select(m, t.z, f.z)};
}
inline Vec3 select(bool m, const Vec3& t, const Vec3& f) { return m ? t : f; }

/// The vector type that goes with a number type: Vec3 for double, Vec3x2 for Pd2.
template <class D>
struct LaneVec;
template <>
struct LaneVec<double> {
  using type = Vec3;
};
template <>
struct LaneVec<Pd2> {
  using type = Vec3x2;
};
template <class D>
using Vec3Of = typename LaneVec<D>::type;

}  // namespace servodem
