#include "rled/systems/disturbances/band_limited_noise_source.h"

#include <cmath>
#include <complex>
#include <limits>
#include <memory>
#include <numbers>
#include <random>
#include <stdexcept>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "rled/tests/support/allocation_counter.h"

namespace rled::disturbances {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

constexpr double kTwoPi = 2.0 * std::numbers::pi;

BandLimitedNoiseOptions Options(std::uint64_t seed) {
  BandLimitedNoiseOptions o;
  o.rms = Eigen::Vector3d(1.0, 0.5, 2.0);
  o.f_min_hz = 2.0;
  o.f_max_hz = 8.0;
  o.num_components = 64;
  o.seed = seed;
  return o;
}

// y (or ẏ) sampled at t_k = k dt, k < n: one row per sample.
Eigen::MatrixXd Sample(const BandLimitedNoiseSource& source, int port, double dt, int n) {
  auto context = source.CreateDefaultContext();
  Eigen::MatrixXd samples(n, source.size());
  Eigen::VectorXd y(source.size());
  for (int k = 0; k < n; ++k) {
    context->SetTime(k * dt);
    source.get_output_port(port).Calc(*context, y);
    samples.row(k) = y.transpose();
  }
  return samples;
}

Eigen::VectorXd ColumnRms(const Eigen::MatrixXd& samples) {
  return (samples.colwise().squaredNorm() / static_cast<double>(samples.rows())).cwiseSqrt().transpose();
}

TEST(BandLimitedNoiseSource, PortsAndNoFeedthrough) {
  const BandLimitedNoiseSource noise("noise", Options(1));
  EXPECT_EQ(noise.num_input_ports(), 0);
  ASSERT_EQ(noise.num_output_ports(), 2);
  EXPECT_EQ(noise.get_output_port(0).get_name(), "y");
  EXPECT_EQ(noise.get_output_port(1).get_name(), "ydot");
  EXPECT_EQ(noise.get_value_output_port().size(), 3);
  EXPECT_EQ(noise.get_derivative_output_port().size(), 3);
  EXPECT_EQ(noise.num_continuous_states(), 0);
  EXPECT_EQ(noise.size(), 3);
}

TEST(BandLimitedNoiseSource, SameSeedSameSignalOtherSeedOtherSignal) {
  const BandLimitedNoiseSource a("a", Options(42)), b("b", Options(42)), c("c", Options(43));
  const Eigen::MatrixXd ya = Sample(a, 0, 0.013, 500), yb = Sample(b, 0, 0.013, 500), yc = Sample(c, 0, 0.013, 500);
  EXPECT_EQ(ya, yb);  // bit for bit
  EXPECT_EQ(Sample(a, 1, 0.013, 100), Sample(b, 1, 0.013, 100));
  EXPECT_EQ(a.angular_frequencies(), b.angular_frequencies());
  EXPECT_EQ(a.phases(), b.phases());
  // Another seed: a different signal (compared by its RMS difference, not one sample).
  EXPECT_GT(ColumnRms(ya - yc).minCoeff(), 0.3 * a.rms().minCoeff());
  // The channels are independent draws, not copies of one another.
  EXPECT_GT(ColumnRms(ya.col(0) / 1.0 - ya.col(1) / 0.5)[0], 0.3);
}

TEST(BandLimitedNoiseSource, TheDrawIsPinnedToTheStandardGenerator) {
  // The first draws are specified bit for bit by mt19937_64 and the (x >> 11)·2⁻⁵³
  // uniform: these values must not change with the compiler or the standard library.
  const BandLimitedNoiseSource noise("noise", Options(42));
  std::mt19937_64 generator(42);
  const double u0 = static_cast<double>(generator() >> 11) * 0x1.0p-53;
  const double u1 = static_cast<double>(generator() >> 11) * 0x1.0p-53;
  EXPECT_EQ(u0, 0.75515553295453897);  // golden: 17 digits read back exactly
  EXPECT_EQ(u1, 0.63903139385469743);
  EXPECT_EQ(noise.angular_frequencies()(0, 0), kTwoPi * (2.0 + u0 * 6.0 / 64));
  EXPECT_EQ(noise.phases()(0, 0), kTwoPi * u1);
}

TEST(BandLimitedNoiseSource, OneFrequencyPerSubBandAndEqualAmplitudes) {
  const BandLimitedNoiseSource noise("noise", Options(7));
  const Eigen::MatrixXd& w = noise.angular_frequencies();
  ASSERT_EQ(w.rows(), 64);
  ASSERT_EQ(w.cols(), 3);
  const double df = 6.0 / 64;
  for (int k = 0; k < 3; ++k) {
    for (int j = 0; j < 64; ++j) {
      const double f = w(j, k) / kTwoPi;
      EXPECT_GE(f, 2.0 + j * df - 1e-12);
      EXPECT_LT(f, 2.0 + (j + 1) * df + 1e-12);
      EXPECT_GE(noise.phases()(j, k), 0.0);
      EXPECT_LT(noise.phases()(j, k), kTwoPi);
    }
  }
  for (int k = 0; k < 3; ++k) EXPECT_DOUBLE_EQ(noise.component_amplitudes()[k], noise.rms()[k] * std::sqrt(2.0 / 64));
}

TEST(BandLimitedNoiseSource, RmsOverALongWindowIsTheRequestedOne) {
  const BandLimitedNoiseSource noise("noise", Options(2024));
  // 400 s sampled at 50 Hz (above Nyquist for 8 Hz; an RMS needs no more).
  const Eigen::VectorXd rms = ColumnRms(Sample(noise, 0, 0.02, 20000));
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(rms[k] / noise.rms()[k], 1.0, 0.03) << "channel " << k;
  // And its mean is close to 0 (no DC: f_min > 0).
  const Eigen::MatrixXd y = Sample(noise, 0, 0.02, 20000);
  for (int k = 0; k < 3; ++k) EXPECT_LT(std::abs(y.col(k).mean()), 0.03 * noise.rms()[k]);
}

TEST(BandLimitedNoiseSource, DerivativeRmsIsBoundedByTheBand) {
  // Content in [f_min, f_max] means 2π f_min·rms ≤ rms(ẏ) ≤ 2π f_max·rms.
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const BandLimitedNoiseSource noise("noise", Options(seed));
    const Eigen::VectorXd sampled = ColumnRms(Sample(noise, 1, 0.01, 40000));
    for (int k = 0; k < 3; ++k) {
      const double rms = noise.rms()[k];
      EXPECT_GT(noise.derivative_rms()[k], kTwoPi * 2.0 * rms);
      EXPECT_LT(noise.derivative_rms()[k], kTwoPi * 8.0 * rms);
      EXPECT_NEAR(sampled[k] / noise.derivative_rms()[k], 1.0, 0.03) << "seed " << seed << " channel " << k;
      EXPECT_LT(sampled[k], kTwoPi * 8.0 * rms);
      EXPECT_GT(sampled[k], kTwoPi * 2.0 * rms);
    }
  }
}

TEST(BandLimitedNoiseSource, SpectrumLiesInTheBand) {
  // A Hann-windowed DFT of 4096 samples at 32 Hz (resolution 1/128 Hz): the energy
  // outside [f_min − 0.25, f_max + 0.25] Hz is leakage only.
  const BandLimitedNoiseSource noise("noise", Options(5));
  const int n = 4096;
  const double fs = 32.0;
  const Eigen::MatrixXd y = Sample(noise, 0, 1.0 / fs, n);
  std::vector<double> window(n);
  for (int k = 0; k < n; ++k) window[k] = 0.5 * (1.0 - std::cos(kTwoPi * k / n));
  for (int channel = 0; channel < 3; ++channel) {
    double in_band = 0.0, out_of_band = 0.0;
    for (int bin = 0; bin <= n / 2; ++bin) {
      const double f = bin * fs / n;
      // Rotating phasor: e^{−2πi bin k/n} by recurrence, re-normalized from cos/sin
      // every 256 samples to keep the rounding small.
      std::complex<double> sum = 0.0;
      const std::complex<double> step = std::polar(1.0, -kTwoPi * bin / n);
      std::complex<double> phasor = 1.0;
      for (int k = 0; k < n; ++k) {
        if (k % 256 == 0) phasor = std::polar(1.0, -kTwoPi * static_cast<double>(bin) * k / n);
        sum += window[k] * y(k, channel) * phasor;
        phasor *= step;
      }
      const double power = std::norm(sum);
      (f >= 1.75 && f <= 8.25 ? in_band : out_of_band) += power;
    }
    EXPECT_LT(out_of_band / (in_band + out_of_band), 1e-6) << "channel " << channel;
  }
}

TEST(BandLimitedNoiseSource, DerivativeMatchesCentralDifferences) {
  const BandLimitedNoiseSource noise("noise", Options(9));
  auto context = noise.CreateDefaultContext();
  const double h = 1e-6;
  for (double t : {0.0, 0.37, 5.0, 8.0}) {
    context->SetTime(t + h);
    const Eigen::VectorXd plus = noise.get_value_output_port().Eval(*context);
    context->SetTime(t - h);
    const Eigen::VectorXd minus = noise.get_value_output_port().Eval(*context);
    context->SetTime(t);
    const Eigen::VectorXd ydot = noise.get_derivative_output_port().Eval(*context);
    const Eigen::VectorXd fd = (plus - minus) / (2 * h);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(fd[k], ydot[k], 1e-6 * noise.derivative_rms()[k]) << "t = " << t;
  }
}

TEST(BandLimitedNoiseSource, CalcsAllocateNothing) {
  const BandLimitedNoiseSource noise("noise", Options(3));
  auto context = noise.CreateDefaultContext();
  context->SetTime(1.25);
  Eigen::VectorXd y(3), ydot(3);
  // Eigen allocates with malloc, which the counter sees with glibc and no sanitizer.
  testing::ScopedAllocationCount allocations;
  noise.get_value_output_port().Calc(*context, y);
  noise.get_derivative_output_port().Calc(*context, ydot);
  EXPECT_EQ(allocations.count(), 0u);
}

TEST(BandLimitedNoiseSource, ZeroRmsIsSilence) {
  BandLimitedNoiseOptions o = Options(1);
  o.rms = Eigen::VectorXd::Zero(2);
  const BandLimitedNoiseSource noise("quiet", o);
  auto context = noise.CreateDefaultContext();
  context->SetTime(3.0);
  EXPECT_EQ(noise.get_value_output_port().Eval(*context), Eigen::VectorXd::Zero(2));
}

TEST(BandLimitedNoiseSource, RejectsBadOptions) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  BandLimitedNoiseOptions o = Options(1);
  o.rms = Eigen::VectorXd();
  EXPECT_THAT([&] { BandLimitedNoiseSource("n", o); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("BandLimitedNoiseSource 'n': rms.size() = 0 must be >= 1")));
  o = Options(1);
  o.rms[1] = -0.1;
  EXPECT_THAT([&] { BandLimitedNoiseSource("n", o); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("'n': rms[1] = -0.1 must be >= 0 and finite")));
  o = Options(1);
  o.f_max_hz = nan;
  EXPECT_THAT([&] { BandLimitedNoiseSource("n", o); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("'n': f_max_hz = nan is not finite")));
  o = Options(1);
  o.f_min_hz = 8.0;
  EXPECT_THAT([&] { BandLimitedNoiseSource("n", o); },
              ThrowsMessage<std::invalid_argument>(
                  HasSubstr("'n': the band must satisfy 0 <= f_min_hz < f_max_hz; got f_min_hz = 8, f_max_hz = 8")));
  o = Options(1);
  o.f_min_hz = -1.0;
  EXPECT_THAT([&] { BandLimitedNoiseSource("n", o); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("the band must satisfy")));
  o = Options(1);
  o.num_components = 0;
  EXPECT_THAT([&] { BandLimitedNoiseSource("n", o); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("'n': num_components = 0 must be >= 1")));
}

}  // namespace
}  // namespace rled::disturbances
