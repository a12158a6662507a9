// pdw evolve under mpirun: the same run files for any number of ranks and threads, a resume under
// another rank count, a rank killed mid-run, SIGTERM, and bad input refused once. Every test runs
// the pdw binary as a user would, oversubscribed on this machine.

#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "support/command.hpp"
#include "support/process.hpp"
#include "support/run_files.hpp"

namespace fs = std::filesystem;
using pdw::testing_support::ExpectSameRun;
using pdw::testing_support::RunCommand;

namespace {

// NOTE: CI runs as root, and OpenMPI's mpirun refuses root unless both variables say yes. They are
// set here, for every mpirun this program starts, rather than as a ctest ENVIRONMENT property.
const bool kRootAllowed = [] {
  pdw::testing_support::AllowMpirunAsRoot();
  return true;
}();

// Small enough for seconds a run, large enough that generations overlap several batches per rank:
// P = 16 with four generations, bodies of up to 2 s of simulated life.
constexpr const char* kTinyRun =
    "world: {slope_deg: 10}\n"
    "simulation: {max_time: 2}\n"
    "evolution: {population: 16, generations: 5, seed: 11}\n";

// A longer run for the interruption tests: they must catch it between its first and last checkpoint.
// NOTE: r_foot's range as it was when these runs were sized: with today's narrower default the
// population converges in a few generations, every body is reused, and a run ends before the
// tests that interrupt it can.
// NOTE: SIGTERM to mpirun (Open MPI 4.1) reaches the ranks only after odls_base_sigkill_timeout,
// 1 s: mpirun sends SIGCONT, waits 1 s, sends SIGTERM, and SIGKILL 1 s after that (seen with
// strace). The run must outlast that second by a wide margin on a fast idle machine: 12
// generations did not (about 1 s left after the second generation), 24 leave about 3.5 s.
constexpr int kLongerGenerations = 24;
constexpr const char* kLongerRun =
    "world: {slope_deg: 10}\n"
    "simulation: {max_time: 4}\n"
    "evolution: {population: 24, generations: 24, seed: 12}\n"
    "genes: {r_foot: {min: 0.02, max: 0.3}}\n";

fs::path Scratch() {
  static const fs::path d = pdw::testing_support::ScratchRoot("pdw_mpi_test");
  fs::create_directories(d);
  return d;
}

fs::path WriteConfig(const std::string& name, const char* text) {
  const fs::path p = Scratch() / name;
  std::ofstream(p) << text;
  return p;
}

fs::path FreshDir(const std::string& name) { return pdw::testing_support::FreshDir(Scratch(), name); }

std::string Read(const fs::path& p) { return pdw::testing_support::ReadFile(p); }

int Lines(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

/// The checkpoint's state but for generations_bytes (the length of generations.csv, which holds
/// wall_time); the checksum covers that too, so it is left out with it.
nlohmann::json CheckpointState(const fs::path& run) {
  nlohmann::json j = nlohmann::json::parse(Read(run / "checkpoint.json"));
  nlohmann::json state = j.at("state");
  EXPECT_TRUE(state.contains("generations_bytes"));
  state.erase("generations_bytes");
  return state;
}

std::string Pdw() { return PDW_BINARY; }

/// The evaluations generations.csv counts (its second column), summed over the run.
int EvaluatedInRun(const fs::path& run) {
  std::stringstream in(Read(run / "generations.csv"));
  std::string line;
  std::getline(in, line);
  int sum = 0;
  while (std::getline(in, line)) sum += std::stoi(line.substr(line.find(',') + 1));
  return sum;
}

/// The closing "evaluations by rank" line: every evaluating rank did some of the work, rank 0 none,
/// and the counts add up to what the run evaluated (no batch lost or counted twice).
void ExpectEveryRankEvaluated(const std::string& out, int ranks, const fs::path& run) {
  const std::size_t at = out.find("evaluations by rank:");
  ASSERT_NE(at, std::string::npos) << out;
  std::stringstream line(out.substr(at + 20, out.find(" (", at) - at - 20));
  int sum = 0;
  for (int r = 1; r < ranks; ++r) {
    int rank = 0, count = 0;
    char colon = 0, comma = 0;
    line >> rank >> colon >> count;
    if (r + 1 < ranks) line >> comma;
    EXPECT_EQ(rank, r) << out;
    EXPECT_GT(count, 0) << "rank " << r << " evaluated nothing\n" << out;
    sum += count;
  }
  EXPECT_EQ(sum, EvaluatedInRun(run)) << out;
}

/// mpirun with N ranks on this one machine (more ranks than cores).
std::string Mpirun(int ranks, const std::string& flags = "") {
  return std::string(PDW_MPIEXEC) + " --oversubscribe " + flags + "-np " + std::to_string(ranks) + " ";
}

std::string Evolve(const fs::path& config, const fs::path& out, int workers, bool resume = false) {
  return Pdw() + " evolve --config " + config.string() + " --out " + out.string() + " --workers " +
         std::to_string(workers) + (resume ? " --resume" : "");
}

/// The threads-only run every MPI run is held against (made once per test program).
const fs::path& ThreadsReference() {
  static const fs::path d = [] {
    const fs::path out = FreshDir("threads_w1");
    const auto r = RunCommand(Evolve(WriteConfig("tiny.yaml", kTinyRun), out, 1));
    EXPECT_EQ(r.code, 0) << r.out;
    return out;
  }();
  return d;
}

/// The threads-only run of kLongerRun, for the tests that interrupt it.
const fs::path& LongerReference() {
  static const fs::path d = [] {
    const fs::path out = FreshDir("longer_whole");
    const auto r = RunCommand(Evolve(WriteConfig("longer.yaml", kLongerRun), out, 2));
    EXPECT_EQ(r.code, 0) << r.out;
    return out;
  }();
  return d;
}

/// A command started in the background through /bin/sh, in its own process group, its output in a
/// file; for the tests that signal it.
struct Background {
  pid_t pid = -1;
  fs::path log;

  Background(const std::string& command, const fs::path& log_file, const std::string& tag)
      : pid(pdw::testing_support::Spawn({"/bin/sh", "-c", "exec " + command},
                                        {log_file, /*own_process_group*/ true,
                                         {{"PDW_MPI_TEST_TAG", tag}}})),  // finds this job's ranks in /proc
        log(log_file) {}
  /// Waits for the command's end: its exit code, or -signal.
  int Wait() { return pdw::testing_support::ExitCodeOrMinusSignal(pdw::testing_support::WaitStatus(pid)); }
};

/// Waits until `dir`'s generations.csv has `rows` generations (false if `job` ended first, or after
/// 120 s).
bool WaitForGenerations(const fs::path& dir, int rows, const Background& job) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (std::chrono::steady_clock::now() < until) {
    if (Lines(Read(dir / "generations.csv")) - 1 >= rows) return true;
    if (waitpid(job.pid, nullptr, WNOHANG) != 0) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return false;
}

/// The pid of rank `rank` of the job tagged `tag`, read from /proc (-1 if none).
pid_t RankPid(const std::string& tag, int rank) {
  const std::string want_tag = "PDW_MPI_TEST_TAG=" + tag, want_rank = "OMPI_COMM_WORLD_RANK=" + std::to_string(rank);
  for (const auto& e : fs::directory_iterator("/proc")) {
    const std::string name = e.path().filename();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::ifstream in(e.path() / "environ", std::ios::binary);
    std::string var;
    bool tagged = false, ranked = false;
    while (std::getline(in, var, '\0')) {
      tagged = tagged || var == want_tag;
      ranked = ranked || var == want_rank;
    }
    if (tagged && ranked) return std::stoi(name);
  }
  return -1;
}

TEST(MpiEvolve, ThreadRunsAgreeWithEachOther) {
  const fs::path w2 = FreshDir("threads_w2");
  const auto r = RunCommand(Evolve(WriteConfig("tiny.yaml", kTinyRun), w2, 2));
  ASSERT_EQ(r.code, 0) << r.out;
  ExpectSameRun(ThreadsReference(), w2);
}

TEST(MpiEvolve, SameFilesForOneTwoThreeAndFiveRanks) {
  const fs::path config = WriteConfig("tiny.yaml", kTinyRun);
  for (int ranks : {1, 2, 3, 5}) {
    for (int workers : {1, 2}) {
      if (ranks == 5 && workers == 2) continue;  // 8 threads on 2 cores prove nothing more
      const fs::path out = FreshDir("ranks" + std::to_string(ranks) + "_w" + std::to_string(workers));
      const auto r = RunCommand(Mpirun(ranks) + Evolve(config, out, workers));
      ASSERT_EQ(r.code, 0) << r.out;
      if (ranks > 1) {
        // The banner says the job is spread over the ranks (rank 0 alone would be the same files).
        EXPECT_NE(r.out.find(std::to_string(ranks) + " ranks (" + std::to_string(ranks - 1) + " evaluating, " +
                             std::to_string((ranks - 1) * workers) + " workers in all)"),
                  std::string::npos)
            << r.out;
      }
      if (ranks > 1) ExpectEveryRankEvaluated(r.out, ranks, out);
      ExpectSameRun(ThreadsReference(), out);
      EXPECT_EQ(CheckpointState(ThreadsReference()), CheckpointState(out));
    }
  }
}

// evaluation.noise: a task carries its individual's id and its sample's number (EvaluationTask),
// and a rank's noisy life is the one a thread makes from them.
TEST(MpiEvolve, NoisyRunIsTheSameUnderRanks) {
  constexpr const char* kNoisyRun =
      "world: {slope_deg: 10}\n"
      "simulation: {max_time: 2}\n"
      "evolution: {population: 16, generations: 3, seed: 11}\n"
      "evaluation: {noise: {samples: 2, build_error: 0.02, push_impulse: 0.5, push_rate: 1, slope_sigma_deg: 0.2}}\n";
  const fs::path config = WriteConfig("noisy.yaml", kNoisyRun);
  const fs::path threads = FreshDir("noisy_w1");
  const auto t = RunCommand(Evolve(config, threads, 1));
  ASSERT_EQ(t.code, 0) << t.out;
  const fs::path ranks = FreshDir("noisy_ranks3");
  const auto r = RunCommand(Mpirun(3) + Evolve(config, ranks, 1));
  ASSERT_EQ(r.code, 0) << r.out;
  ExpectSameRun(threads, ranks);
}

TEST(MpiEvolve, ResumesUnderAnotherRankCountToTheSameFiles) {
  const fs::path config = WriteConfig("longer.yaml", kLongerRun);
  const fs::path& whole = LongerReference();
  const fs::path split = FreshDir("longer_split");
  // SIGTERM (what Slurm sends at the time limit) to mpirun, which passes it to every rank.
  Background job(Mpirun(3) + Evolve(config, split, 1), Scratch() / "split.log", "split");
  ASSERT_TRUE(WaitForGenerations(split, 1, job)) << Read(job.log);
  kill(job.pid, SIGTERM);
  const int code = job.Wait();
  const std::string log = Read(job.log);
  EXPECT_NE(code, 0) << log;
  const int done = Lines(Read(split / "generations.csv")) - 1;
  ASSERT_LT(done, kLongerGenerations) << "the run finished before the signal; make kLongerRun longer\n" << log;
  EXPECT_NE(log.find("interrupted; continue with --resume"), std::string::npos) << log;
  // Resumed on 5 ranks, then (finished) again under 2: the same files as the uninterrupted run.
  const auto r = RunCommand(Mpirun(5) + Evolve(config, split, 1, /*resume*/ true));
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("resuming"), std::string::npos) << r.out;
  ExpectSameRun(whole, split);
  const auto again = RunCommand(Mpirun(2) + Evolve(config, split, 1, true));
  EXPECT_EQ(again.code, 0) << again.out;
  EXPECT_NE(again.out.find("already complete"), std::string::npos) << again.out;
  ExpectSameRun(whole, split);
}

TEST(MpiEvolve, ARankKilledMidRunEndsTheJobNamingItAndTheRunResumes) {
  const fs::path config = WriteConfig("longer.yaml", kLongerRun);
  const fs::path& whole = LongerReference();
  const fs::path killed = FreshDir("kill_rank");
  Background job(Mpirun(4) + Evolve(config, killed, 1), Scratch() / "kill.log", "kill");
  ASSERT_TRUE(WaitForGenerations(killed, 2, job)) << Read(job.log);
  const pid_t victim = RankPid("kill", 2);
  ASSERT_GT(victim, 0);
  kill(victim, SIGKILL);
  const int code = job.Wait();
  const std::string log = Read(job.log);
  EXPECT_NE(code, 0) << log;
  EXPECT_NE(log.find("rank 2"), std::string::npos) << log;
  ASSERT_LT(Lines(Read(killed / "generations.csv")) - 1, kLongerGenerations) << log;
  // Resumed without MPI at all, from the last checkpoint the job left.
  const auto r = RunCommand(Evolve(config, killed, 2, /*resume*/ true));
  ASSERT_EQ(r.code, 0) << r.out;
  ExpectSameRun(whole, killed);
}

TEST(SlurmScript, StopsOnTheTimeLimitSignalAndResumesWhenRunAgain) {
  // scripts/slurm/evolve.sbatch outside Slurm, as docs/cluster.md says it can be tried: the
  // launcher is mpirun, and SIGTERM to the script is what Slurm's --signal=B:TERM sends it.
  const fs::path out = FreshDir("slurm_run");
  const std::string env = "env PDW=" + Pdw() + " PDW_CONFIG=" + WriteConfig("longer.yaml", kLongerRun).string() +
                          " PDW_OUT=" + out.string() + " PDW_WORKERS=1 PDW_LAUNCH='" + Mpirun(3) + "' ";
  const std::string script = std::string(PDW_SOURCE_DIR) + "/scripts/slurm/evolve.sbatch";
  Background job(env + script, Scratch() / "slurm.log", "slurm");
  ASSERT_TRUE(WaitForGenerations(out, 1, job)) << Read(job.log);
  kill(job.pid, SIGTERM);
  EXPECT_NE(job.Wait(), 0);
  const std::string log = Read(job.log);
  ASSERT_LT(Lines(Read(out / "generations.csv")) - 1, kLongerGenerations)
      << "the run finished before the signal; make kLongerRun longer\n" << log;
  EXPECT_NE(log.find("interrupted; continue with --resume"), std::string::npos) << log;
  // The requeued job: the same script, which finds the checkpoint and resumes.
  const auto r = RunCommand(env + script);
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("resuming"), std::string::npos) << r.out;
  ExpectSameRun(LongerReference(), out);
}

TEST(MpiEvolve, BadInputIsRefusedOnceOnRankZeroBeforeAnyWork) {
  const fs::path out = FreshDir("refused");
  // A config that does not exist: one line from rank 0, exit code 2, nothing written.
  // NOTE: mpirun -q: without it mpirun adds its own paragraph on the non-zero exit code.
  auto r = RunCommand(Mpirun(3, "-q ") + Evolve(Scratch() / "missing.yaml", out, 1));
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
  EXPECT_NE(r.out.find("pdw: "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("missing.yaml"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(out));
  // An option out of range: refused by the command line parser, once.
  r = RunCommand(Mpirun(3, "-q ") + Pdw() + " evolve --config x.yaml --out " + out.string() + " --workers 0");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
  EXPECT_NE(r.out.find("--workers"), std::string::npos) << r.out;
  // A run directory that is already there: the refusal is the one line, with no banner before it.
  // The same without MPI.
  for (const std::string& launcher : {Mpirun(3, "-q "), std::string()}) {
    r = RunCommand(launcher + Evolve(WriteConfig("tiny.yaml", kTinyRun), ThreadsReference(), 1));
    EXPECT_EQ(r.code, 2) << r.out;
    EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
    EXPECT_NE(r.out.find("already holds a run"), std::string::npos) << r.out;
    EXPECT_EQ(r.out.find("pdw evolve:"), std::string::npos) << r.out;
  }
}

TEST(MpiEvolve, BadInputShowsItsLineWhenRankZeroEndsLast) {
  // Issue 11's flaky test, made certain: under load, ranks 1 and 2 may finish before rank 0 has
  // printed its refusal. Here rank 0 starts 2 s late. Had the other ranks exited non-zero, mpirun
  // would have ended the job then and killed rank 0 unheard (exit 2, no line at all).
  const std::string late_rank_zero = "sh -c '[ \"$OMPI_COMM_WORLD_RANK\" != 0 ] || sleep 2; exec \"$0\" \"$@\"' ";
  const fs::path out = FreshDir("refused_late");
  // Refused by the command line parser, before MPI starts on any rank.
  auto r = RunCommand(Mpirun(3, "-q ") + late_rank_zero + Pdw() + " evolve --config x.yaml --out " + out.string() +
                      " --workers 0");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
  EXPECT_NE(r.out.find("--workers"), std::string::npos) << r.out;
  // Bad input met by every rank of a command that does not use MPI (each rank runs it whole).
  r = RunCommand(Mpirun(3, "-q ") + late_rank_zero + Pdw() + " simulate --config " +
                 (Scratch() / "missing.yaml").string() + " --genome " + PDW_SOURCE_DIR + "/configs/genomes/reference.json");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
  EXPECT_NE(r.out.find("missing.yaml"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
