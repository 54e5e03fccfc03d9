#pragma once
/// sin and cos of one angle together, for the joint rotations of every algorithm.
///
/// For double this is fdlibm's method (Cody–Waite reduction by π/2 in three parts, then
/// the minimax polynomials of __kernel_sin/__kernel_cos), inlined and branch-light: about
/// 1 ulp, like glibc, but several times faster than two library calls, and the trig is
/// most of the cost of FK on a 6-joint arm. Angles beyond ±2²⁰ rad fall back to the
/// library. Other scalar types (AutoDiffScalar) use their own sin and cos.

#include <cmath>
#include <type_traits>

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

template <class S>
inline void SinCos(const S& x, S& s, S& c) {
  if constexpr (std::is_same_v<S, double>) {
    SinCosDouble(x, s, c);
  } else {
    using std::cos;
    using std::sin;
    s = sin(x);
    c = cos(x);
  }
}

}  // namespace rled::manipulator::internal
