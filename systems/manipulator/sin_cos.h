#pragma once
/// sin and cos of one angle together, for the joint rotations of every algorithm.
///
/// For double this is fdlibm's method (Cody–Waite reduction by π/2 in three parts, then
/// the minimax polynomials of __kernel_sin/__kernel_cos), inlined and branch-light: about
/// 1 ulp, like glibc, but several times faster than two library calls, and the trig is
/// most of the cost of FK on a 6-joint arm. Angles beyond ±2²⁰ rad fall back to the
/// library. An AutoDiffScalar over double takes the same sin and cos for its value and
/// its derivatives; other scalar types use their own sin and cos.

#include <cmath>
#include <concepts>
#include <type_traits>
#include <utility>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace rled::manipulator::internal {

inline void SinCosDouble(double x, double& s, double& c) {
  constexpr double kTwoOverPi = 6.36619772367581382433e-01;
  if (!(std::abs(x) < 1048576.0)) {
    s = std::sin(x);
    c = std::cos(x);
    return;
  }
  // π/2 = kPio2_1 + kPio2_2 + kPio2_3, each with few enough bits that k·kPio2_i is exact.
  constexpr double kPio2_1 = 1.57079632673412561417e+00;
  constexpr double kPio2_2 = 6.07710050630396597660e-11;
  constexpr double kPio2_3 = 2.02226624871116645580e-21;
  // Round to nearest by the 1.5·2⁵² trick (exact for |x·2/π| < 2⁵¹), not a libm call.
  constexpr double kRound = 6755399441055744.0;
  const double k = (x * kTwoOverPi + kRound) - kRound;
  const double r = ((x - k * kPio2_1) - k * kPio2_2) - k * kPio2_3;  // |r| ≤ π/4 (+ rounding)
  const double z = r * r;
  // fdlibm __kernel_sin and __kernel_cos coefficients.
  constexpr double S1 = -1.66666666666666324348e-01, S2 = 8.33333333332248946124e-03,
                   S3 = -1.98412698298579493134e-04, S4 = 2.75573137070700676789e-06,
                   S5 = -2.50507602534068634195e-08, S6 = 1.58969099521155010221e-10;
  constexpr double C1 = 4.16666666666666019037e-02, C2 = -1.38888888888741095749e-03,
                   C3 = 2.48015872894767294178e-05, C4 = -2.75573143513906633035e-07,
                   C5 = 2.08757232129817482790e-09, C6 = -1.13596475577881948265e-11;
  const double sin_r = r + (r * z) * (S1 + z * (S2 + z * (S3 + z * (S4 + z * (S5 + z * S6)))));
  const double cos_poly = z * (C1 + z * (C2 + z * (C3 + z * (C4 + z * (C5 + z * C6)))));
  const double cos_r = 1.0 - (0.5 * z - z * cos_poly);
  const long quadrant = static_cast<long>(k) & 3;
  switch (quadrant) {
    case 0: s = sin_r; c = cos_r; break;
    case 1: s = cos_r; c = -sin_r; break;
    case 2: s = -sin_r; c = -cos_r; break;
    default: s = -cos_r; c = sin_r; break;
  }
}

/// An Eigen::AutoDiffScalar over double (detected by its members, so that this header
/// needs no AutoDiff include).
template <class S>
concept AutoDiffOfDouble = requires(const S& x) {
  { x.value() } -> std::convertible_to<double>;
  x.derivatives();
  typename S::DerType;
} && std::is_same_v<std::remove_cvref_t<decltype(std::declval<const S&>().value())>, double>;

template <class S>
inline void SinCos(const S& x, S& s, S& c) {
  if constexpr (std::is_same_v<S, double>) {
    SinCosDouble(x, s, c);
  } else if constexpr (AutoDiffOfDouble<S>) {
    // One SinCosDouble for both and both derivatives, where AutoDiff's own sin and cos
    // make four library calls: (sin x)' = cos x · x', (cos x)' = −sin x · x'.
    double sine, cosine;
    SinCosDouble(x.value(), sine, cosine);
    const typename S::DerType ds = x.derivatives() * cosine;
    const typename S::DerType dc = x.derivatives() * (-sine);
    s = S(sine, ds);
    c = S(cosine, dc);
  } else {
    using std::cos;
    using std::sin;
    s = sin(x);
    c = cos(x);
  }
}

#if defined(__SSE2__)
/// SinCosDouble of x[0] and x[1] at once in the two lanes of an SSE2 register (part of
/// x86-64's baseline): the same operations in the same order, so bit for bit the same
/// results, with the quadrant chosen by masks instead of a switch. |x| < 2²⁰ only.
inline void SinCos2Sse2(const double* x, double* s, double* c) {
  const __m128d xv = _mm_loadu_pd(x);
  const __m128d round = _mm_set1_pd(6755399441055744.0);
  const __m128d shifted = _mm_add_pd(_mm_mul_pd(xv, _mm_set1_pd(6.36619772367581382433e-01)), round);
  const __m128d k = _mm_sub_pd(shifted, round);
  __m128d r = _mm_sub_pd(xv, _mm_mul_pd(k, _mm_set1_pd(1.57079632673412561417e+00)));
  r = _mm_sub_pd(r, _mm_mul_pd(k, _mm_set1_pd(6.07710050630396597660e-11)));
  r = _mm_sub_pd(r, _mm_mul_pd(k, _mm_set1_pd(2.02226624871116645580e-21)));
  const __m128d z = _mm_mul_pd(r, r);
  auto horner = [&z](__m128d acc, double coefficient) {
    return _mm_add_pd(_mm_set1_pd(coefficient), _mm_mul_pd(z, acc));
  };
  // S1 + z (S2 + z (S3 + z (S4 + z (S5 + z S6)))), and the same for C1..C6.
  __m128d sin_poly = _mm_add_pd(_mm_set1_pd(-2.50507602534068634195e-08),
                                _mm_mul_pd(z, _mm_set1_pd(1.58969099521155010221e-10)));
  sin_poly = horner(sin_poly, 2.75573137070700676789e-06);
  sin_poly = horner(sin_poly, -1.98412698298579493134e-04);
  sin_poly = horner(sin_poly, 8.33333333332248946124e-03);
  sin_poly = horner(sin_poly, -1.66666666666666324348e-01);
  const __m128d sin_r = _mm_add_pd(r, _mm_mul_pd(_mm_mul_pd(r, z), sin_poly));
  __m128d cos_poly = _mm_add_pd(_mm_set1_pd(2.08757232129817482790e-09),
                                _mm_mul_pd(z, _mm_set1_pd(-1.13596475577881948265e-11)));
  cos_poly = horner(cos_poly, -2.75573143513906633035e-07);
  cos_poly = horner(cos_poly, 2.48015872894767294178e-05);
  cos_poly = horner(cos_poly, -1.38888888888741095749e-03);
  cos_poly = horner(cos_poly, 4.16666666666666019037e-02);
  cos_poly = _mm_mul_pd(z, cos_poly);
  const __m128d cos_r =
      _mm_sub_pd(_mm_set1_pd(1.0), _mm_sub_pd(_mm_mul_pd(_mm_set1_pd(0.5), z), _mm_mul_pd(z, cos_poly)));
  // The low bits of `shifted` are k: bit 0 swaps sin and cos, bit 1 negates sin, and
  // bit 1 of k + 1 negates cos (quadrants 0..3: (s, c), (c, −s), (−s, −c), (−c, s)).
  const __m128i bits = _mm_castpd_si128(shifted);
  const __m128i one = _mm_set1_epi64x(1), two = _mm_set1_epi64x(2);
  const __m128d swap = _mm_castsi128_pd(_mm_sub_epi64(_mm_setzero_si128(), _mm_and_si128(bits, one)));
  const __m128d s_abs = _mm_or_pd(_mm_and_pd(swap, cos_r), _mm_andnot_pd(swap, sin_r));
  const __m128d c_abs = _mm_or_pd(_mm_and_pd(swap, sin_r), _mm_andnot_pd(swap, cos_r));
  const __m128d s_sign = _mm_castsi128_pd(_mm_slli_epi64(_mm_and_si128(bits, two), 62));
  const __m128d c_sign = _mm_castsi128_pd(_mm_slli_epi64(_mm_and_si128(_mm_add_epi64(bits, one), two), 62));
  _mm_storeu_pd(s, _mm_xor_pd(s_abs, s_sign));
  _mm_storeu_pd(c, _mm_xor_pd(c_abs, c_sign));
}
#endif

/// s[i], c[i] = sin, cos of x[i] for i < n: SinCos, two angles at a time with SSE2.
template <class S>
inline void SinCosArray(const S* x, int n, S* s, S* c) {
  int i = 0;
#if defined(__SSE2__)
  if constexpr (std::is_same_v<S, double>) {
    for (; i + 1 < n; i += 2) {
      if (std::abs(x[i]) < 1048576.0 && std::abs(x[i + 1]) < 1048576.0) {
        SinCos2Sse2(x + i, s + i, c + i);
      } else {
        SinCosDouble(x[i], s[i], c[i]);
        SinCosDouble(x[i + 1], s[i + 1], c[i + 1]);
      }
    }
  }
#endif
  for (; i < n; ++i) SinCos(x[i], s[i], c[i]);
}

}  // namespace rled::manipulator::internal
