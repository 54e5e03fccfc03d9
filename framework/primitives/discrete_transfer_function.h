#pragma once

#include <memory>
#include <string>

#include <Eigen/Core>

#include "rled/framework/primitives/discrete_state_space.h"

namespace rled {

/// The matrices of a DiscreteStateSpace.
struct StateSpaceMatrices {
  Eigen::MatrixXd A, B, C, D;
};

/// A single-input single-output digital filter given by its difference equation
///   a_0 y_j + a_1 y_{j−1} + … + a_n y_{j−n} = b_0 u_j + b_1 u_{j−1} + … + b_m u_{j−m},
/// i.e. H(z) = (b_0 + b_1 z^{−1} + … + b_m z^{−m}) / (a_0 + a_1 z^{−1} + … + a_n z^{−n}),
/// realized in controllable canonical form. `denominator` = (a_0, …, a_n) with n >= 1 and
/// a_0 ≠ 0; `numerator` = (b_0, …, b_m) with 1 <= m + 1 <= n + 1 (a causal filter); all
/// finite. With the coefficients divided by a_0 and b padded with zeros to n + 1:
///   A = [−a_1 … −a_n; I_{n−1} 0],  B = e_1,  C = (b_i − b_0 a_i)_{i=1..n},  D = b_0,
/// the state being (w_{j−1}, …, w_{j−n}) with w_j = u_j − a_1 w_{j−1} − … − a_n w_{j−n}
/// and y_j = b_0 w_j + … + b_n w_{j−n}. So b_0 = 0 (a strictly proper filter) gives D = 0
/// and a block that breaks algebraic loops. `name` only names the filter in errors.
StateSpaceMatrices DiscreteTransferFunctionRealization(const std::string& name,
                                                       const Eigen::Ref<const Eigen::VectorXd>& numerator,
                                                       const Eigen::Ref<const Eigen::VectorXd>& denominator);

/// A DiscreteStateSpace block named `name` realizing that filter, sampled every `period`
/// seconds from `offset`, from the zero state.
std::unique_ptr<DiscreteStateSpace> MakeDiscreteTransferFunction(std::string name,
                                                                 const Eigen::Ref<const Eigen::VectorXd>& numerator,
                                                                 const Eigen::Ref<const Eigen::VectorXd>& denominator,
                                                                 double period, double offset = 0.0);

}  // namespace rled
