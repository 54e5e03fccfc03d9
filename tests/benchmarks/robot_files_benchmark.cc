// rled against Orocos KDL on every shipped arm (diagrams/robots/*.urdf), each library's
// model read from the same URDF: rled's by rled::parsers::LoadRobot, KDL's by kdl_parser
// (as tests/systems/parsers/kdl_cross_check_test.cc). One benchmark per call and arm, for
// each call both libraries have: the tool pose, the geometric Jacobian, J̇, M (CRBA against
// ChainDynParam::JntToMass), the inverse dynamics (RNEA against ChainIdSolver_RNE), g(q)
// (JntToGravity) and the forward dynamics (ABA against ChainFdSolver_RNE). KDL's
// JntToCoriolis, the vector C(q, q̇) q̇, has no rled peer (rled's CoriolisMatrix is the
// matrix C) and is left out. Target: every rled call at least 3× faster than KDL's.
//
// Each benchmark first checks, on all its states, that both libraries compute the same
// outputs (to 1e-9 in the outputs' units; otherwise it fails with SkipWithError, naming
// the arm, the call and the state), then times blocks of the same kStates states in each
// library alternately (thread CPU time), so that the host's speed, which drifts on a
// shared machine (a process on the core's hyperthread sibling slows either library's blocks,
// so that a fastest block is luck), is the same for both on the average. Counters:
// "rled_ns" and "kdl_ns" per call, "kdl_over_rled" their ratio, "max_abs_diff_vs_rled" the
// agreement. The time Google Benchmark reports is that of one block of each library.
//
//   build/<preset>/tests/benchmarks/robot_files_benchmark [--benchmark_filter=...]
#include <benchmark/benchmark.h>

#include <time.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include <kdl/chaindynparam.hpp>
#include <kdl/chainfdsolver_recursive_newton_euler.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>
#include <kdl/chainjnttojacdotsolver.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <kdl/tree.hpp>
#include <kdl_parser/kdl_parser.hpp>

#include "rled/systems/manipulator/crba.h"
#include "rled/systems/manipulator/forward_dynamics.h"
#include "rled/systems/manipulator/forward_kinematics.h"
#include "rled/systems/manipulator/gravity.h"
#include "rled/systems/manipulator/jacobian.h"
#include "rled/systems/manipulator/jacobian_derivatives.h"
#include "rled/systems/manipulator/rnea.h"
#include "rled/systems/manipulator/workspace.h"
#include "rled/systems/parsers/load_robot.h"

namespace {

using namespace rled::manipulator;

constexpr size_t kStates = 64;
constexpr double kAgreement = 1e-9;

// The base and tip links of diagrams/scenarios/<arm>.yaml.
struct Arm {
  const char* name;
  const char* file;  // relative to the source tree
  const char* base;
  const char* tip;
};
constexpr Arm kArms[] = {
    {"paper_arm", "diagrams/robots/paper_arm.urdf", "base_link", "tool"},
    {"puma560", "diagrams/robots/puma560.urdf", "base_link", "tool"},
    {"ur5", "diagrams/robots/ur5.urdf", "base_link", "tool0"},
    {"kr6r700", "diagrams/robots/kr6r700.urdf", "base_link", "tool0"},
    {"panda", "diagrams/robots/panda.urdf", "panda_link0", "panda_link8"},
};

double ThreadCpuNs() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return 1e9 * static_cast<double>(ts.tv_sec) + static_cast<double>(ts.tv_nsec);
}

KDL::JntArray ToKdl(const JointVectord& x) {
  KDL::JntArray out(static_cast<unsigned>(x.size()));
  out.data = x;
  return out;
}

// One arm in both libraries, with kStates random states (q, q̇, q̈ and τ) in both types.
struct Models {
  Chain chain;
  Workspace<double> ws;
  KDL::Chain kdl;
  KDL::Vector gravity;
  unsigned n = 0;
  std::vector<JointVectord> q, v, a, tau;
  std::vector<KDL::JntArray> kq, kv, ka, ktau;
  KDL::Wrenches no_wrenches;  // one per KDL segment, fixed joints included

  static KDL::Chain KdlChain(const Arm& arm, const std::string& path) {
    KDL::Tree tree;
    KDL::Chain chain;
    if (!kdl_parser::treeFromFile(path, tree) || !tree.getChain(arm.base, arm.tip, chain)) {
      std::fprintf(stderr, "robot_files_benchmark: kdl_parser cannot read %s from %s to %s\n", path.c_str(), arm.base,
                   arm.tip);
      std::exit(1);
    }
    return chain;
  }

  explicit Models(const Arm& arm)
      : chain(rled::parsers::LoadRobot(std::string(RLED_SOURCE_DIR) + "/" + arm.file, arm.base, arm.tip).chain),
        ws(chain),
        kdl(KdlChain(arm, std::string(RLED_SOURCE_DIR) + "/" + arm.file)),
        gravity(chain.gravity().x(), chain.gravity().y(), chain.gravity().z()),
        n(static_cast<unsigned>(chain.num_joints())),
        no_wrenches(kdl.getNrOfSegments(), KDL::Wrench::Zero()) {
    std::mt19937 rng(2024);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    for (size_t k = 0; k < kStates; ++k) {
      JointVectord qk(n), vk(n), ak(n), tk(n);
      for (int i = 0; i < static_cast<int>(n); ++i) {
        qk[i] = 3.0 * unit(rng);
        vk[i] = 2.0 * unit(rng);
        ak[i] = 5.0 * unit(rng);
      }
      // The forward dynamics' τ: the inverse dynamics of q̈ = a, so that q̈ is of the order of a.
      tk = Rnea(chain, ws, qk, vk, ak);
      q.push_back(qk);
      v.push_back(vk);
      a.push_back(ak);
      tau.push_back(tk);
      kq.push_back(ToKdl(qk));
      kv.push_back(ToKdl(vk));
      ka.push_back(ToKdl(ak));
      ktau.push_back(ToKdl(tk));
    }
  }
};

// The largest entry of |a − b| for KDL's and rled's outputs of one call.
double MaxDifference(const KDL::Frame& kdl, const Placement<double>& rled) {
  double d = 0.0;
  for (int r = 0; r < 3; ++r) {
    d = std::max(d, std::abs(kdl.p(r) - rled.p(r)));
    for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(kdl.M(r, c) - rled.R(r, c)));
  }
  return d;
}
template <class A, class B>
double MaxDifference(const A& kdl, const B& rled) {
  return (kdl - rled).cwiseAbs().maxCoeff();
}

// The guard, then the timed blocks. rled(k) computes state k and returns rled's output;
// kdl(k) computes it into KDL's output and returns that (a reference to KDL's object or
// its Eigen data).
template <class Rled, class Kdl>
void Compare(benchmark::State& state, const Arm& arm, const char* call, Rled rled, Kdl kdl) {
  double worst = 0.0;
  for (size_t k = 0; k < kStates; ++k) {
    const double d = MaxDifference(kdl(k), rled(k));
    if (!(d <= kAgreement)) {  // NaN fails too
      char message[160];
      std::snprintf(message, sizeof message, "%s: %s: rled and KDL differ by %.3g at state %zu (bound %.0e)",
                    arm.name, call, d, k, kAgreement);
      state.SkipWithError(message);
      return;
    }
    worst = std::max(worst, d);
  }
  double rled_ns = 0.0, kdl_ns = 0.0;
  for (auto _ : state) {
    const double t0 = ThreadCpuNs();
    for (size_t k = 0; k < kStates; ++k) benchmark::DoNotOptimize(rled(k));
    const double t1 = ThreadCpuNs();
    for (size_t k = 0; k < kStates; ++k) benchmark::DoNotOptimize(kdl(k));
    kdl_ns += ThreadCpuNs() - t1;
    rled_ns += t1 - t0;
  }
  const double calls = static_cast<double>(state.iterations()) * kStates;
  state.counters["rled_ns"] = rled_ns / calls;
  state.counters["kdl_ns"] = kdl_ns / calls;
  state.counters["kdl_over_rled"] = kdl_ns / rled_ns;
  state.counters["max_abs_diff_vs_rled"] = worst;
  state.SetLabel(std::string(arm.name) + ", " + call);
}

// ---- one benchmark per call, registered for each arm by main ----

void BM_ToolPose(benchmark::State& state, const Arm& arm) {
  Models m(arm);
  KDL::ChainFkSolverPos_recursive solver(m.kdl);
  KDL::Frame frame;
  Compare(
      state, arm, "tool pose", [&](size_t k) -> const Placement<double>& { return ToolFrame(m.chain, m.ws, m.q[k]); },
      [&](size_t k) -> const KDL::Frame& {
        solver.JntToCart(m.kq[k], frame);
        return frame;
      });
}

void BM_Jacobian(benchmark::State& state, const Arm& arm) {
  Models m(arm);
  KDL::ChainJntToJacSolver solver(m.kdl);
  KDL::Jacobian J(m.n);
  Compare(
      state, arm, "Jacobian", [&](size_t k) -> const Jacobiand& { return ComputeJacobian(m.chain, m.ws, m.q[k]); },
      [&](size_t k) -> const auto& {
        solver.JntToJac(m.kq[k], J);
        return J.data;
      });
}

void BM_JacobianDot(benchmark::State& state, const Arm& arm) {
  Models m(arm);
  KDL::ChainJntToJacDotSolver solver(m.kdl);
  KDL::Jacobian J_dot(m.n);
  Compare(
      state, arm, "J-dot",
      [&](size_t k) -> const Jacobiand& { return ComputeJacobianTimeDerivative(m.chain, m.ws, m.q[k], m.v[k]); },
      [&](size_t k) -> const auto& {
        solver.JntToJacDot(KDL::JntArrayVel(m.kq[k], m.kv[k]), J_dot);
        return J_dot.data;
      });
}

void BM_MassMatrix(benchmark::State& state, const Arm& arm) {
  Models m(arm);
  KDL::ChainDynParam solver(m.kdl, m.gravity);
  KDL::JntSpaceInertiaMatrix M(m.n);
  Compare(
      state, arm, "M", [&](size_t k) -> const JointMatrix<double>& { return Crba(m.chain, m.ws, m.q[k]); },
      [&](size_t k) -> const auto& {
        solver.JntToMass(m.kq[k], M);
        return M.data;
      });
}

void BM_Rnea(benchmark::State& state, const Arm& arm) {
  Models m(arm);
  KDL::ChainIdSolver_RNE solver(m.kdl, m.gravity);
  KDL::JntArray tau(m.n);
  // KDL's RNE has no joint friction: rled's Rnea without it (its default).
  Compare(
      state, arm, "RNEA",
      [&](size_t k) -> const JointVectord& { return Rnea(m.chain, m.ws, m.q[k], m.v[k], m.a[k]); },
      [&](size_t k) -> const auto& {
        solver.CartToJnt(m.kq[k], m.kv[k], m.ka[k], m.no_wrenches, tau);
        return tau.data;
      });
}

void BM_Gravity(benchmark::State& state, const Arm& arm) {
  Models m(arm);
  KDL::ChainDynParam solver(m.kdl, m.gravity);
  KDL::JntArray g(m.n);
  Compare(
      state, arm, "gravity", [&](size_t k) -> const JointVectord& { return GravityTorques(m.chain, m.ws, m.q[k]); },
      [&](size_t k) -> const auto& {
        solver.JntToGravity(m.kq[k], g);
        return g.data;
      });
}

void BM_ForwardDynamics(benchmark::State& state, const Arm& arm) {
  Models m(arm);
  KDL::ChainFdSolver_RNE solver(m.kdl, m.gravity);
  KDL::JntArray qdd(m.n);
  Compare(
      state, arm, "forward dynamics",
      [&](size_t k) -> const JointVectord& { return ForwardDynamics(m.chain, m.ws, m.q[k], m.v[k], m.tau[k]); },
      [&](size_t k) -> const auto& {
        solver.CartToJnt(m.kq[k], m.kv[k], m.ktau[k], m.no_wrenches, qdd);
        return qdd.data;
      });
}

}  // namespace

int main(int argc, char** argv) {
  using Call = void (*)(benchmark::State&, const Arm&);
  const std::pair<const char*, Call> kCalls[] = {
      {"BM_ToolPose", BM_ToolPose}, {"BM_Jacobian", BM_Jacobian}, {"BM_JacobianDot", BM_JacobianDot},
      {"BM_MassMatrix", BM_MassMatrix}, {"BM_Rnea", BM_Rnea}, {"BM_Gravity", BM_Gravity},
      {"BM_ForwardDynamics", BM_ForwardDynamics},
  };
  // BM_<call>/<arm>, e.g. BM_MassMatrix/panda.
  for (const auto& [name, call] : kCalls) {
    for (const Arm& arm : kArms) benchmark::RegisterBenchmark((std::string(name) + "/" + arm.name).c_str(), call, arm);
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
