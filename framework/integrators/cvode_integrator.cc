#include "rled/framework/integrators/cvode_integrator.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include "rled/framework/context.h"
#include "rled/framework/error.h"
#include "rled/framework/integrators/integrator_util.h"
#include "rled/framework/system.h"

namespace rled {
namespace {

// Room for CVODE's messages, reserved once so that capturing one (a warning in
// the middle of a run) does not allocate.
constexpr std::size_t kMessageCapacity = 1024;

// Copies `text` into `out` within its reserved capacity (truncating), so that
// the error handler never allocates.
void AssignBounded(std::string& out, const char* text) {
  out.clear();
  if (text == nullptr) return;
  out.append(text, std::min(std::strlen(text), out.capacity()));
}

std::string FormatDouble(double value, int precision) {
  std::ostringstream s;
  s.precision(precision);
  s << value;
  return s.str();
}

// CVODE's name for a return flag; the returned C string is malloc'ed by CVODE.
std::string FlagName(int flag) {
  char* name = CVodeGetReturnFlagName(flag);
  std::string result = name != nullptr ? name : "unknown flag";
  std::free(name);
  return result;
}

// CVODE's counters, to sum them over restarts (CVodeReInit zeroes them).
struct Counters {
  long steps = 0;
  long rhs_evaluations = 0;
  long error_test_failures = 0;
  long convergence_failures = 0;
  long nonlinear_iterations = 0;
  long jacobian_evaluations = 0;
  long fd_jacobian_rhs_evaluations = 0;
  long linear_solver_setups = 0;
};

// Indices into IntegratorStatistics::extra, named in DoInitialize().
enum Extra : int {
  kInternalSteps,
  kIntegratorRhsEvaluations,
  kErrorTestFailures,
  kConvergenceFailures,
  kNonlinearIterations,
  kJacobianEvaluations,
  kFdJacobianRhsEvaluations,
  kLinearSolverSetups,
  kLastOrder,
  kLastStepSize,
  kRestarts,
  kEulerBridgeSteps,
  kWarnings,
  kNonFiniteEvaluations,
  kNumExtras
};

// Consecutive internal steps that leave t unchanged (the step has fallen below the
// resolution of t, e.g. against a boundary beyond which f is NaN) before rled gives
// up. CVODE itself only warns ("t + h = t") and would go on to max_num_steps.
constexpr int kMaxStalledSteps = 10;

// CVODE's constant for the smallest finite-difference increment (MIN_INC_MULT in
// cvode_ls.c).
constexpr double kMinIncrementMultiple = 1000.0;

// CvodeOptions::LinearSolver::kRled: a SUNDIALS direct linear solver for CVODE's
// Newton matrix M = I − γJ (a SUNDenseMatrix, column-major with leading dimension n).
// It runs SUNDIALS' own algorithm (denseGETRF/denseGETRS in sundials_dense.c, 6.4:
// right-looking LU with partial pivoting on the largest |entry| of the column, the
// first one on ties; multipliers scaled by 1/pivot) in the same order, so its factors
// and solutions are those of SUNLinSol_Dense, but in place on the matrix's contiguous
// columns with contiguous inner loops that the compiler vectorises, instead of
// through an array of column pointers. The pivots are sized once in
// MakeRledDenseSolver(): setup and solve allocate nothing.
struct RledDenseSolver {
  explicit RledDenseSolver(int n) : n(n), pivots(static_cast<std::size_t>(n)) {}
  sunindextype n;
  std::vector<sunindextype> pivots;
  sunindextype last_flag = SUNLS_SUCCESS;
};

RledDenseSolver* RledContent(SUNLinearSolver s) { return static_cast<RledDenseSolver*>(s->content); }

// x[i] −= Σ_s u[s]·c[s][i] for rows i = first..n−1, the M ≤ 4 terms subtracted one by
// one in the order s = 0, 1, … (each element sees the same operations as with one
// pass per step): one pass over the rows for up to four elimination steps. M is a
// template parameter so that the inner sum is unrolled.
template <int M>
void SubtractStepsOf(const double* const* c, const double* u, sunindextype first, sunindextype n,
                     double* __restrict x) {
  for (sunindextype i = first; i < n; ++i) {
    double xi = x[i];
    for (int s = 0; s < M; ++s) xi -= u[s] * c[s][i];
    x[i] = xi;
  }
}

void SubtractSteps(const double* const* c, const double* u, int m, sunindextype first, sunindextype n,
                   double* __restrict x) {
  switch (m) {
    case 4: return SubtractStepsOf<4>(c, u, first, n, x);
    case 3: return SubtractStepsOf<3>(c, u, first, n, x);
    case 2: return SubtractStepsOf<2>(c, u, first, n, x);
    case 1: return SubtractStepsOf<1>(c, u, first, n, x);
    default: return;
  }
}

// The elimination steps k = 0..k_end−1 of the unit lower L in `a` (L(i,k) = a[k·n + i])
// on the vector x: for each k in increasing order, x[i] −= x[k]·L(i,k) for i = k+1..n−1
// (denseGETRS' forward substitution, and, with kSkipZero, denseGETRF's updates of one
// column, which skip a step whose multiplier x[k] is 0). Four steps at a time: their
// triangle (rows k+1..k+3) first, then one pass over the rows below for the steps that
// are not skipped. Every element takes the same subtractions in the same order as
// step by step, so the bits are the same.
template <bool kSkipZero>
void EliminateInPlace(const double* a, sunindextype n, sunindextype k_end, double* __restrict x) {
  sunindextype k = 0;
  for (; k + 4 <= k_end; k += 4) {
    const double* c[4] = {a + k * n, a + (k + 1) * n, a + (k + 2) * n, a + (k + 3) * n};
    const double u0 = x[k];
    if (!kSkipZero || u0 != 0.0) {
      x[k + 1] -= u0 * c[0][k + 1];
      x[k + 2] -= u0 * c[0][k + 2];
      x[k + 3] -= u0 * c[0][k + 3];
    }
    const double u1 = x[k + 1];
    if (!kSkipZero || u1 != 0.0) {
      x[k + 2] -= u1 * c[1][k + 2];
      x[k + 3] -= u1 * c[1][k + 3];
    }
    const double u2 = x[k + 2];
    if (!kSkipZero || u2 != 0.0) x[k + 3] -= u2 * c[2][k + 3];
    const double u[4] = {u0, u1, u2, x[k + 3]};
    if (!kSkipZero || (u[0] != 0.0 && u[1] != 0.0 && u[2] != 0.0 && u[3] != 0.0)) {
      SubtractSteps(c, u, 4, k + 4, n, x);
    } else {  // only the steps with a nonzero multiplier, still in increasing k
      const double* kept_c[4] = {a, a, a, a};
      double kept_u[4] = {0.0, 0.0, 0.0, 0.0};
      int m = 0;
      for (int s = 0; s < 4; ++s) {
        if (u[s] == 0.0) continue;
        kept_c[m] = c[s];
        kept_u[m++] = u[s];
      }
      SubtractSteps(kept_c, kept_u, m, k + 4, n, x);
    }
  }
  for (; k < k_end; ++k) {
    const double u = x[k];
    if (kSkipZero && u == 0.0) continue;
    const double* __restrict c = a + k * n;
    for (sunindextype i = k + 1; i < n; ++i) x[i] -= u * c[i];
  }
}

// LU of the n×n column-major `a` in place (unit lower L below the diagonal, U on and
// above it), with row k swapped with row pivots[k] at step k. Returns 0, or k + 1
// for a zero pivot at step k (a is then partly factorised), as denseGETRF does.
// Left-looking: column j takes all its updates (steps 0..j−1, in increasing k, each
// skipped when its a(k,j) is 0) at once, then its pivot search, swap and scaling.
// Each element sees denseGETRF's operations in its order: the row swaps are applied
// to all columns at once, as there, and a step's update of an element depends only on
// that element, the multiplier in its row and a(k,j), all final by then. On a zero
// pivot the later columns are brought to denseGETRF's state (updated by the steps
// before) before returning.
sunindextype FactorInPlace(double* a, sunindextype n, sunindextype* pivots) {
  for (sunindextype j = 0; j < n; ++j) {
    double* __restrict col_j = a + j * n;
    EliminateInPlace<true>(a, n, j, col_j);
    sunindextype l = j;
    for (sunindextype i = j + 1; i < n; ++i) {
      if (std::abs(col_j[i]) > std::abs(col_j[l])) l = i;
    }
    pivots[j] = l;
    if (col_j[l] == 0.0) {
      for (sunindextype later = j + 1; later < n; ++later) EliminateInPlace<true>(a, n, j, a + later * n);
      return j + 1;
    }
    if (l != j) {
      for (sunindextype c = 0; c < n; ++c) std::swap(a[c * n + l], a[c * n + j]);
    }
    const double mult = 1.0 / col_j[j];
    for (sunindextype i = j + 1; i < n; ++i) col_j[i] *= mult;
  }
  return 0;
}

// Solves L·U·x = P·b in place on b (denseGETRS). Forward and back substitution four
// steps at a time (EliminateInPlace; the back substitution's blocks likewise: the
// triangle of steps k..k−3 on rows k−1..k−3, then one pass over the rows above), each
// element's operations in denseGETRS' order.
void SolveInPlace(const double* a, sunindextype n, const sunindextype* pivots, double* __restrict b) {
  for (sunindextype k = 0; k < n; ++k) {
    if (pivots[k] != k) std::swap(b[k], b[pivots[k]]);
  }
  EliminateInPlace<false>(a, n, n - 1, b);
  sunindextype k = n - 1;
  for (; k >= 3; k -= 4) {
    const double* __restrict c0 = a + k * n;
    const double* __restrict c1 = c0 - n;
    const double* __restrict c2 = c1 - n;
    const double* __restrict c3 = c2 - n;
    b[k] /= c0[k];
    const double u0 = b[k];
    b[k - 1] -= c0[k - 1] * u0;
    b[k - 2] -= c0[k - 2] * u0;
    b[k - 3] -= c0[k - 3] * u0;
    b[k - 1] /= c1[k - 1];
    const double u1 = b[k - 1];
    b[k - 2] -= c1[k - 2] * u1;
    b[k - 3] -= c1[k - 3] * u1;
    b[k - 2] /= c2[k - 2];
    const double u2 = b[k - 2];
    b[k - 3] -= c2[k - 3] * u2;
    b[k - 3] /= c3[k - 3];
    const double* c[4] = {c0, c1, c2, c3};
    const double u[4] = {u0, u1, u2, b[k - 3]};
    SubtractStepsOf<4>(c, u, 0, k - 3, b);
  }
  for (; k >= 0; --k) {
    const double* __restrict c = a + k * n;
    b[k] /= c[k];
    const double u = b[k];
    for (sunindextype i = 0; i < k; ++i) b[i] -= c[i] * u;
  }
}

// The solver's operations (internal linkage, like CvodeCallbacks' functions).
SUNLinearSolver_Type RledGetType(SUNLinearSolver /*s*/) { return SUNLINEARSOLVER_DIRECT; }
SUNLinearSolver_ID RledGetId(SUNLinearSolver /*s*/) { return SUNLINEARSOLVER_CUSTOM; }
int RledInitialize(SUNLinearSolver s) {
  RledContent(s)->last_flag = SUNLS_SUCCESS;
  return SUNLS_SUCCESS;
}
// Factorises A in place, as SUNLinSol_Dense does: CVODE rebuilds A = I − γJ from its
// saved J before every setup. A zero pivot is a recoverable failure (CVODE retries
// with a smaller step, i.e. a different A); last_flag is then its 1-based index.
int RledSetup(SUNLinearSolver s, SUNMatrix a) {
  RledDenseSolver& solver = *RledContent(s);
  if (a == nullptr || SUNMatGetID(a) != SUNMATRIX_DENSE) return solver.last_flag = SUNLS_ILL_INPUT;
  if (SUNDenseMatrix_Rows(a) != solver.n || SUNDenseMatrix_Columns(a) != solver.n) {
    return solver.last_flag = SUNLS_ILL_INPUT;
  }
  solver.last_flag = FactorInPlace(SUNDenseMatrix_Data(a), solver.n, solver.pivots.data());
  return solver.last_flag == 0 ? SUNLS_SUCCESS : SUNLS_LUFACT_FAIL;
}
int RledSolve(SUNLinearSolver s, SUNMatrix a, N_Vector x, N_Vector b, sunrealtype /*tol*/) {
  RledDenseSolver& solver = *RledContent(s);
  const double* b_data = N_VGetArrayPointer(b);
  double* x_data = N_VGetArrayPointer(x);
  if (a == nullptr || b_data == nullptr || x_data == nullptr) return solver.last_flag = SUNLS_MEM_NULL;
  if (x_data != b_data) std::copy_n(b_data, solver.n, x_data);
  SolveInPlace(SUNDenseMatrix_Data(a), solver.n, solver.pivots.data(), x_data);
  return solver.last_flag = SUNLS_SUCCESS;
}
sunindextype RledLastFlag(SUNLinearSolver s) { return RledContent(s)->last_flag; }
int RledSpace(SUNLinearSolver s, long* real_words, long* integer_words) {
  *real_words = 0;  // the factors overwrite A
  *integer_words = static_cast<long>(RledContent(s)->n);
  return SUNLS_SUCCESS;
}
int RledFree(SUNLinearSolver s) {
  if (s == nullptr) return SUNLS_SUCCESS;
  delete RledContent(s);
  s->content = nullptr;
  SUNLinSolFreeEmpty(s);
  return SUNLS_SUCCESS;
}

// z = a x + b y for CVODE's serial vectors: N_VLinearSum_Serial (SUNDIALS 6.4,
// nvector_serial.c) case for case, so every element is computed by the same
// operations and the result is bit for bit SUNDIALS', but as contiguous loops that the
// compiler vectorises (SUNDIALS' Debian build runs them one element at a time through
// the stack: ~430 instructions per call for n = 19, 6 % of a paper run).
void RledLinearSum(sunrealtype a, N_Vector x, sunrealtype b, N_Vector y, N_Vector z) {
  const sunindextype n = NV_LENGTH_S(x);
  const sunrealtype* xd = NV_DATA_S(x);
  const sunrealtype* yd = NV_DATA_S(y);
  sunrealtype* zd = NV_DATA_S(z);
  constexpr sunrealtype one = 1.0;
  // Plain loops (z may alias x or y: each element is read before it is written): for 19
  // elements Eigen's dynamic-size maps cost more in set-up than the arithmetic.
  // y ← a x + y and x ← b y + x (BLAS axpy), each with its own ±1 cases.
  auto axpy = [n](sunrealtype c, const sunrealtype* from, sunrealtype* to) {
    if (c == one) {
      for (sunindextype i = 0; i < n; ++i) to[i] += from[i];
    } else if (c == -one) {
      for (sunindextype i = 0; i < n; ++i) to[i] -= from[i];
    } else {
      for (sunindextype i = 0; i < n; ++i) to[i] += c * from[i];
    }
  };
  if (b == one && z == y) return axpy(a, xd, zd);
  if (a == one && z == x) return axpy(b, yd, zd);
  if (a == one && b == one) {
    for (sunindextype i = 0; i < n; ++i) zd[i] = xd[i] + yd[i];
  } else if ((a == one && b == -one) || (a == -one && b == one)) {
    if (a == one) {
      for (sunindextype i = 0; i < n; ++i) zd[i] = xd[i] - yd[i];
    } else {
      for (sunindextype i = 0; i < n; ++i) zd[i] = yd[i] - xd[i];
    }
  } else if (a == one || b == one) {  // z = c v1 + v2
    if (a == one) {
      for (sunindextype i = 0; i < n; ++i) zd[i] = b * yd[i] + xd[i];
    } else {
      for (sunindextype i = 0; i < n; ++i) zd[i] = a * xd[i] + yd[i];
    }
  } else if (a == -one || b == -one) {  // z = c v1 − v2
    if (a == -one) {
      for (sunindextype i = 0; i < n; ++i) zd[i] = b * yd[i] - xd[i];
    } else {
      for (sunindextype i = 0; i < n; ++i) zd[i] = a * xd[i] - yd[i];
    }
  } else if (a == b) {
    for (sunindextype i = 0; i < n; ++i) zd[i] = a * (xd[i] + yd[i]);
  } else if (a == -b) {
    for (sunindextype i = 0; i < n; ++i) zd[i] = a * (xd[i] - yd[i]);
  } else {
    for (sunindextype i = 0; i < n; ++i) zd[i] = a * xd[i] + b * yd[i];
  }
}

// z = c x (N_VScale_Serial: z = x, −x or c x, each exactly c x elementwise).
void RledScale(sunrealtype c, N_Vector x, N_Vector z) {
  const Eigen::Index n = NV_LENGTH_S(x);
  Eigen::Map<Eigen::ArrayXd>(NV_DATA_S(z), n) = c * Eigen::Map<const Eigen::ArrayXd>(NV_DATA_S(x), n);
}

// The weighted root-mean-square norm, √(Σ (x_i w_i)² / n), of CVODE's error and
// convergence tests (N_VWrmsNorm_Serial and N_VWSqrSumLocal_Serial): the same sum in the
// same order (sequential, so the same bits), compiled with optimisation (the Debian
// build spills every operand to the stack: ~430 instructions a call for n = 19, 2 % of
// a paper run).
sunrealtype RledWSqrSumLocal(N_Vector x, N_Vector w) {
  const sunindextype n = NV_LENGTH_S(x);
  const sunrealtype* xd = NV_DATA_S(x);
  const sunrealtype* wd = NV_DATA_S(w);
  sunrealtype sum = 0.0;
  for (sunindextype i = 0; i < n; ++i) {
    const sunrealtype product = xd[i] * wd[i];
    sum += product * product;
  }
  return sum;
}
sunrealtype RledWrmsNorm(N_Vector x, N_Vector w) {
  const sunrealtype mean = RledWSqrSumLocal(x, w) / static_cast<sunrealtype>(NV_LENGTH_S(x));
  return mean <= 0.0 ? 0.0 : std::sqrt(mean);  // SUNRsqrt
}
// The elementwise operations of CVODE's error weights, w = 1 / (rtol |y| + atol):
// N_VConst, N_VAbs, N_VInv, N_VAddConst, one operation per element as in SUNDIALS.
void RledConst(sunrealtype c, N_Vector z) {
  Eigen::Map<Eigen::ArrayXd>(NV_DATA_S(z), NV_LENGTH_S(z)).setConstant(c);
}
void RledAbs(N_Vector x, N_Vector z) {
  const Eigen::Index n = NV_LENGTH_S(x);
  Eigen::Map<Eigen::ArrayXd>(NV_DATA_S(z), n) = Eigen::Map<const Eigen::ArrayXd>(NV_DATA_S(x), n).abs();
}
void RledInv(N_Vector x, N_Vector z) {
  const Eigen::Index n = NV_LENGTH_S(x);
  Eigen::Map<Eigen::ArrayXd>(NV_DATA_S(z), n) = 1.0 / Eigen::Map<const Eigen::ArrayXd>(NV_DATA_S(x), n);
}
void RledAddConst(N_Vector x, sunrealtype b, N_Vector z) {
  const Eigen::Index n = NV_LENGTH_S(x);
  Eigen::Map<Eigen::ArrayXd>(NV_DATA_S(z), n) = Eigen::Map<const Eigen::ArrayXd>(NV_DATA_S(x), n) + b;
}

// The fused operations CVODE calls for its prediction and corrections, z = Σ c_i X_i
// (N_VLinearCombination) and Z_i = a_i x + Y_i (N_VScaleAddMulti). Debian's serial
// vectors leave them unset, so SUNDIALS' generic wrappers (unoptimised) call N_VScale and
// N_VLinearSum once per term: these do the same calls' arithmetic, term by term in the
// same order (z = c_0 X_0, then z += c_i X_i; Z_i = a_i x + Y_i), without the wrapper and
// the per-call set-up. Where an output aliases an input that a later term reads, the
// wrappers' sequence of calls is kept as it is.
int RledLinearCombination(int nvec, sunrealtype* c, N_Vector* X, N_Vector z) {
  bool aliased = false;
  for (int i = 1; i < nvec; ++i) aliased = aliased || X[i] == z;
  if (aliased) {
    RledScale(c[0], X[0], z);
    for (int i = 1; i < nvec; ++i) RledLinearSum(c[i], X[i], 1.0, z, z);
    return 0;
  }
  const Eigen::Index n = NV_LENGTH_S(z);
  Eigen::Map<Eigen::ArrayXd> zv(NV_DATA_S(z), n);
  zv = c[0] * Eigen::Map<const Eigen::ArrayXd>(NV_DATA_S(X[0]), n);
  // z + c x, as N_VLinearSum(c, x, 1, z, z) computes it for every c (c = ±1 give the
  // same bits as its special cases x + z and z − x).
  for (int i = 1; i < nvec; ++i) zv += c[i] * Eigen::Map<const Eigen::ArrayXd>(NV_DATA_S(X[i]), n);
  return 0;
}
int RledScaleAddMulti(int nvec, sunrealtype* a, N_Vector x, N_Vector* Y, N_Vector* Z) {
  bool aliased = false;
  for (int i = 0; i < nvec; ++i) aliased = aliased || Z[i] == x;
  const Eigen::Index n = NV_LENGTH_S(x);
  for (int i = 0; i < nvec; ++i) {
    if (aliased) {
      RledLinearSum(a[i], x, 1.0, Y[i], Z[i]);
    } else {
      Eigen::Map<Eigen::ArrayXd>(NV_DATA_S(Z[i]), n) =
          a[i] * Eigen::Map<const Eigen::ArrayXd>(NV_DATA_S(x), n) + Eigen::Map<const Eigen::ArrayXd>(NV_DATA_S(Y[i]), n);
    }
  }
  return 0;
}

void UseRledVectorOperations(N_Vector v) {
  v->ops->nvlinearsum = RledLinearSum;
  v->ops->nvscale = RledScale;
  v->ops->nvwrmsnorm = RledWrmsNorm;
  v->ops->nvwsqrsumlocal = RledWSqrSumLocal;
  v->ops->nvconst = RledConst;
  v->ops->nvabs = RledAbs;
  v->ops->nvinv = RledInv;
  v->ops->nvaddconst = RledAddConst;
  v->ops->nvlinearcombination = RledLinearCombination;
  v->ops->nvscaleaddmulti = RledScaleAddMulti;
}

// CVODE's Newton matrix M = I − γJ is rebuilt from its saved J at every setup:
// SUNMatCopy (J → M) and SUNMatScaleAddI (M ← c M + I). SUNDIALS' dense versions go
// through column pointers one element at a time; these do the same operations on
// the contiguous column-major storage (the same bits). Clones (CVODE's saved J)
// get them too.
int RledMatCopy(SUNMatrix from, SUNMatrix to) {
  if (SM_ROWS_D(from) != SM_ROWS_D(to) || SM_COLUMNS_D(from) != SM_COLUMNS_D(to)) return SUNMAT_ILL_INPUT;
  std::copy_n(SM_DATA_D(from), SM_LDATA_D(from), SM_DATA_D(to));
  return SUNMAT_SUCCESS;
}

int RledMatScaleAddI(sunrealtype c, SUNMatrix a) {
  Eigen::Map<Eigen::MatrixXd> m(SM_DATA_D(a), SM_ROWS_D(a), SM_COLUMNS_D(a));
  m *= c;
  m.diagonal().array() += 1.0;
  return SUNMAT_SUCCESS;
}

SUNMatrix RledMatClone(SUNMatrix a);

void UseRledMatrixOperations(SUNMatrix a) {
  a->ops->copy = RledMatCopy;
  a->ops->scaleaddi = RledMatScaleAddI;
  a->ops->clone = RledMatClone;
}

SUNMatrix RledMatClone(SUNMatrix a) {
  SUNMatrix b = SUNDenseMatrix(SM_ROWS_D(a), SM_COLUMNS_D(a), a->sunctx);
  if (b != nullptr) UseRledMatrixOperations(b);
  return b;
}

// nullptr on failure.
SUNLinearSolver MakeRledDenseSolver(int n, SUNContext sunctx) {
  SUNLinearSolver s = SUNLinSolNewEmpty(sunctx);
  if (s == nullptr) return nullptr;
  s->ops->gettype = RledGetType;
  s->ops->getid = RledGetId;
  s->ops->initialize = RledInitialize;
  s->ops->setup = RledSetup;
  s->ops->solve = RledSolve;
  s->ops->lastflag = RledLastFlag;
  s->ops->space = RledSpace;
  s->ops->free = RledFree;
  s->content = new RledDenseSolver(n);
  return s;
}

}  // namespace

struct CvodeIntegrator::Impl {
  Impl() {
    message.reserve(kMessageCapacity);
    warning.reserve(kMessageCapacity);
  }
  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;
  ~Impl() {
    // CVODE's memory refers to the solvers and the context: free it first.
    if (mem != nullptr) CVodeFree(&mem);
    if (nls != nullptr) SUNNonlinSolFree(nls);
    if (ls != nullptr) SUNLinSolFree(ls);
    if (matrix != nullptr) SUNMatDestroy(matrix);
    if (ewt != nullptr) N_VDestroy(ewt);
    if (local_errors != nullptr) N_VDestroy(local_errors);
    if (dky != nullptr) N_VDestroy(dky);
    if (y != nullptr) N_VDestroy(y);
    if (sunctx != nullptr) SUNContext_Free(&sunctx);
  }

  CvodeIntegrator* owner = nullptr;
  int n = 0;
  SUNContext sunctx = nullptr;
  N_Vector y = nullptr;    // CVODE's initial state and output vector
  N_Vector ewt = nullptr;  // CVODE's error weights (FD Jacobian, failure reports)
  N_Vector local_errors = nullptr;  // CVODE's local error estimate, for failure reports
  N_Vector dky = nullptr;  // CVodeGetDky's output (dense output)
  SUNMatrix matrix = nullptr;
  SUNLinearSolver ls = nullptr;
  SUNNonlinearSolver nls = nullptr;
  void* mem = nullptr;

  // An exception thrown inside a callback, held until CVode() has returned.
  std::exception_ptr pending;
  std::string message;  // CVODE's last error message
  std::string warning;  // CVODE's last warning

  // The last accepted time and state: what the context holds unless someone else
  // changed it, and where it is put back after a failure.
  double t_last = 0.0;
  Eigen::VectorXd x_last;
  Eigen::VectorXd xdot;  // for the Euler bridge
  // The start of an Euler bridge step, which dense output interpolates linearly.
  Eigen::VectorXd x_bridge_start;
  bool last_step_bridged = false;
  // The finite-difference Jacobian's perturbed state and its derivative.
  Eigen::VectorXd x_perturbed, f_perturbed;
  bool needs_restart = false;
  bool fresh = true;  // no CVODE step since the last (re)initialization

  double counted_t_stop = std::numeric_limits<double>::quiet_NaN();
  long steps_toward_t_stop = 0;
  int stalled_steps = 0;  // consecutive steps that did not advance t

  Counters last;   // CVODE's counters when last read, since the last restart
  Counters total;  // summed over restarts
  long restarts = 0;
  long euler_bridge_steps = 0;
  long warnings = 0;
  long fd_jacobian_evaluations = 0;  // by rled's FD Jacobian, summed over restarts
  long non_finite_evaluations = 0;   // recoverable failures reported to CVODE
};

// The functions CVODE calls back. None lets an exception escape into C.
struct CvodeCallbacks {
  static int Rhs(sunrealtype t, N_Vector y, N_Vector ydot, void* user_data) {
    auto* impl = static_cast<CvodeIntegrator::Impl*>(user_data);
    try {
      const Eigen::Map<const Eigen::VectorXd> x(N_VGetArrayPointer(y), impl->n);
      Eigen::Map<Eigen::VectorXd> xdot(N_VGetArrayPointer(ydot), impl->n);
      if (impl->owner->TryEvalDerivatives(t, x, xdot)) return 0;
      // Recoverable: CVODE retries the step shorter (a Newton iterate or a
      // predictor of an overly long step may leave the region where f is finite).
      // The integrator remembers what went wrong for the error should CVODE give up.
      ++impl->non_finite_evaluations;
      return 1;
    } catch (...) {
      impl->pending = std::current_exception();
      return -1;  // unrecoverable: CVode() returns CV_RHSFUNC_FAIL at once
    }
  }

  static int Jacobian(sunrealtype t, N_Vector y, N_Vector /*fy*/, SUNMatrix jac, void* user_data,
                      N_Vector /*tmp1*/, N_Vector /*tmp2*/, N_Vector /*tmp3*/) {
    auto* impl = static_cast<CvodeIntegrator::Impl*>(user_data);
    try {
      const Eigen::Map<const Eigen::VectorXd> x(N_VGetArrayPointer(y), impl->n);
      // SUNDenseMatrix stores columns contiguously with leading dimension n,
      // exactly Eigen's default column-major layout.
      Eigen::Map<Eigen::MatrixXd> J(SUNDenseMatrix_Data(jac), impl->n, impl->n);
      impl->owner->options_.jacobian(t, x, J);
      if (!J.allFinite()) {
        Eigen::Index row = 0, col = 0;
        for (col = 0; col < J.cols(); ++col) {
          for (row = 0; row < J.rows(); ++row) {
            if (!std::isfinite(J(row, col))) break;
          }
          if (row < J.rows()) break;
        }
        throw SimulationError("integrator '" + impl->owner->name() + "': the user Jacobian has J(" +
                                  std::to_string(row) + ", " + std::to_string(col) + ") = " +
                                  FormatDouble(J(row, col), 6) + " at t = " + FormatDouble(t, 17) + " s",
                              t, impl->owner->system().GetPath());
      }
      return 0;
    } catch (...) {
      impl->pending = std::current_exception();
      return -1;
    }
  }

  // rled's finite-difference Jacobian: CVODE's cvLsDenseDQJac (SUNDIALS 6.4,
  // cvode_ls.c) with its increments, but evaluated through TryEvalDerivatives()
  // (counted, checked) into buffers sized in DoInitialize(), so nothing is allocated.
  // fy = f(t, y) is CVODE's, already evaluated.
  static int FiniteDifferenceJacobian(sunrealtype t, N_Vector y, N_Vector fy, SUNMatrix jac, void* user_data,
                                      N_Vector /*tmp1*/, N_Vector /*tmp2*/, N_Vector /*tmp3*/) {
    auto* impl = static_cast<CvodeIntegrator::Impl*>(user_data);
    try {
      const int n = impl->n;
      // The weights 1/(rtol·|y_i| + atol) CVODE uses at this step, and its step size.
      if (CVodeGetErrWeights(impl->mem, impl->ewt) < 0) return -1;
      sunrealtype h = 0.0;
      if (CVodeGetCurrentStep(impl->mem, &h) < 0) return -1;
      const double* w = N_VGetArrayPointer(impl->ewt);
      const double* f0 = N_VGetArrayPointer(fy);
      const Eigen::Map<const Eigen::VectorXd> x(N_VGetArrayPointer(y), n);
      const Eigen::Map<const Eigen::VectorXd> f(f0, n);
      Eigen::Map<Eigen::MatrixXd> J(SUNDenseMatrix_Data(jac), n, n);

      constexpr double uround = std::numeric_limits<double>::epsilon();
      const double srur = std::sqrt(uround);
      double sum = 0.0;  // N_VWrmsNorm(fy, ewt), in CVODE's order
      for (int i = 0; i < n; ++i) sum += (f0[i] * w[i]) * (f0[i] * w[i]);
      const double fnorm = std::sqrt(sum / n);
      const double min_increment = fnorm != 0.0 ? kMinIncrementMultiple * std::abs(h) * uround * n * fnorm : 1.0;

      impl->x_perturbed = x;
      for (int j = 0; j < n; ++j) {
        const double xj = x[j];
        const double increment = std::max(srur * std::abs(xj), min_increment / w[j]);
        impl->x_perturbed[j] = xj + increment;
        ++impl->fd_jacobian_evaluations;
        if (!impl->owner->TryEvalDerivatives(t, impl->x_perturbed, impl->f_perturbed)) {
          ++impl->non_finite_evaluations;
          return 1;  // recoverable, as CVODE's own DQ Jacobian passes on f's flag
        }
        impl->x_perturbed[j] = xj;
        const double inverse = 1.0 / increment;
        J.col(j) = inverse * (impl->f_perturbed - f);  // N_VLinearSum(1/σ, f_j, −1/σ, fy)
      }
      return 0;
    } catch (...) {
      impl->pending = std::current_exception();
      return -1;
    }
  }

  static void ErrorHandler(int error_code, const char* /*module*/, const char* function, char* msg,
                           void* user_data) {
    auto* impl = static_cast<CvodeIntegrator::Impl*>(user_data);
    if (error_code == CV_WARNING) {
      ++impl->warnings;
      AssignBounded(impl->warning, msg);
      return;
    }
    AssignBounded(impl->message, msg);
    if (function != nullptr && impl->message.size() + std::strlen(function) + 3 <= impl->message.capacity()) {
      impl->message.append(" (").append(function).append(")");
    }
  }
};

CvodeIntegrator::CvodeIntegrator(CvodeOptions options) : options_(std::move(options)) {
  const char* const self = options_.method == CvodeOptions::Method::kBdf ? "cvode-bdf" : "cvode-adams";
  auto fail = [self](const char* option, const std::string& value, const char* rule) {
    throw std::invalid_argument(std::string("integrator '") + self + "': CvodeOptions::" + option + " = " + value +
                                "; it must " + rule);
  };
  auto str = [](double v) { return FormatDouble(v, 6); };
  if (options_.method != CvodeOptions::Method::kBdf && options_.method != CvodeOptions::Method::kAdams) {
    fail("method", std::to_string(static_cast<int>(options_.method)), "be kBdf or kAdams");
  }
  if (!(options_.relative_tolerance >= 0.0 && options_.relative_tolerance < 1.0)) {
    fail("relative_tolerance", str(options_.relative_tolerance), "lie in [0, 1)");
  }
  if (!(options_.absolute_tolerance >= 0.0) || !std::isfinite(options_.absolute_tolerance)) {
    fail("absolute_tolerance", str(options_.absolute_tolerance), "be finite and >= 0");
  }
  if (options_.relative_tolerance == 0.0 && options_.absolute_tolerance == 0.0) {
    fail("absolute_tolerance", str(options_.absolute_tolerance), "be positive when relative_tolerance is 0");
  }
  if (!(options_.max_step >= 0.0) || !std::isfinite(options_.max_step)) {
    fail("max_step", str(options_.max_step), "be finite and >= 0 (0: no limit)");
  }
  if (!(options_.initial_step >= 0.0) || !std::isfinite(options_.initial_step)) {
    fail("initial_step", str(options_.initial_step), "be finite and >= 0 (0: automatic)");
  }
  if (options_.max_step > 0.0 && options_.initial_step > options_.max_step) {
    fail("initial_step", str(options_.initial_step), "not exceed max_step");
  }
  if (options_.max_num_steps <= 0) fail("max_num_steps", std::to_string(options_.max_num_steps), "be positive");
  using FdJacobian = CvodeOptions::FiniteDifferenceJacobian;
  if (options_.finite_difference_jacobian != FdJacobian::kRled &&
      options_.finite_difference_jacobian != FdJacobian::kCvode) {
    fail("finite_difference_jacobian", std::to_string(static_cast<int>(options_.finite_difference_jacobian)),
         "be kRled or kCvode");
  }
  if (options_.jacobian && options_.finite_difference_jacobian != FdJacobian::kRled) {
    fail("finite_difference_jacobian", "kCvode", "be kRled (the default) when a user jacobian is given");
  }
  if (options_.linear_solver != CvodeOptions::LinearSolver::kRled &&
      options_.linear_solver != CvodeOptions::LinearSolver::kSundialsDense) {
    fail("linear_solver", std::to_string(static_cast<int>(options_.linear_solver)), "be kRled or kSundialsDense");
  }
  const int highest_order = options_.method == CvodeOptions::Method::kBdf ? 5 : 12;
  if (options_.max_order < 0 || options_.max_order > highest_order) {
    fail("max_order", std::to_string(options_.max_order),
         options_.method == CvodeOptions::Method::kBdf ? "lie in [0, 5] for BDF (0: 5)"
                                                       : "lie in [0, 12] for Adams (0: 12)");
  }
  if (!(options_.nonlinear_convergence_coefficient >= 0.0) ||
      !std::isfinite(options_.nonlinear_convergence_coefficient)) {
    fail("nonlinear_convergence_coefficient", str(options_.nonlinear_convergence_coefficient),
         "be finite and >= 0 (0: CVODE's 0.1)");
  }
  if (options_.vector_operations != CvodeOptions::VectorOperations::kRled &&
      options_.vector_operations != CvodeOptions::VectorOperations::kSundials) {
    fail("vector_operations", std::to_string(static_cast<int>(options_.vector_operations)), "be kRled or kSundials");
  }
  if (options_.max_error_test_failures < 1) {
    fail("max_error_test_failures", std::to_string(options_.max_error_test_failures), "be at least 1");
  }
}

CvodeIntegrator::~CvodeIntegrator() = default;

std::string CvodeIntegrator::name() const {
  return options_.method == CvodeOptions::Method::kBdf ? "cvode-bdf" : "cvode-adams";
}

void CvodeIntegrator::DoInitialize() {
  // A new Impl frees whatever a previous Initialize() created.
  impl_ = std::make_unique<Impl>();
  Impl& impl = *impl_;
  impl.owner = this;
  impl.n = num_states();
  impl.t_last = context().get_time();
  impl.x_last = context().get_continuous_state();
  impl.xdot.setZero(impl.n);
  impl.x_bridge_start.setZero(impl.n);
  impl.x_perturbed.setZero(impl.n);
  impl.f_perturbed.setZero(impl.n);
  // Initialize() cleared the extras; name them again (DoStep only updates values).
  auto& extra = mutable_statistics().extra;
  extra = {{"internal_steps", 0},
           {"integrator_rhs_evaluations", 0},
           {"error_test_failures", 0},
           {"nonlinear_convergence_failures", 0},
           {"nonlinear_iterations", 0},
           {"jacobian_evaluations", 0},
           {"fd_jacobian_rhs_evaluations", 0},
           {"linear_solver_setups", 0},
           {"last_order", 0},
           {"last_step_size", 0},
           {"restarts", 0},
           {"euler_bridge_steps", 0},
           {"warnings", 0},
           {"non_finite_evaluations", 0}};
  if (impl.n == 0) return;  // nothing to integrate; DoStep just advances time

  auto check = [this](int flag, const char* function) {
    if (flag < 0) {
      throw SimulationError("integrator '" + name() + "': " + function + " failed with " + FlagName(flag) + ": " +
                                impl_->message,
                            context().get_time(), system().GetPath());
    }
  };
  auto check_ptr = [this](const void* p, const char* function) {
    if (p == nullptr) {
      throw SimulationError("integrator '" + name() + "': " + function + " failed: " + impl_->message,
                            context().get_time(), system().GetPath());
    }
  };
  check(SUNContext_Create(nullptr, &impl.sunctx), "SUNContext_Create");
  impl.y = N_VNew_Serial(impl.n, impl.sunctx);
  check_ptr(impl.y, "N_VNew_Serial");
  // Before any clone: CVODE's own vectors are clones of y and inherit its operations.
  if (options_.vector_operations == CvodeOptions::VectorOperations::kRled) UseRledVectorOperations(impl.y);
  impl.dky = N_VClone(impl.y);
  check_ptr(impl.dky, "N_VClone");
  impl.ewt = N_VClone(impl.y);
  check_ptr(impl.ewt, "N_VClone");
  impl.local_errors = N_VClone(impl.y);
  check_ptr(impl.local_errors, "N_VClone");
  Eigen::Map<Eigen::VectorXd>(N_VGetArrayPointer(impl.y), impl.n) = impl.x_last;

  const bool bdf = options_.method == CvodeOptions::Method::kBdf;
  impl.mem = CVodeCreate(bdf ? CV_BDF : CV_ADAMS, impl.sunctx);
  check_ptr(impl.mem, "CVodeCreate");
  // Before anything else, so that no message goes to stderr.
  check(CVodeSetErrHandlerFn(impl.mem, &CvodeCallbacks::ErrorHandler, &impl), "CVodeSetErrHandlerFn");
  check(CVodeInit(impl.mem, &CvodeCallbacks::Rhs, impl.t_last, impl.y), "CVodeInit");
  check(CVodeSetUserData(impl.mem, &impl), "CVodeSetUserData");
  check(CVodeSStolerances(impl.mem, options_.relative_tolerance, options_.absolute_tolerance), "CVodeSStolerances");
  if (bdf) {
    // Newton iteration (CVODE's default nonlinear solver) with a dense LU: the
    // states of an arm with motors number a few dozen at most.
    impl.matrix = SUNDenseMatrix(impl.n, impl.n, impl.sunctx);
    check_ptr(impl.matrix, "SUNDenseMatrix");
    if (options_.vector_operations == CvodeOptions::VectorOperations::kRled) UseRledMatrixOperations(impl.matrix);
    if (options_.linear_solver == CvodeOptions::LinearSolver::kRled) {
      impl.ls = MakeRledDenseSolver(impl.n, impl.sunctx);
      check_ptr(impl.ls, "SUNLinSolNewEmpty");
    } else {
      impl.ls = SUNLinSol_Dense(impl.y, impl.matrix, impl.sunctx);
      check_ptr(impl.ls, "SUNLinSol_Dense");
    }
    check(CVodeSetLinearSolver(impl.mem, impl.ls, impl.matrix), "CVodeSetLinearSolver");
    if (options_.jacobian) {
      check(CVodeSetJacFn(impl.mem, &CvodeCallbacks::Jacobian), "CVodeSetJacFn");
    } else if (options_.finite_difference_jacobian == CvodeOptions::FiniteDifferenceJacobian::kRled) {
      check(CVodeSetJacFn(impl.mem, &CvodeCallbacks::FiniteDifferenceJacobian), "CVodeSetJacFn");
    }  // else CVODE's own difference quotients (no CVodeSetJacFn)
  } else {
    // Adams is for non-stiff problems, where fixed-point (functional) iteration
    // converges: no Jacobian, no linear solves, no n×n storage. Newton would only
    // pay for finite-difference Jacobians that a non-stiff problem does not need.
    impl.nls = SUNNonlinSol_FixedPoint(impl.y, 0, impl.sunctx);
    check_ptr(impl.nls, "SUNNonlinSol_FixedPoint");
    check(CVodeSetNonlinearSolver(impl.mem, impl.nls), "CVodeSetNonlinearSolver");
  }
  if (options_.max_step > 0.0) check(CVodeSetMaxStep(impl.mem, options_.max_step), "CVodeSetMaxStep");
  if (options_.initial_step > 0.0) check(CVodeSetInitStep(impl.mem, options_.initial_step), "CVodeSetInitStep");
  if (options_.max_order > 0) check(CVodeSetMaxOrd(impl.mem, options_.max_order), "CVodeSetMaxOrd");
  check(CVodeSetMaxErrTestFails(impl.mem, options_.max_error_test_failures), "CVodeSetMaxErrTestFails");
  if (options_.nonlinear_convergence_coefficient > 0.0) {
    check(CVodeSetNonlinConvCoef(impl.mem, options_.nonlinear_convergence_coefficient), "CVodeSetNonlinConvCoef");
  }
}

void CvodeIntegrator::DoReset() {
  // Lazily: several resets in a row (or one before the first step) cost one restart.
  if (impl_ != nullptr) impl_->needs_restart = true;
}

void CvodeIntegrator::Restart() {
  Impl& impl = *impl_;
  impl.t_last = context().get_time();
  impl.x_last = context().get_continuous_state();
  Eigen::Map<Eigen::VectorXd>(N_VGetArrayPointer(impl.y), impl.n) = impl.x_last;
  const int flag = CVodeReInit(impl.mem, impl.t_last, impl.y);
  if (flag < 0) ThrowCvodeFailure(flag, impl.t_last);
  impl.last = {};  // CVODE's counters restart from zero
  ++impl.restarts;
  impl.stalled_steps = 0;
  clear_non_finite_derivative();  // what went non-finite before the restart is moot
  impl.needs_restart = false;
  impl.fresh = true;
}

void CvodeIntegrator::TinyStep(double t_stop) {
  Impl& impl = *impl_;
  const double h = t_stop - impl.t_last;
  EvalDerivatives(impl.t_last, impl.x_last, impl.xdot);
  impl.x_bridge_start = impl.x_last;
  set_dense_output_start(impl.t_last);
  impl.last_step_bridged = true;
  impl.x_last += h * impl.xdot;
  impl.t_last = t_stop;
  AcceptStep(t_stop, impl.x_last);
  ++impl.euler_bridge_steps;
  mutable_statistics().extra[kEulerBridgeSteps].second = static_cast<double>(impl.euler_bridge_steps);
  // CVODE still stands at the old time; restart it from the new point.
  impl.needs_restart = true;
}

void CvodeIntegrator::UpdateStatistics() {
  Impl& impl = *impl_;
  Counters now;
  CVodeGetNumSteps(impl.mem, &now.steps);
  CVodeGetNumRhsEvals(impl.mem, &now.rhs_evaluations);
  CVodeGetNumErrTestFails(impl.mem, &now.error_test_failures);
  CVodeGetNumNonlinSolvConvFails(impl.mem, &now.convergence_failures);
  CVodeGetNumNonlinSolvIters(impl.mem, &now.nonlinear_iterations);
  if (impl.ls != nullptr) {  // asking for linear-solver counters without one is an error
    CVodeGetNumJacEvals(impl.mem, &now.jacobian_evaluations);
    CVodeGetNumLinRhsEvals(impl.mem, &now.fd_jacobian_rhs_evaluations);
    CVodeGetNumLinSolvSetups(impl.mem, &now.linear_solver_setups);
  }
  auto add = [](long& total, long& last, long current) {
    total += current - last;
    last = current;
  };
  add(impl.total.steps, impl.last.steps, now.steps);
  add(impl.total.rhs_evaluations, impl.last.rhs_evaluations, now.rhs_evaluations);
  add(impl.total.error_test_failures, impl.last.error_test_failures, now.error_test_failures);
  add(impl.total.convergence_failures, impl.last.convergence_failures, now.convergence_failures);
  add(impl.total.nonlinear_iterations, impl.last.nonlinear_iterations, now.nonlinear_iterations);
  add(impl.total.jacobian_evaluations, impl.last.jacobian_evaluations, now.jacobian_evaluations);
  add(impl.total.fd_jacobian_rhs_evaluations, impl.last.fd_jacobian_rhs_evaluations,
      now.fd_jacobian_rhs_evaluations);
  add(impl.total.linear_solver_setups, impl.last.linear_solver_setups, now.linear_solver_setups);

  int order = 0;
  sunrealtype h_last = 0.0;
  CVodeGetLastOrder(impl.mem, &order);
  CVodeGetLastStep(impl.mem, &h_last);

  IntegratorStatistics& stats = mutable_statistics();
  stats.rejected_steps = impl.total.error_test_failures + impl.total.convergence_failures;
  auto& extra = stats.extra;
  extra[kInternalSteps].second = static_cast<double>(impl.total.steps);
  extra[kIntegratorRhsEvaluations].second = static_cast<double>(impl.total.rhs_evaluations);
  extra[kErrorTestFailures].second = static_cast<double>(impl.total.error_test_failures);
  extra[kConvergenceFailures].second = static_cast<double>(impl.total.convergence_failures);
  extra[kNonlinearIterations].second = static_cast<double>(impl.total.nonlinear_iterations);
  extra[kJacobianEvaluations].second = static_cast<double>(impl.total.jacobian_evaluations);
  // One of the two is 0: CVODE counts its own DQ Jacobian's evaluations, rled its.
  extra[kFdJacobianRhsEvaluations].second =
      static_cast<double>(impl.total.fd_jacobian_rhs_evaluations + impl.fd_jacobian_evaluations);
  extra[kLinearSolverSetups].second = static_cast<double>(impl.total.linear_solver_setups);
  extra[kLastOrder].second = order;
  extra[kLastStepSize].second = h_last;
  extra[kRestarts].second = static_cast<double>(impl.restarts);
  extra[kWarnings].second = static_cast<double>(impl.warnings);
  extra[kNonFiniteEvaluations].second = static_cast<double>(impl.non_finite_evaluations);
}

void CvodeIntegrator::ThrowCvodeFailure(int flag, double t) {
  std::string message = "integrator '" + name() + "': CVODE failed at t = " + FormatDouble(t, 17) + " s with " +
                        FlagName(flag) + " (flag " + std::to_string(flag) + ")";
  if (!impl_->message.empty()) message += ": " + impl_->message;
  if (flag == CV_ERR_FAILURE) message += ErrorTestSuffix();
  // A NaN or Inf derivative on the way to this t_stop (reported to CVODE as
  // recoverable) is the likely cause of the failure: name it.
  message += NonFiniteSuffix();
  throw SimulationError(message, t, system().GetPath());
}

// Which state failed the error test: the component with the largest weighted local
// error estimate |e_i| / (rtol |x_i| + atol), named by the system, with its value.
std::string CvodeIntegrator::ErrorTestSuffix() const {
  Impl& impl = *impl_;
  if (impl.mem == nullptr || impl.n == 0 || CVodeGetEstLocalErrors(impl.mem, impl.local_errors) < 0 ||
      CVodeGetErrWeights(impl.mem, impl.ewt) < 0) {
    return std::string();
  }
  const double* e = N_VGetArrayPointer(impl.local_errors);
  const double* w = N_VGetArrayPointer(impl.ewt);
  const auto& x = impl.x_last;  // the last accepted state, where the failed step began
  int worst = 0;
  for (int i = 1; i < impl.n; ++i) {
    if (std::abs(e[i] * w[i]) > std::abs(e[worst] * w[worst])) worst = i;
  }
  if (!(std::abs(e[worst] * w[worst]) > 0.0)) return std::string();
  return "; the error test failed on " + system().DescribeContinuousState(worst) + " (value " +
         FormatDouble(x[worst], 6) + ", local error estimate " + FormatDouble(e[worst], 3) + ", " +
         FormatDouble(std::abs(e[worst] * w[worst]), 3) + " times its tolerance)";
}

std::string CvodeIntegrator::NonFiniteSuffix() const {
  const NonFiniteDerivative& bad = last_non_finite_derivative();
  return bad.index >= 0 ? "; last non-finite derivative: " + DescribeNonFiniteDerivative(bad) : std::string();
}

void CvodeIntegrator::DoStep(double t_stop) {
  if (num_states() == 0) {  // nothing to integrate: time just advances
    AcceptStep(t_stop, context().get_continuous_state());
    return;
  }
  Impl& impl = *impl_;
  // Restart after Reset(), after a failure, or when the context no longer holds
  // the point CVODE's history ends at (someone changed time or state). A clock
  // moved by a few ulps over a negligible gap keeps the history: CVODE simply
  // continues from its own time, which is the more accurate choice.
  if (impl.needs_restart || !internal::IsSameTime(context().get_time(), impl.t_last) ||
      context().get_continuous_state() != impl.x_last) {
    Restart();
  }
  if (t_stop != impl.counted_t_stop) {
    impl.counted_t_stop = t_stop;
    impl.steps_toward_t_stop = 0;
    // Errors name the last non-finite derivative met on the way to this t_stop.
    clear_non_finite_derivative();
  }
  if (impl.steps_toward_t_stop >= options_.max_num_steps) {
    sunrealtype h = 0.0;
    CVodeGetLastStep(impl.mem, &h);
    throw SimulationError("integrator '" + name() + "': CV_TOO_MUCH_WORK at t = " + FormatDouble(impl.t_last, 17) +
                              " s: max_num_steps = " + std::to_string(options_.max_num_steps) +
                              " internal steps taken toward t_stop = " + FormatDouble(t_stop, 17) +
                              " s without reaching it (last step " + FormatDouble(h, 3) + " s)" +
                              NonFiniteSuffix(),
                          impl.t_last, system().GetPath());
  }
  ++impl.steps_toward_t_stop;

  // CVODE refuses to start on an interval within a few rounding errors of its
  // start (CV_TOO_CLOSE); such slivers (two event times computed differently) are
  // bridged by one Euler step, whose error O(h²) is far below any tolerance.
  const double t = impl.t_last;
  if (impl.fresh && t_stop - t <= 4.0 * std::numeric_limits<double>::epsilon() *
                                       std::max(std::abs(t), std::abs(t_stop))) {
    TinyStep(t_stop);
    return;
  }

  impl.message.clear();
  int flag = CVodeSetStopTime(impl.mem, t_stop);
  if (flag < 0) {
    impl.needs_restart = true;
    ThrowCvodeFailure(flag, t);
  }
  sunrealtype t_reached = t;
  flag = CVode(impl.mem, t_stop, impl.y, &t_reached, CV_ONE_STEP);
  UpdateStatistics();

  if (impl.pending != nullptr || flag < 0) {
    // Put the context back to the last accepted point (the callbacks left it at
    // a trial state) and restart CVODE there should the caller go on.
    impl.needs_restart = true;
    context().SetTime(impl.t_last);
    context().get_mutable_continuous_state() = impl.x_last;
    if (impl.pending != nullptr) {
      std::exception_ptr pending = impl.pending;
      impl.pending = nullptr;
      std::rethrow_exception(pending);
    }
    ThrowCvodeFailure(flag, t);
  }
  impl.fresh = false;
  // At the stop time CVODE returns t_stop itself (interpolating the state there);
  // the comparison guards the contract should it ever return a rounded time.
  const double t_new = (flag == CV_TSTOP_RETURN || t_reached >= t_stop) ? t_stop : t_reached;
  impl.stalled_steps = t_new > t ? 0 : impl.stalled_steps + 1;
  if (impl.stalled_steps >= kMaxStalledSteps) {
    impl.needs_restart = true;
    context().SetTime(impl.t_last);
    context().get_mutable_continuous_state() = impl.x_last;
    sunrealtype h = 0.0;
    CVodeGetLastStep(impl.mem, &h);
    throw SimulationError("integrator '" + name() + "': at t = " + FormatDouble(t, 17) + " s the step has fallen to " +
                              FormatDouble(h, 3) + " s, below the resolution of t, and the time no longer advances (" +
                              std::to_string(kMaxStalledSteps) + " steps)" +
                              NonFiniteSuffix(),
                          t, system().GetPath());
  }
  impl.x_last = Eigen::Map<const Eigen::VectorXd>(N_VGetArrayPointer(impl.y), impl.n);
  impl.last_step_bridged = false;
  set_dense_output_start(t);
  impl.t_last = t_new;
  AcceptStep(t_new, impl.x_last);
}

void CvodeIntegrator::DoCalcDenseOutput(double t, Eigen::Ref<Eigen::VectorXd> x) const {
  const Impl& impl = *impl_;
  if (impl.n == 0) return;
  if (impl.last_step_bridged) {
    const double t0 = dense_output_start();
    const double s = impl.t_last > t0 ? (t - t0) / (impl.t_last - t0) : 1.0;
    x = impl.x_bridge_start + s * (impl.x_last - impl.x_bridge_start);
    return;
  }
  // The interval [t_n − h_u, t_n] of CVODE's last internal step holds [t0, t_new]
  // (a step that CVODE ended at t_stop by interpolation lies inside its last one).
  const int flag = CVodeGetDky(impl.mem, t, 0, impl.dky);
  if (flag < 0) {
    throw SimulationError("integrator '" + name() + "': CVodeGetDky(" + FormatDouble(t, 17) + ") failed with " +
                              FlagName(flag) + ": " + impl.message,
                          t, system().GetPath());
  }
  x = Eigen::Map<const Eigen::VectorXd>(N_VGetArrayPointer(impl.dky), impl.n);
}

}  // namespace rled
