#pragma once
// Two doubles computed side by side (one SSE2 register), for kernels that evaluate two
// independent contacts at once. Every operation is the IEEE operation of each lane, so a lane
// gives the same bits as the scalar code written the same way: add, multiply, divide and
// square root are correctly rounded in packed form too, and nothing here contracts to FMA.
// Comparisons give a lane mask; `select` picks per lane without a branch.
//
// The kernels are written once as templates over the number type D (double, Pd2 or Pd4) with
// the overloads below, so the scalar (walls, meshes) and the lane (pairs) evaluations cannot
// drift apart. Pd4 (four lanes, one AVX register) exists only where the compiler targets AVX2:
// the pair kernel is built a second time for it (pair/pair_kernel_avx2.cpp) and chosen at run
// time. Everything here sits in an inline namespace named after the target, so the AVX2 build's
// copies of these inline functions never stand in for the portable ones at link time.

#include <cmath>
#include <cstdint>
#include <cstring>
#include <type_traits>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif
#if defined(__AVX2__)
#include <immintrin.h>
#endif

#include "util/vec3.h"

#if defined(__AVX2__)
#define SERVODEM_ISA isa_avx2
#else
#define SERVODEM_ISA isa_portable
#endif

namespace servodem {
inline namespace SERVODEM_ISA {

#if defined(__SSE2__)

/// Two doubles, lane 0 and lane 1.
struct Pd2 {
  __m128d v;
  Pd2() : v(_mm_setzero_pd()) {}
  explicit Pd2(__m128d r) : v(r) {}
  /// Both lanes `s` (so that `2.0 * x` reads as in the scalar code).
  Pd2(double s) : v(_mm_set1_pd(s)) {}  // NOLINT(google-explicit-constructor)
  Pd2(double lane0, double lane1) : v(_mm_set_pd(lane1, lane0)) {}
  static constexpr int width = 2;
  double lane0() const { return _mm_cvtsd_f64(v); }
  double lane1() const { return _mm_cvtsd_f64(_mm_unpackhi_pd(v, v)); }
  /// Lane l is f(l).
  template <class F>
  static Pd2 from(F&& f) {
    return Pd2(f(0), f(1));
  }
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
  static constexpr int width = 2;
  template <class F>
  static Pd2 from(F&& f) {
    return Pd2(f(0), f(1));
  }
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

#if defined(__AVX2__)

/// Four doubles, lanes 0..3 (one AVX register); the same operations as Pd2, lane by lane.
struct Pd4 {
  __m256d v;
  Pd4() : v(_mm256_setzero_pd()) {}
  explicit Pd4(__m256d r) : v(r) {}
  Pd4(double s) : v(_mm256_set1_pd(s)) {}  // NOLINT(google-explicit-constructor)
  Pd4(double l0, double l1, double l2, double l3) : v(_mm256_set_pd(l3, l2, l1, l0)) {}
  static constexpr int width = 4;
  /// Lane l is f(l).
  template <class F>
  static Pd4 from(F&& f) {
    return Pd4(f(0), f(1), f(2), f(3));
  }
  double lane0() const { return _mm256_cvtsd_f64(v); }
  /// Lane 0 from *a, lane 1 from *b, …
  static Pd4 gather(const double* a, const double* b, const double* c, const double* d) {
    const __m128d lo = _mm_loadh_pd(_mm_load_sd(a), b);
    const __m128d hi = _mm_loadh_pd(_mm_load_sd(c), d);
    return Pd4(_mm256_insertf128_pd(_mm256_castpd128_pd256(lo), hi, 1));
  }
  void scatter(double* a, double* b, double* c, double* d) const {
    const __m128d lo = _mm256_castpd256_pd128(v), hi = _mm256_extractf128_pd(v, 1);
    _mm_storel_pd(a, lo);
    _mm_storeh_pd(b, lo);
    _mm_storel_pd(c, hi);
    _mm_storeh_pd(d, hi);
  }
  /// Four consecutive doubles (p need not be aligned).
  static Pd4 load(const double* p) { return Pd4(_mm256_loadu_pd(p)); }
  void store(double* p) const { _mm256_storeu_pd(p, v); }

  Pd4& operator+=(Pd4 o) { return v = _mm256_add_pd(v, o.v), *this; }
  Pd4& operator-=(Pd4 o) { return v = _mm256_sub_pd(v, o.v), *this; }
  Pd4& operator*=(Pd4 o) { return v = _mm256_mul_pd(v, o.v), *this; }
  Pd4& operator/=(Pd4 o) { return v = _mm256_div_pd(v, o.v), *this; }
};

struct Mask4 {
  __m256d m;
};

// The predicates of the SSE2 forms: ordered less/greater, unordered-or-unequal.
inline Pd4 operator+(Pd4 a, Pd4 b) { return Pd4(_mm256_add_pd(a.v, b.v)); }
inline Pd4 operator-(Pd4 a, Pd4 b) { return Pd4(_mm256_sub_pd(a.v, b.v)); }
inline Pd4 operator*(Pd4 a, Pd4 b) { return Pd4(_mm256_mul_pd(a.v, b.v)); }
inline Pd4 operator/(Pd4 a, Pd4 b) { return Pd4(_mm256_div_pd(a.v, b.v)); }
inline Pd4 operator-(Pd4 a) { return Pd4(_mm256_xor_pd(a.v, _mm256_set1_pd(-0.0))); }
inline Mask4 operator<(Pd4 a, Pd4 b) { return {_mm256_cmp_pd(a.v, b.v, _CMP_LT_OS)}; }
inline Mask4 operator>(Pd4 a, Pd4 b) { return {_mm256_cmp_pd(a.v, b.v, _CMP_GT_OS)}; }
inline Mask4 operator!=(Pd4 a, Pd4 b) { return {_mm256_cmp_pd(a.v, b.v, _CMP_NEQ_UQ)}; }
inline Mask4 operator&(Mask4 a, Mask4 b) { return {_mm256_and_pd(a.m, b.m)}; }
inline bool any(Mask4 a) { return _mm256_movemask_pd(a.m) != 0; }
inline Pd4 select(Mask4 m, Pd4 if_true, Pd4 if_false) {
  return Pd4(_mm256_or_pd(_mm256_and_pd(m.m, if_true.v), _mm256_andnot_pd(m.m, if_false.v)));
}
inline Pd4 lane_sqrt(Pd4 a) { return Pd4(_mm256_sqrt_pd(a.v)); }
inline Pd4 lane_abs(Pd4 a) { return Pd4(_mm256_andnot_pd(_mm256_set1_pd(-0.0), a.v)); }
inline Pd4 lane_max(Pd4 a, Pd4 b) { return Pd4(_mm256_max_pd(a.v, b.v)); }
inline Pd4 lane_min(Pd4 a, Pd4 b) { return Pd4(_mm256_min_pd(a.v, b.v)); }
/// Lane l of a (l < 4).
inline double lane_at(Pd4 a, int l) {
  alignas(32) double t[4];
  _mm256_store_pd(t, a.v);
  return t[l];
}

#endif

/// Scalar forms of the lane operations, so one template serves both. (Named lane_* so that an
/// unqualified call on a double can never convert it to Pd2.)
inline bool any(bool a) { return a; }
inline double lane_sqrt(double a) { return std::sqrt(a); }
inline double lane_abs(double a) { return std::fabs(a); }
inline double select(bool m, double if_true, double if_false) { return m ? if_true : if_false; }

/// Lane l of a (l < 2).
inline double lane_at(Pd2 a, int l) { return l == 0 ? a.lane0() : a.lane1(); }

/// Applies a scalar function to each lane (std::pow and the like, which have no packed form).
template <class P, class F>
requires(P::width > 1) P per_lane(P a, F&& f) {
  return P::from([&](int l) { return f(lane_at(a, l)); });
}

/// Three lane values P (Pd2 or Pd4): lane l of x, y and z is one 3-vector.
template <class P>
struct Vec3Lanes {
  P x, y, z;
  Vec3Lanes() = default;
  Vec3Lanes(P ax, P ay, P az) : x(ax), y(ay), z(az) {}
  /// Lane l from the l-th vector.
  template <class... V>
  static Vec3Lanes gather(const V&... v) {
    return {P::gather(&v.x...), P::gather(&v.y...), P::gather(&v.z...)};
  }
  /// From three consecutive doubles at each address (history storage), lane l from the l-th.
  template <class... D>
  static Vec3Lanes gather3(const D*... a) {
    return {P::gather(a...), P::gather((a + 1)...), P::gather((a + 2)...)};
  }
  template <class... D>
  void scatter3(D*... a) const {
    x.scatter(a...);
    y.scatter((a + 1)...);
    z.scatter((a + 2)...);
  }
  /// Lane l as a Vec3.
  Vec3 lane(int l) const { return {lane_at(x, l), lane_at(y, l), lane_at(z, l)}; }
  Vec3 lane0() const { return {x.lane0(), y.lane0(), z.lane0()}; }
  Vec3 lane1() const { return lane(1); }
  Vec3Lanes& operator+=(const Vec3Lanes& o) {
    x += o.x, y += o.y, z += o.z;
    return *this;
  }
  Vec3Lanes& operator-=(const Vec3Lanes& o) {
    x -= o.x, y -= o.y, z -= o.z;
    return *this;
  }
  Vec3Lanes& operator*=(P s) {
    x *= s, y *= s, z *= s;
    return *this;
  }
};

/// Two contacts' 3-vectors (SSE2).
using Vec3x2 = Vec3Lanes<Pd2>;

// The scalar factor is not deduced (std::type_identity_t), so that `2.0 * v` converts 2.0.
template <class P>
inline Vec3Lanes<P> operator+(Vec3Lanes<P> a, const Vec3Lanes<P>& b) {
  return a += b;
}
template <class P>
inline Vec3Lanes<P> operator-(Vec3Lanes<P> a, const Vec3Lanes<P>& b) {
  return a -= b;
}
template <class P>
inline Vec3Lanes<P> operator-(const Vec3Lanes<P>& a) {
  return {-a.x, -a.y, -a.z};
}
template <class P>
inline Vec3Lanes<P> operator*(Vec3Lanes<P> a, std::type_identity_t<P> s) {
  return a *= s;
}
template <class P>
inline Vec3Lanes<P> operator*(std::type_identity_t<P> s, Vec3Lanes<P> a) {
  return a *= s;
}
template <class P>
inline Vec3Lanes<P> operator/(const Vec3Lanes<P>& a, std::type_identity_t<P> s) {
  return {a.x / s, a.y / s, a.z / s};
}
template <class P>
inline P dot(const Vec3Lanes<P>& a, const Vec3Lanes<P>& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
template <class P>
inline Vec3Lanes<P> cross(const Vec3Lanes<P>& a, const Vec3Lanes<P>& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
template <class P>
inline P norm2(const Vec3Lanes<P>& a) {
  return dot(a, a);
}
template <class P>
inline P norm(const Vec3Lanes<P>& a) {
  return lane_sqrt(norm2(a));
}
template <class P, class M>
inline Vec3Lanes<P> select(M m, const Vec3Lanes<P>& t, const Vec3Lanes<P>& f) {
  return {select(m, t.x, f.x), select(m, t.y, f.y), select(m, t.z, f.z)};
}
inline Vec3 select(bool m, const Vec3& t, const Vec3& f) { return m ? t : f; }

/// The vector type that goes with a number type: Vec3 for double, Vec3Lanes<P> for lanes.
template <class D>
struct LaneVec {
  using type = Vec3Lanes<D>;
};
template <>
struct LaneVec<double> {
  using type = Vec3;
};
template <class D>
using Vec3Of = typename LaneVec<D>::type;

}  // namespace SERVODEM_ISA
}  // namespace servodem
