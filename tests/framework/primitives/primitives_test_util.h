#pragma once

// Small helpers shared by the primitive blocks' tests.

#include <bit>
#include <cstdint>
#include <cstdlib>
#include <initializer_list>
#include <string>

#include <Eigen/Core>
#include <gtest/gtest.h>

namespace rled::test {

/// V({1, 2, 3}): a VectorXd literal.
inline Eigen::VectorXd V(std::initializer_list<double> values) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(values.size()));
  Eigen::Index i = 0;
  for (double x : values) v[i++] = x;
  return v;
}

/// Same bits (so -0.0 != 0.0 and NaN == NaN of the same payload): what "full
/// precision" and "exactly at k·period" mean.
inline bool SameBits(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }

/// A file path in the test's scratch directory (RLED_TEST_TMPDIR, set by
/// rled_add_test; gtest's TempDir() otherwise).
inline std::string TempPath(const std::string& file) {
  const char* dir = std::getenv("RLED_TEST_TMPDIR");
  std::string base = dir != nullptr ? std::string(dir) : ::testing::TempDir();
  if (!base.empty() && base.back() != '/') base += '/';
  return base + file;
}

}  // namespace rled::test
