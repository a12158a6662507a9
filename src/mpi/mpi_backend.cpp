#include "mpi/mpi_backend.hpp"

#include <mpi.h>

#include <algorithm>
#include <cassert>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <type_traits>

namespace pdw {
namespace {

// Messages between rank 0 and one other rank. MPI keeps them in order between a pair of ranks, so a
// stop that crossed a finished batch's results is read (and ignored) before the next batch.
enum Tag : int {
  kConfigs = 1,  ///< 0 -> rank: the configs tasks refer to, each as (uint64 length, YAML text)
  kBatch = 2,    ///< 0 -> rank: EvaluationTask[]
  kResults = 3,  ///< rank -> 0: Evaluation[], one per task of the batch; empty when abandoned
  kStop = 4,     ///< 0 -> rank: abandon the batch in hand
  kQuit = 5,     ///< 0 -> rank: leave ServeEvaluations
  kTrialContext = 6,  ///< 0 -> rank: the trial kind and context later kTrials refer to, as two strings
  kTrials = 7,        ///< 0 -> rank: int[2] {first, count}, a range of trial indices
  kTrialResults = 8,  ///< rank -> 0: each trial's outcome of the range, as strings; empty when abandoned
};

// NOTE: tasks and results travel as raw bytes: every rank runs the same pdw binary on the same
// architecture (a homogeneous job), so the bytes are the values, bit for bit, at no encoding cost.
static_assert(std::is_trivially_copyable_v<EvaluationTask>);
static_assert(std::is_trivially_copyable_v<Evaluation>);

// After a stop, how long rank 0 waits for the ranks to hand back their batches; a rank that has
// not answered by then is taken to be dead or hung, and the job is aborted naming it.
constexpr auto kDrainTimeout = std::chrono::seconds(10);

/// Waits between polls of MPI without holding a core: OpenMPI's blocking calls spin, which would
/// take a core from the evaluation threads on the same node. The sleep doubles from 20 us after a
/// message up to 250 us, so an answer that comes at once is taken at once, and a rank waiting
/// through a long batch wakes 4,000 times a second (about 1% of a core).
class IdlePoll {
 public:
  void Activity() { sleep_ = kFirst; }
  void Wait() {
    std::this_thread::sleep_for(sleep_);
    sleep_ = std::min(2 * sleep_, kLongest);
  }

 private:
  static constexpr std::chrono::microseconds kFirst{20}, kLongest{250};
  std::chrono::microseconds sleep_ = kFirst;
};

/// Appends `s` as (uint64 length, bytes): the framing of every list of strings sent.
void AppendString(std::string& out, const std::string& s) {
  const std::uint64_t n = s.size();
  out.append(reinterpret_cast<const char*>(&n), sizeof n);
  out += s;
}

std::string EncodeStrings(std::span<const std::string> strings) {
  std::string out;
  for (const std::string& s : strings) AppendString(out, s);
  return out;
}

std::vector<std::string> DecodeStrings(const char* data, std::size_t size) {
  std::vector<std::string> strings;
  std::size_t at = 0;
  while (at + sizeof(std::uint64_t) <= size) {
    std::uint64_t n = 0;
    std::memcpy(&n, data + at, sizeof n);
    at += sizeof n;
    assert(at + n <= size);
    strings.emplace_back(data + at, n);
    at += n;
  }
  assert(at == size);
  return strings;
}

std::vector<Config> DecodeConfigs(const std::vector<char>& msg) {
  std::vector<Config> configs;
  for (const std::string& yaml : DecodeStrings(msg.data(), msg.size())) {
    configs.push_back(ParseConfig(yaml, "the config from rank 0"));
    // The evaluation is a function of the config: the copy must be the same config, exactly.
    assert(ToYaml(configs.back()) == yaml);
  }
  return configs;
}

// NOTE: CPU time of this thread, not wall time: on an oversubscribed node rank 0 is often
// descheduled, and wall time would count the other ranks' work as its own.
double ThreadCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

[[noreturn]] void AbortJob(const std::string& why) {
  std::fprintf(stderr, "pdw: %s\n", why.c_str());
  std::fflush(stderr);
  MPI_Abort(MPI_COMM_WORLD, 1);
  std::abort();  // MPI_Abort does not return
}

/// Rank 0's side of a stop, the same in EvaluateAll and RunTrials: once a stop is asked for (or a
/// rank abandoned its work), every rank still holding work is told to stop; a rank that has not
/// handed its work back kDrainTimeout later ends the job, named.
class StopDrain {
 public:
  bool stopping() const { return stopping_; }
  /// Called each idle turn of the dispatch loop; `busy(r)`: rank r still holds work. `what` names
  /// the work in the abort message ("its batch", "its trials"), `then` what ending the job means.
  template <class Busy>
  void Turn(bool stop_now, int ranks, const Busy& busy, const std::string& what, const std::string& then) {
    if (!stopping_ && stop_now) {
      stopping_ = true;
      deadline_ = std::chrono::steady_clock::now() + kDrainTimeout;
      for (int r = 1; r < ranks; ++r) {
        if (busy(r)) MPI_Isend(nullptr, 0, MPI_BYTE, r, kStop, MPI_COMM_WORLD, &stops_.emplace_back());
      }
    }
    if (stopping_ && std::chrono::steady_clock::now() > deadline_) {
      for (int r = 1; r < ranks; ++r) {
        if (busy(r)) {
          AbortJob("rank " + std::to_string(r) + " did not hand back " + what + " within " +
                   std::to_string(kDrainTimeout.count()) + " s of the stop; " + then);
        }
      }
    }
  }
  /// Waits for the stop messages still in flight (before the loop's function returns).
  void Finish() { MPI_Waitall(static_cast<int>(stops_.size()), stops_.data(), MPI_STATUSES_IGNORE); }

 private:
  bool stopping_ = false;
  std::chrono::steady_clock::time_point deadline_;
  std::vector<MPI_Request> stops_;
};

}  // namespace

int BatchSize(int tasks, int ranks, int threads) {
  const int per_rank = (tasks + ranks - 1) / std::max(1, ranks);
  int b = (tasks + 4 * ranks - 1) / std::max(1, 4 * ranks);
  b = std::min(b, 8 * threads);
  b = std::max(b, std::min(threads, per_rank));
  return std::max(1, b);
}

MpiBackend::MpiBackend(const MpiSession& session, int local_workers)
    : session_(session), local_(local_workers), threads_(session.size(), 0), evaluated_(session.size(), 0), trials_(session.size(), 0) {
  assert(session.rank() == 0);
  const int mine = 0;
  MPI_Gather(&mine, 1, MPI_INT, threads_.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
}

MpiBackend::~MpiBackend() {
  for (int r = 1; r < session_.size(); ++r) MPI_Send(nullptr, 0, MPI_BYTE, r, kQuit, MPI_COMM_WORLD);
}

std::string MpiBackend::Describe() const {
  if (session_.size() == 1) return local_.Describe();
  int all = 0;
  for (int t : threads_) all += t;
  return std::to_string(session_.size()) + " ranks (" + std::to_string(session_.size() - 1) + " evaluating, " +
         std::to_string(all) + " workers in all)";
}

std::string MpiBackend::WorkReport() const {
  if (session_.size() == 1) return "";
  std::string s;
  for (const auto* counts : {&evaluated_, &trials_}) {
    if (std::all_of(counts->begin(), counts->end(), [](long long n) { return n == 0; })) continue;
    s += s.empty() ? "" : "; ";
    s += counts == &evaluated_ ? "evaluations by rank:" : "trials by rank:";
    for (int r = 1; r < session_.size(); ++r) s += (r > 1 ? ", " : " ") + std::to_string(r) + ": " + std::to_string((*counts)[r]);
  }
  if (s.empty()) s = "evaluations by rank: none";
  char busy[64];
  // NOTE: the median, not the mean: on a loaded machine a few batches include the time the whole
  // VM was descheduled, and the mean would report those.
  std::vector<float> b = busy_;
  std::nth_element(b.begin(), b.begin() + static_cast<std::ptrdiff_t>(b.size() / 2), b.end());
  std::snprintf(busy, sizeof busy, ", rank 0 busy %.1f us a batch", b.empty() ? 0.0 : 1e6 * b[b.size() / 2]);
  return s + " (" + std::to_string(batches_) + " batches" + busy + ")";
}

void MpiBackend::SendConfigs(std::span<const Config> configs) {
  std::vector<std::string> yaml;
  for (const Config& c : configs) yaml.push_back(ToYaml(c));
  if (yaml == sent_configs_) return;
  const std::string msg = EncodeStrings(yaml);
  std::vector<MPI_Request> sends(session_.size() - 1, MPI_REQUEST_NULL);
  for (int r = 1; r < session_.size(); ++r) {
    MPI_Isend(msg.data(), static_cast<int>(msg.size()), MPI_BYTE, r, kConfigs, MPI_COMM_WORLD, &sends[r - 1]);
  }
  MPI_Waitall(static_cast<int>(sends.size()), sends.data(), MPI_STATUSES_IGNORE);
  sent_configs_ = std::move(yaml);
}

bool MpiBackend::EvaluateAll(std::span<const Config> configs, std::span<const EvaluationTask> tasks,
                             std::span<Evaluation> results, const std::atomic<bool>& stop) {
  assert(results.size() == tasks.size());
  const int ranks = session_.size();
  if (ranks == 1) return local_.EvaluateAll(configs, tasks, results, stop);
  SendConfigs(configs);

  struct Slot {
    std::size_t first = 0, count = 0;  // the batch in hand: tasks[first, first + count)
    std::vector<Evaluation> buffer;
    MPI_Request sent = MPI_REQUEST_NULL;  // the batch's own message
    bool busy = false;
  };
  std::vector<Slot> slots(ranks);
  std::vector<MPI_Request> requests(ranks - 1, MPI_REQUEST_NULL);  // requests[r - 1]: rank r's results
  std::size_t next = 0;
  // NOTE: MPI_Isend, not MPI_Send: OpenMPI's shared-memory MPI_Send of a batch waits until the rank
  // polls (up to 100 us of rank 0's CPU, spinning); a non-blocking send costs about 2 us.
  auto dispatch = [&](int r) {
    if (next >= tasks.size()) return;
    Slot& s = slots[r];
    s.first = next;
    s.count = std::min<std::size_t>(BatchSize(static_cast<int>(tasks.size()), ranks - 1, threads_[r]),
                                    tasks.size() - next);
    s.buffer.resize(s.count);
    s.busy = true;
    next += s.count;
    MPI_Irecv(s.buffer.data(), static_cast<int>(s.count * sizeof(Evaluation)), MPI_BYTE, r, kResults,
              MPI_COMM_WORLD, &requests[r - 1]);
    MPI_Isend(tasks.data() + s.first, static_cast<int>(s.count * sizeof(EvaluationTask)), MPI_BYTE, r, kBatch,
              MPI_COMM_WORLD, &s.sent);
  };
  for (int r = 1; r < ranks; ++r) dispatch(r);

  bool abandoned = false;
  StopDrain drain;
  IdlePoll poll;
  auto busy = [&] { return std::any_of(slots.begin(), slots.end(), [](const Slot& s) { return s.busy; }); };
  while (busy()) {
    int index = MPI_UNDEFINED, done = 0;
    MPI_Status status;
    MPI_Testany(ranks - 1, requests.data(), &index, &done, &status);
    if (done && index != MPI_UNDEFINED) {
      const double busy_from = ThreadCpuSeconds();
      const int r = index + 1;
      Slot& s = slots[r];
      int bytes = 0;
      MPI_Get_count(&status, MPI_BYTE, &bytes);
      MPI_Wait(&s.sent, MPI_STATUS_IGNORE);  // done: the rank answered it
      s.busy = false;
      if (static_cast<std::size_t>(bytes) == s.count * sizeof(Evaluation)) {
        std::copy(s.buffer.begin(), s.buffer.end(), results.begin() + static_cast<std::ptrdiff_t>(s.first));
        evaluated_[r] += static_cast<long long>(s.count);
        ++batches_;
      } else {
        abandoned = true;  // the rank was stopped by a signal of its own
      }
      if (!drain.stopping() && !abandoned) dispatch(r);
      poll.Activity();
      busy_.push_back(static_cast<float>(ThreadCpuSeconds() - busy_from));
      continue;
    }
    drain.Turn(abandoned || stop.load(), ranks, [&](int r) { return slots[r].busy; }, "its batch",
               "ending the job (the last checkpoint is intact)");
    poll.Wait();
  }
  drain.Finish();
  return !drain.stopping() && !abandoned && !stop.load();
}

void MpiBackend::SendTrialContext(const TrialBatch& batch) {
  const std::string msg = EncodeStrings(std::vector<std::string>{batch.kind, batch.context});
  if (trials_sent_ && msg == sent_trials_) return;
  std::vector<MPI_Request> sends(session_.size() - 1, MPI_REQUEST_NULL);
  for (int r = 1; r < session_.size(); ++r) {
    MPI_Isend(msg.data(), static_cast<int>(msg.size()), MPI_BYTE, r, kTrialContext, MPI_COMM_WORLD, &sends[r - 1]);
  }
  MPI_Waitall(static_cast<int>(sends.size()), sends.data(), MPI_STATUSES_IGNORE);
  sent_trials_ = msg;
  trials_sent_ = true;
}

// NOTE: the same dispatch as EvaluateAll's, but outcomes are strings of any length, so rank 0 probes
// for each answer and receives it at its size instead of posting a receive of a known size first.
// A trial is far costlier (whole strides, seconds) than the probe.
bool MpiBackend::RunTrials(const TrialBatch& batch, std::span<std::string> out, const std::atomic<bool>& stop) {
  assert(out.size() == static_cast<std::size_t>(batch.count));
  const int ranks = session_.size();
  if (ranks == 1) return local_.RunTrials(batch, out, stop);
  SendTrialContext(batch);

  struct Slot {
    int range[2] = {0, 0};  // the range in hand: trials [range[0], range[0] + range[1]), and its message
    MPI_Request sent = MPI_REQUEST_NULL;
    bool busy = false;
  };
  std::vector<Slot> slots(ranks);
  int next = 0;
  auto dispatch = [&](int r) {
    if (next >= batch.count) return;
    Slot& s = slots[r];
    s.range[0] = next;
    s.range[1] = std::min(BatchSize(batch.count, ranks - 1, threads_[r]), batch.count - next);
    s.busy = true;
    next += s.range[1];
    MPI_Isend(s.range, 2, MPI_INT, r, kTrials, MPI_COMM_WORLD, &s.sent);
  };
  for (int r = 1; r < ranks; ++r) dispatch(r);

  bool abandoned = false;
  StopDrain drain;
  IdlePoll poll;
  auto busy = [&] { return std::any_of(slots.begin(), slots.end(), [](const Slot& s) { return s.busy; }); };
  while (busy()) {
    int waiting = 0;
    MPI_Status status;
    MPI_Iprobe(MPI_ANY_SOURCE, kTrialResults, MPI_COMM_WORLD, &waiting, &status);
    if (waiting) {
      const double busy_from = ThreadCpuSeconds();
      const int r = status.MPI_SOURCE;
      Slot& s = slots[r];
      assert(r > 0 && r < ranks && s.busy);
      int bytes = 0;
      MPI_Get_count(&status, MPI_BYTE, &bytes);
      std::vector<char> msg(static_cast<std::size_t>(bytes));
      MPI_Recv(msg.data(), bytes, MPI_BYTE, r, kTrialResults, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      MPI_Wait(&s.sent, MPI_STATUS_IGNORE);  // done: the rank answered it
      s.busy = false;
      std::vector<std::string> outcomes = DecodeStrings(msg.data(), msg.size());
      if (outcomes.size() == static_cast<std::size_t>(s.range[1]) && bytes > 0) {
        std::move(outcomes.begin(), outcomes.end(), out.begin() + s.range[0]);
        trials_[r] += s.range[1];
        ++batches_;
      } else {
        abandoned = true;  // the rank was stopped by a signal of its own
      }
      if (!drain.stopping() && !abandoned) dispatch(r);
      poll.Activity();
      busy_.push_back(static_cast<float>(ThreadCpuSeconds() - busy_from));
      continue;
    }
    drain.Turn(abandoned || stop.load(), ranks, [&](int r) { return slots[r].busy; }, "its trials",
               "ending the job");
    poll.Wait();
  }
  drain.Finish();
  return !drain.stopping() && !abandoned && !stop.load();
}

namespace {

/// Runs `job(batch_stop)` on a thread of its own while this thread (the only one that calls MPI,
/// MPI_THREAD_FUNNELED) listens for a stop from rank 0 and for this process's own signal; returns
/// what the job returned (false: stopped).
bool RunListening(const std::function<bool(const std::atomic<bool>& batch_stop)>& job, const std::atomic<bool>& stop) {
  std::atomic<bool> batch_stop{stop.load()};
  std::mutex m;
  std::condition_variable cv;
  bool finished = false, complete = false;
  std::jthread working([&] {
    const bool ok = job(batch_stop);
    std::lock_guard lock(m);
    complete = ok;
    finished = true;
    cv.notify_one();
  });
  std::unique_lock lock(m);
  // NOTE: 5 ms: the stop needs answering within a fraction of a second, not faster; the batch's
  // end wakes this thread at once.
  while (!cv.wait_for(lock, std::chrono::milliseconds(5), [&] { return finished; })) {
    if (stop.load()) batch_stop = true;
    int stop_sent = 0;
    MPI_Iprobe(0, kStop, MPI_COMM_WORLD, &stop_sent, MPI_STATUS_IGNORE);
    if (stop_sent) {
      MPI_Recv(nullptr, 0, MPI_BYTE, 0, kStop, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      batch_stop = true;
    }
  }
  lock.unlock();
  working.join();
  return complete;
}

}  // namespace

void ServeEvaluations(const MpiSession& session, int workers, const std::atomic<bool>& stop) {
  assert(session.rank() != 0);
  MPI_Gather(&workers, 1, MPI_INT, nullptr, 1, MPI_INT, 0, MPI_COMM_WORLD);
  ThreadBackend threads(workers);
  std::vector<Config> configs;
  std::string trial_kind, trial_context;  // of the trials rank 0 sends next
  // The last answer (evaluations or trial outcomes), in flight to rank 0 until `answering` is done.
  std::vector<Evaluation> answer;
  std::string trial_answer;
  MPI_Request answering = MPI_REQUEST_NULL;
  IdlePoll poll;
  const std::string me = "rank " + std::to_string(session.rank());
  while (true) {
    int waiting = 0;
    MPI_Status status;
    MPI_Iprobe(0, MPI_ANY_TAG, MPI_COMM_WORLD, &waiting, &status);
    if (!waiting) {
      int answered = 0;
      MPI_Test(&answering, &answered, MPI_STATUS_IGNORE);  // lets the answer go out while idle
      poll.Wait();
      continue;
    }
    int bytes = 0;
    MPI_Get_count(&status, MPI_BYTE, &bytes);
    std::vector<char> msg(static_cast<std::size_t>(bytes));
    MPI_Recv(msg.data(), bytes, MPI_BYTE, 0, status.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    poll.Activity();
    // Completes at once: rank 0 takes every answer before it sends anything but a stop, and it
    // keeps polling while it stops.
    MPI_Wait(&answering, MPI_STATUS_IGNORE);
    if (status.MPI_TAG == kQuit) return;
    if (status.MPI_TAG == kStop) continue;  // it crossed the results of the batch it was meant for
    if (status.MPI_TAG == kConfigs) {
      try {
        configs = DecodeConfigs(msg);
      } catch (const std::exception& e) {  // a bug: rank 0 sends only configs it wrote itself
        AbortJob(me + " cannot read the config from rank 0: " + e.what());
      }
      continue;
    }
    if (status.MPI_TAG == kTrialContext) {
      std::vector<std::string> parts = DecodeStrings(msg.data(), msg.size());
      if (parts.size() != 2) AbortJob(me + " was sent a trial context of " + std::to_string(parts.size()) + " parts");
      trial_kind = std::move(parts[0]);
      trial_context = std::move(parts[1]);
      continue;
    }
    if (status.MPI_TAG == kTrials) {
      int range[2] = {0, 0};
      if (msg.size() != sizeof range) AbortJob(me + " was sent a trial range of " + std::to_string(msg.size()) + " bytes");
      std::memcpy(range, msg.data(), sizeof range);
      std::vector<std::string> outcomes(static_cast<std::size_t>(std::max(0, range[1])));
      std::string error;
      const bool complete = RunListening(
          [&](const std::atomic<bool>& batch_stop) {
            try {
              // Built here, not on the listening thread: the first batch of a context may simulate a life.
              const TrialFunction& f = TrialFunctionFor(trial_kind, trial_context);
              return RunTrialsOnThreads(f, range[0], range[1], threads.workers(), outcomes, batch_stop);
            } catch (const std::exception& e) {
              error = e.what();
              return false;
            }
          },
          stop);
      // A trial that throws is a bug (bad input is refused on rank 0 before any work): end the job.
      if (!error.empty()) AbortJob(me + ": trial '" + trial_kind + "' failed: " + error);
      trial_answer = complete ? EncodeStrings(outcomes) : std::string{};
      MPI_Isend(trial_answer.data(), static_cast<int>(trial_answer.size()), MPI_BYTE, 0, kTrialResults, MPI_COMM_WORLD,
                &answering);
      poll.Activity();
      continue;
    }
    assert(status.MPI_TAG == kBatch);
    std::vector<EvaluationTask> tasks(msg.size() / sizeof(EvaluationTask));
    std::memcpy(tasks.data(), msg.data(), tasks.size() * sizeof(EvaluationTask));
    for (const EvaluationTask& t : tasks) {
      if (t.config < 0 || static_cast<std::size_t>(t.config) >= configs.size()) {
        AbortJob(me + " was sent a task for config " + std::to_string(t.config) + " of " +
                 std::to_string(configs.size()));
      }
      // evaluation.noise: a noisy sample names its individual, and its config has that many samples.
      if (t.noise_sample >= 0 &&
          (t.individual < 0 || t.noise_sample >= configs[static_cast<std::size_t>(t.config)].evaluation.noise.samples)) {
        AbortJob(me + " was sent noisy sample " + std::to_string(t.noise_sample) + " of individual " +
                 std::to_string(t.individual) + " for a config with " +
                 std::to_string(configs[static_cast<std::size_t>(t.config)].evaluation.noise.samples) + " samples");
      }
    }
    std::vector<Evaluation> results(tasks.size());
    const bool complete = RunListening(
        [&](const std::atomic<bool>& batch_stop) { return threads.EvaluateAll(configs, tasks, results, batch_stop); },
        stop);
    // Not MPI_Send: it would spin until rank 0 polls (see dispatch in MpiBackend::EvaluateAll).
    answer = complete ? std::move(results) : std::vector<Evaluation>{};
    MPI_Isend(answer.data(), static_cast<int>(answer.size() * sizeof(Evaluation)), MPI_BYTE, 0, kResults,
              MPI_COMM_WORLD, &answering);
    poll.Activity();
  }
}

}  // namespace pdw
