#include "rled/diagrams/tuning/mpi_evaluator.h"

#include <mpi.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <exception>
#include <future>
#include <map>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <vector>

namespace rled::tuning {
namespace {

constexpr int kTagWork = 1, kTagResult = 2, kTagStop = 3;

// EvaluationResult ↔ bytes (same binary on every rank).
class Bytes {
 public:
  std::vector<char> data;
  template <class T>
  void Put(const T& x) {
    const std::size_t at = data.size();
    data.resize(at + sizeof(T));
    std::memcpy(data.data() + at, &x, sizeof(T));
  }
  void PutVector(const std::vector<double>& v) {
    Put(static_cast<std::int64_t>(v.size()));
    for (double x : v) Put(x);
  }
  template <class T>
  T Get() {
    if (pos_ + sizeof(T) > data.size()) throw std::runtime_error("mpi: truncated evaluation result");
    T x;
    std::memcpy(&x, data.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return x;
  }
  std::vector<double> GetVector() {
    const auto n = Get<std::int64_t>();
    std::vector<double> v(static_cast<std::size_t>(n));
    for (double& x : v) x = Get<double>();
    return v;
  }

 private:
  std::size_t pos_ = 0;
};

std::vector<char> Serialize(const EvaluationResult& r) {
  Bytes b;
  b.PutVector(r.parameters);
  b.PutVector(r.terms);
  b.PutVector(r.constraints);
  b.Put(r.cost);
  b.Put(r.penalized_cost);
  b.Put(static_cast<std::int8_t>(r.feasible));
  b.Put(static_cast<std::int8_t>(r.failed));
  b.Put(r.wall_time_s);
  b.Put(static_cast<std::int64_t>(r.failure.size()));
  b.data.insert(b.data.end(), r.failure.begin(), r.failure.end());
  return std::move(b.data);
}

EvaluationResult Deserialize(std::vector<char> data) {
  Bytes b;
  b.data = std::move(data);
  EvaluationResult r;
  r.parameters = b.GetVector();
  r.terms = b.GetVector();
  r.constraints = b.GetVector();
  r.cost = b.Get<double>();
  r.penalized_cost = b.Get<double>();
  r.feasible = b.Get<std::int8_t>() != 0;
  r.failed = b.Get<std::int8_t>() != 0;
  r.wall_time_s = b.Get<double>();
  const auto n = b.Get<std::int64_t>();
  for (std::int64_t i = 0; i < n; ++i) r.failure += b.Get<char>();
  return r;
}

struct Request {
  std::vector<double> parameters;
  std::promise<EvaluationResult> result;
};

// The backend the search threads see: a queue the dispatcher drains.
class QueueBackend final : public EvaluationBackend {
 public:
  EvaluationResult Evaluate(const std::vector<double>& parameters) const override {
    auto request = std::make_shared<Request>();
    request->parameters = parameters;
    std::future<EvaluationResult> future = request->result.get_future();
    {
      std::lock_guard<std::mutex> lock(mutex_);
      queue_.push_back(request);
    }
    cv_.notify_one();
    return future.get();
  }
  std::shared_ptr<Request> Pop(std::chrono::microseconds wait) const {
    std::unique_lock<std::mutex> lock(mutex_);
    if (queue_.empty()) cv_.wait_for(lock, wait);
    if (queue_.empty()) return nullptr;
    std::shared_ptr<Request> r = queue_.front();
    queue_.pop_front();
    return r;
  }
  void Wake() const { cv_.notify_all(); }

 private:
  mutable std::mutex mutex_;
  mutable std::condition_variable cv_;
  mutable std::deque<std::shared_ptr<Request>> queue_;
};

void Serve(const EvaluationBackend& local) {
  while (true) {
    MPI_Status status;
    MPI_Probe(0, MPI_ANY_TAG, MPI_COMM_WORLD, &status);
    if (status.MPI_TAG == kTagStop) {
      MPI_Recv(nullptr, 0, MPI_BYTE, 0, kTagStop, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      return;
    }
    int count = 0;
    MPI_Get_count(&status, MPI_DOUBLE, &count);
    std::vector<double> x(static_cast<std::size_t>(count));
    MPI_Recv(x.data(), count, MPI_DOUBLE, 0, kTagWork, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    std::vector<char> bytes = Serialize(local.Evaluate(x));
    MPI_Send(bytes.data(), static_cast<int>(bytes.size()), MPI_BYTE, 0, kTagResult, MPI_COMM_WORLD);
  }
}

}  // namespace

// PMPI_Comm_rank and PMPI_Finalize, not MPI_*: Debian's sequential MUMPS (linked through
// Ipopt, rled::manipulator) exports stub MPI_Init, MPI_Comm_rank, MPI_Finalize and
// MPI_Wtime that come before OpenMPI's on the link line; with them every rank would be
// rank 0 and MPI would never be finalized. The PMPI_ names are OpenMPI's only.
MpiSession::MpiSession(int* argc, char*** argv) {
  int provided = 0;
  MPI_Init_thread(argc, argv, MPI_THREAD_FUNNELED, &provided);
  PMPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

MpiSession::~MpiSession() { PMPI_Finalize(); }

bool LaunchedByMpirun() {
  return std::getenv("OMPI_COMM_WORLD_SIZE") != nullptr || std::getenv("PMI_SIZE") != nullptr ||
         std::getenv("PMIX_RANK") != nullptr;
}

std::optional<TuningOutcome> RunWithMpi(const MpiSession& session, const EvaluationBackend& local,
                                        const std::function<TuningOutcome(const EvaluationBackend&)>& coordinate) {
  if (session.rank() != 0) {
    Serve(local);
    return std::nullopt;
  }
  if (session.size() == 1) return coordinate(local);

  QueueBackend queue;
  std::atomic<bool> done{false};
  std::optional<TuningOutcome> outcome;
  std::exception_ptr error;
  std::thread coordinator([&] {
    try {
      outcome = coordinate(queue);
    } catch (...) {
      error = std::current_exception();
    }
    done = true;
    queue.Wake();
  });

  std::vector<int> idle;
  for (int r = session.size() - 1; r >= 1; --r) idle.push_back(r);
  std::map<int, std::shared_ptr<Request>> in_flight;
  while (!(done && in_flight.empty())) {
    // Hand out work while a worker is idle.
    while (!idle.empty()) {
      std::shared_ptr<Request> r = queue.Pop(in_flight.empty() ? std::chrono::microseconds(2000)
                                                               : std::chrono::microseconds(0));
      if (!r) break;
      const int worker = idle.back();
      idle.pop_back();
      MPI_Send(r->parameters.data(), static_cast<int>(r->parameters.size()), MPI_DOUBLE, worker, kTagWork,
               MPI_COMM_WORLD);
      in_flight[worker] = r;
    }
    if (in_flight.empty()) continue;
    int flag = 0;
    MPI_Status status;
    MPI_Iprobe(MPI_ANY_SOURCE, kTagResult, MPI_COMM_WORLD, &flag, &status);
    if (!flag) {
      std::this_thread::sleep_for(std::chrono::microseconds(200));  // a run takes ~0.1 s: do not spin
      continue;
    }
    int count = 0;
    MPI_Get_count(&status, MPI_BYTE, &count);
    std::vector<char> bytes(static_cast<std::size_t>(count));
    MPI_Recv(bytes.data(), count, MPI_BYTE, status.MPI_SOURCE, kTagResult, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    auto it = in_flight.find(status.MPI_SOURCE);
    it->second->result.set_value(Deserialize(std::move(bytes)));
    in_flight.erase(it);
    idle.push_back(status.MPI_SOURCE);
  }
  coordinator.join();
  for (int r = 1; r < session.size(); ++r) MPI_Send(nullptr, 0, MPI_BYTE, r, kTagStop, MPI_COMM_WORLD);
  if (error) std::rethrow_exception(error);
  return outcome;
}

}  // namespace rled::tuning
