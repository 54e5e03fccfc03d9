// One solve of the IK block's numeric solver (LevenbergMarquardtIkSolver, tolerance 1e-12 m
// and rad) on a 6-joint arm of no closed-form class (tests/diagrams/data/offset_wrist.urdf),
// against KDL's ChainIkSolverPos_LMA on the same poses from the same seeds, in the same run.
// The poses are a smooth joint path sampled every 1 ms for 4 s; the seed of each is the
// block's unwrap reference: q_d of an earlier sample, moved every 0.1 s once a joint is
// min(π/4, r/2) from it, r the solver's max_seed_offset (JointSpaceReference), so most seeds
// are tens of milliseconds of motion behind.
//
//   taskset -c 1 build/release/tests/benchmarks/ik_block_benchmark
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <ctime>
#include <numbers>
#include <string>
#include <vector>

#include <kdl/chainiksolverpos_lma.hpp>

#include "../systems/manipulator/kdl_chain.h"
#include "rled/systems/manipulator/forward_kinematics.h"
#include "rled/systems/manipulator/ik_solver.h"
#include "rled/systems/parsers/load_robot.h"

namespace {

using namespace rled::manipulator;
using rled::manipulator::testing::ToKdl;
using rled::manipulator::testing::ToKdlChain;

constexpr int kSamples = 4000;  // 4 s at 1 ms
constexpr int kUpdateEvery = 100;  // the scenarios' unwrap period, 0.1 s

double ThreadCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

struct Query {
  Eigen::Isometry3d pose;
  JointVectord seed, q_true;
};

// The path of tests/systems/manipulator/joint_space_reference_test.cc (elbow bent, wrist
// away from q5 = 0), and the block's reference rule for the seeds.
std::vector<Query> BlockQueries(const Chain& chain, double max_seed_offset) {
  const double move_at = std::min(std::numbers::pi / 4, max_seed_offset / 2);
  const double centre[6] = {0.0, 0.4, 1.5, 0.2, 1.5, 0.0}, amplitude[6] = {0.9, 0.3, 0.4, 0.5, 0.3, 0.6},
               omega[6] = {1.0, 1.3, 0.9, 1.7, 1.1, 2.0};
  Workspace<double> ws(chain);
  std::vector<Query> queries;
  JointVectord reference(6);
  for (int k = 0; k < kSamples; ++k) {
    const double t = 1e-3 * k;
    JointVectord q(6);
    for (int j = 0; j < 6; ++j) q[j] = centre[j] + amplitude[j] * std::sin(omega[j] * t + 0.3 * j);
    if (k == 0) reference = q;
    if (k % kUpdateEvery == 0 && (q - reference).cwiseAbs().maxCoeff() >= move_at) reference = q;
    queries.push_back({ToolPose(chain, ws, q), reference, q});
  }
  return queries;
}

void BM_IkBlockSolve(benchmark::State& state) {
  const Chain chain =
      rled::parsers::LoadRobot(std::string(RLED_SOURCE_DIR) + "/tests/diagrams/data/offset_wrist.urdf", "base_link",
                               "tool0")
          .chain;
  const LevenbergMarquardtIkSolver solver(chain);
  const std::vector<Query> queries = BlockQueries(chain, solver.max_seed_offset());
  const auto scratch = solver.MakeScratch();
  const KDL::Chain kdl = ToKdlChain(chain);
  // KDL's eps is on its weighted error's norm; 1e-12 is below what its iteration reaches
  // in double precision on this arm, 1e-10 is the tightest that converges everywhere.
  KDL::ChainIkSolverPos_LMA lma(kdl, Eigen::Matrix<double, 6, 1>::Ones(), 1e-10, 500);
  std::vector<KDL::Frame> kdl_poses;
  std::vector<KDL::JntArray> kdl_seeds;
  for (const Query& query : queries) {
    kdl_poses.push_back(ToKdl(query.pose));
    kdl_seeds.push_back(ToKdl(query.seed));
  }
  double rled_s = 0.0, kdl_s = 0.0, worst_q = 0.0, worst_kdl_q = 0.0;
  long calls = 0, failures = 0, kdl_failures = 0;
  JointVectord q(6);
  KDL::JntArray out(6);
  std::string why;
  for (auto _ : state) {
    double start = ThreadCpuSeconds();
    for (const Query& query : queries) {
      if (!solver.Solve(query.pose, query.seed, scratch.get(), q, why)) ++failures;
      benchmark::DoNotOptimize(q.data());
      worst_q = std::max(worst_q, (q - query.q_true).cwiseAbs().maxCoeff());
    }
    rled_s += ThreadCpuSeconds() - start;
    start = ThreadCpuSeconds();
    for (size_t i = 0; i < queries.size(); ++i) {
      if (lma.CartToJnt(kdl_seeds[i], kdl_poses[i], out) < 0) ++kdl_failures;
      benchmark::DoNotOptimize(out.data.data());
    }
    kdl_s += ThreadCpuSeconds() - start;
    for (int j = 0; j < 6; ++j) {
      worst_kdl_q = std::max(worst_kdl_q, std::abs(out(static_cast<unsigned>(j)) - queries.back().q_true[j]));
    }
    calls += static_cast<long>(queries.size());
  }
  const double n = static_cast<double>(std::max(calls, 1L));
  state.counters["failure_rate"] = static_cast<double>(failures) / n;
  state.counters["max_q_error_rad"] = worst_q;
  state.counters["us_per_call"] = 1e6 * rled_s / n;
  state.counters["kdl_lma_failure_rate"] = static_cast<double>(kdl_failures) / n;
  state.counters["kdl_lma_last_q_error_rad"] = worst_kdl_q;
  state.counters["kdl_lma_us_per_call"] = 1e6 * kdl_s / n;
  state.counters["kdl_lma_over_rled"] = kdl_s / std::max(rled_s, 1e-12);
  state.SetLabel("offset_wrist, seeds of the IK block's unwrap reference, rled 1e-12, KDL LMA eps 1e-10");
}

BENCHMARK(BM_IkBlockSolve)->Iterations(5)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
