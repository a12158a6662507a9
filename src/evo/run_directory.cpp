#include "evo/run_directory.hpp"

#include "evo/archive_csv.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cassert>
#include <cerrno>
#include <cinttypes>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "core/input_error.hpp"
#include "evo/algorithm_state.hpp"
#include "evo/evolution.hpp"
#include "util/atomic_file.hpp"
#include "util/fnv1a.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

namespace pdw {
namespace {

/// pdw's mark on a directory it started, and the file its lock is taken on.
constexpr const char* kMark = ".pdw-run";
/// A checkpoint holds one population and one champion: far below this (a P = 4096 run is ~5 MiB).
constexpr std::uintmax_t kMaxCheckpointBytes = 256u << 20;

std::string ErrnoText() { return std::strerror(errno); }

void AppendDurably(const std::string& path, const std::string& text) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_APPEND | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) ThrowInputError(path, 0, "", "cannot open for appending: " + ErrnoText());
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0) {
      const std::string why = ErrnoText();
      ::close(fd);
      ThrowInputError(path, 0, "", "write failed: " + why);
    }
    done += static_cast<std::size_t>(n);
  }
  ::fsync(fd);
  ::close(fd);
}

std::string Hex(std::uint64_t h) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016" PRIx64, h);
  return buf;
}

std::uintmax_t SizeOf(const std::string& path) {
  std::error_code ec;
  const auto n = fs::file_size(path, ec);
  return ec ? 0 : n;
}

std::string ReadSmallFile(const std::string& path, std::uintmax_t max_bytes, const std::string& what) {
  if (!fs::is_regular_file(path)) ThrowInputError(path, 0, "", "missing: " + what);
  if (SizeOf(path) > max_bytes) ThrowInputError(path, 0, "", "too large for " + what);
  std::ifstream in(path, std::ios::binary);
  if (!in) ThrowInputError(path, 0, "", "cannot read " + what + ": " + ErrnoText());
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

/// Takes the run directory's lock (creating the mark file if missing). Refuses, naming the holder's
/// pid as it recorded it, when another process holds it.
RunLock Lock(const std::string& dir) {
  const std::string mark = dir + "/" + kMark;
  const int fd = ::open(mark.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) ThrowInputError(mark, 0, "--out", "cannot open the run directory's lock: " + ErrnoText());
  RunLock lock(fd);
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    char buf[64] = {};
    const ssize_t n = ::pread(fd, buf, sizeof buf - 1, 0);
    std::string holder = n > 0 ? std::string(buf, static_cast<std::size_t>(n)) : std::string();
    while (!holder.empty() && (holder.back() == '\n' || holder.back() == ' ')) holder.pop_back();
    ThrowInputError(dir, 0, "--out",
                    "another pdw evolve is writing this run directory (" +
                        (holder.empty() ? std::string("its pid is not recorded yet") : holder) +
                        "); wait for it to finish or stop it first");
  }
  return lock;
}

/// Records who holds the lock, for the message of the process that is refused.
void RecordHolder(const RunLock& lock) {
  const std::string text = "pid " + std::to_string(::getpid()) + "\n";
  // NOTE: written only after every check passed, so a refused run leaves the mark as it was.
  if (::ftruncate(lock.fd(), 0) != 0 || ::pwrite(lock.fd(), text.data(), text.size(), 0) < 0) {
    ThrowInputError(std::string(kMark), 0, "", "cannot record the lock's holder: " + ErrnoText());
  }
}

/// Removes the temporaries (NAME.tmp.PID) a killed pdw left beside the run files. Only pdw's own
/// names are touched; the caller holds the lock, so no live pdw is writing them.
void CleanTemporaries(const std::string& dir) {
  std::error_code ec;
  for (const fs::directory_entry& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    for (const char* file : {kConfigFile, kIndividualsFile, kGenerationsFile, kChampionFile, kCheckpointFile, kArchiveFile}) {
      const std::string prefix = std::string(file) + ".tmp.";
      if (name.size() > prefix.size() && name.compare(0, prefix.size(), prefix) == 0 &&
          name.find_first_not_of("0123456789", prefix.size()) == std::string::npos && e.is_regular_file()) {
        fs::remove(e.path(), ec);
      }
    }
  }
}

bool SameDirectory(const fs::path& a, const fs::path& b) {
  std::error_code ec;
  return fs::equivalent(a, b, ec);
}

/// The checks of one checkpoint, each naming the checkpoint and the key.
class CheckpointReader {
 public:
  CheckpointReader(std::string path, const Config& config) : path_(std::move(path)), config_(config) {}

  [[noreturn]] void Fail(const std::string& key, const std::string& what) const {
    ThrowInputError(path_, 0, key, what + "; the run was left untouched");
  }

  const json& Need(const json& obj, const std::string& where, const char* key) const {
    if (!obj.contains(key)) Fail(where + key, "missing");
    return obj.at(key);
  }

  std::int64_t Whole(const json& obj, const std::string& where, const char* key, std::int64_t lo, std::int64_t hi) const {
    const json& v = Need(obj, where, key);
    if (!v.is_number_integer() || v.get<std::int64_t>() < lo || v.get<std::int64_t>() > hi ||
        (v.is_number_unsigned() && v.get<std::uint64_t>() > static_cast<std::uint64_t>(hi))) {
      Fail(where + key, "must be a whole number in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    }
    return v.get<std::int64_t>();
  }

  void ExactKeys(const json& obj, const std::string& where, std::initializer_list<const char*> keys) const {
    if (!obj.is_object()) Fail(where, "must be an object");
    for (const char* k : keys) Need(obj, where + ".", k);
    for (const auto& [key, value] : obj.items()) {
      bool known = false;
      for (const char* k : keys) known = known || key == k;
      if (!known) Fail(where + "." + key, "unknown key");
    }
  }

  const std::string& path() const { return path_; }
  const Config& config() const { return config_; }

 private:
  std::string path_;
  const Config& config_;
};

/// The checkpoint's "hall" (evolution.certify_hall) into state.hall, checked against what a run of
/// `config` could have written: at most certify_hall entries, each a valid individual born in a
/// generation 0..state.generation (its id in that generation's range when generations have `p`
/// individuals, p > 0), a body with HasCertifiableSteps for fitness.target_gait, genomes
/// distinct, in UpdateHall's order. The CSV check (Resume) then matches each to its row.
void ReadHall(const CheckpointReader& r, const json& j, const Config& config, std::int64_t p, RunState& state) {
  const int size = config.evolution.certify_hall;
  if (!j.is_array() || j.size() > static_cast<std::size_t>(size)) {
    r.Fail("state.hall", "must be a list of at most evolution.certify_hall = " + std::to_string(size) + " walkers");
  }
  state.hall.clear();
  for (std::size_t i = 0; i < j.size(); ++i) {
    const std::string key = "state.hall[" + std::to_string(i) + "]";
    r.ExactKeys(j[i], key, {"generation", "individual"});
    HallEntry h;
    h.generation = static_cast<int>(r.Whole(j[i], key + ".", "generation", 0, state.generation));
    h.individual = IndividualFromJson(j[i].at("individual"), config, state.next_id, r.path(), key + ".individual");
    const Individual& ind = h.individual;
    if (ind.id < 0 || (p > 0 && ind.id / p != h.generation)) {
      r.Fail(key + ".individual.id", "is not an id of generation " + std::to_string(h.generation));
    }
    if (!HasCertifiableSteps(ind.result.gait, config.fitness.target_gait)) {
      r.Fail(key + ".individual.result", "has fewer than " + std::to_string(kCertifiedMinClassSteps) +
                                             " class steps of the target gait: not a body the hall keeps");
    }
    for (const HallEntry& o : state.hall) {
      if (o.individual.genome == ind.genome) r.Fail(key + ".individual.genes", "repeats an earlier entry's genome");
    }
    state.hall.push_back(std::move(h));
  }
  // UpdateHall of the hall itself changes nothing exactly when it is in the hall's order.
  std::vector<HallEntry> ordered = state.hall;
  UpdateHall(ordered, {}, 0, size, config.fitness.target_gait);
  for (std::size_t i = 0; i < ordered.size(); ++i) {
    if (ordered[i].individual.id != state.hall[i].individual.id) {
      r.Fail("state.hall", "is not in the hall's order (closest to a cycle first, then by id)");
    }
  }
}

}  // namespace

RunLock& RunLock::operator=(RunLock&& o) noexcept {
  if (this != &o) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = o.fd_;
    o.fd_ = -1;
  }
  return *this;
}

RunLock::~RunLock() {
  if (fd_ >= 0) ::close(fd_);  // closing the last descriptor releases the flock
}

std::string RunConfigText(const Config& config) {
  // NOTE: what pdw writes, pdw must read. The resolved YAML is read back and written again: where
  // reading it changes a value (a fixed gene outside its default range widens that range), the run's
  // config.yaml is the form that reads back to itself, so --resume and pdw report accept it. A config
  // that never settles is refused before anything is written.
  const std::string once = ToYaml(config);
  std::string twice, thrice;
  try {
    twice = ToYaml(ParseConfig(once, "the resolved config"));
    thrice = ToYaml(ParseConfig(twice, "the resolved config"));
  } catch (const InputError& e) {
    ThrowInputError(config.source, 0, "--config", std::string("pdw could not read back its resolved form: ") + e.what());
  }
  if (twice != thrice) ThrowInputError(config.source, 0, "--config", "its resolved form does not read back to itself");
  return twice;
}

std::string ConfigHash(const Config& config) { return Hex(Fnv1a(RunConfigText(config))); }

std::string IndividualsHeader() { return CsvHeader(IndividualColumns()); }
std::string GenerationsHeader() { return CsvHeader(GenerationColumns()); }

RunDirectory RunDirectory::Create(const std::string& dir, const Config& config) {
  RunDirectory run(dir);
  const std::string yaml = RunConfigText(config);
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec)) ThrowInputError(dir, 0, "--out", "exists and is not a directory");
  if (!config.source.empty() && fs::is_regular_file(config.source, ec)) {
    fs::path parent = fs::path(config.source).parent_path();
    if (parent.empty()) parent = ".";
    if (fs::is_directory(dir, ec) && SameDirectory(parent, dir)) {
      ThrowInputError(config.source, 0, "--config",
                      "is inside --out " + dir + ", where pdw writes its own " + kConfigFile +
                          "; keep the config elsewhere or choose another --out");
    }
  }
  fs::create_directories(dir, ec);
  if (ec) ThrowInputError(dir, 0, "--out", "cannot create the run directory: " + ec.message());
  if (!fs::exists(run.Path(kMark))) {
    // NOTE: only a directory pdw started (and marked) is ever written into again; anything else
    // non-empty may be the user's and is refused, even with --resume.
    if (fs::directory_iterator(dir, ec) != fs::directory_iterator()) {
      ThrowInputError(dir, 0, "--out",
                      "holds files but was not started by pdw evolve (no " + std::string(kMark) +
                          "); give a new or empty directory");
    }
  }
  run.lock_ = Lock(dir);
  if (fs::exists(run.Path(kCheckpointFile))) {
    ThrowInputError(run.Path(kCheckpointFile), 0, "--out",
                    "the directory already holds a run; use --resume to continue it or choose another --out");
  }
  // A marked directory without a checkpoint is a run killed during its first generation: nothing in
  // it is kept, so it starts afresh.
  CleanTemporaries(dir);
  run.config_hash_ = Hex(Fnv1a(yaml));
  run.seed_ = config.evolution.seed;
  run.keeps_hall_ = config.evolution.certify_hall > 0;
  WriteFileAtomically(run.Path(kConfigFile), yaml);
  WriteFileAtomically(run.Path(kIndividualsFile), IndividualsHeader());
  WriteFileAtomically(run.Path(kGenerationsFile), GenerationsHeader());
  RecordHolder(run.lock_);
  return run;
}

RunDirectory RunDirectory::Resume(const std::string& dir, const Config& config, RunState& state) {
  RunDirectory run(dir);
  const std::string cp = run.Path(kCheckpointFile);
  if (!fs::is_regular_file(cp)) ThrowInputError(cp, 0, "--resume", "no checkpoint: nothing to resume in " + dir);
  // Lock before reading, so that no other pdw changes the files under the checks. A run of an older
  // pdw has no mark: it is made here and taken away again if the run is refused.
  const bool had_mark = fs::exists(run.Path(kMark));
  run.lock_ = Lock(dir);
  try {
    const CheckpointReader r(cp, config);
    const std::string text = ReadSmallFile(cp, kMaxCheckpointBytes, "the checkpoint");
    json j;
    try {
      j = ParseRunJson(text, cp);
    } catch (const InputError& e) {
      r.Fail("", std::string("damaged checkpoint (not JSON): ") + e.what());
    }
    if (!j.is_object()) r.Fail("", "damaged checkpoint (not a JSON object)");
    if (!j.contains("format") || j.at("format") != "pdw-checkpoint") r.Fail("format", "not a pdw checkpoint");
    if (!j.contains("version") || j.at("version") != kCheckpointVersion) {
      const json& v = j.contains("version") ? j.at("version") : json();
      // NOTE: no converter on purpose: an older checkpoint lacks what this one binds a run with (the
      // config's hash, the algorithm's state), so the user is told to start again, not how to edit.
      if (v.is_number_integer() && v.get<std::int64_t>() >= 1 && v.get<std::int64_t>() < kCheckpointVersion) {
        r.Fail("version", v.dump() + " is an older pdw's checkpoint, which this pdw cannot resume (it reads version " +
                              std::to_string(kCheckpointVersion) +
                              " and has no converter): start the run again with pdw evolve and another --out");
      }
      if (v.is_number_integer() && v.get<std::int64_t>() > kCheckpointVersion) {
        r.Fail("version", v.dump() + " is a newer pdw's checkpoint (this pdw reads version " +
                              std::to_string(kCheckpointVersion) + "): resume it with the pdw that wrote it");
      }
      r.Fail("version", (j.contains("version") ? v.dump() : std::string("none")) +
                            ": this pdw resumes checkpoints of version " + std::to_string(kCheckpointVersion));
    }
    r.ExactKeys(j, "", {"format", "version", "checksum", "state"});
    const json& s = j.at("state");
    if (!j.at("checksum").is_number_unsigned() || j.at("checksum").get<std::uint64_t>() != Fnv1a(s.dump())) {
      r.Fail("checksum", "damaged checkpoint (checksum mismatch)");
    }
    // NOTE: "hall" only with evolution.certify_hall, so every other run's checkpoint is as before.
    if (config.evolution.certify_hall > 0) {
      r.ExactKeys(s, "state", {"run", "generation", "next_id", "finished", "stop_reason", "individuals_bytes",
                               "generations_bytes", "champion", "champion_generation", "algorithm",
                               "algorithm_version", "algorithm_state", "hall"});
    } else {
      r.ExactKeys(s, "state", {"run", "generation", "next_id", "finished", "stop_reason", "individuals_bytes",
                               "generations_bytes", "champion", "champion_generation", "algorithm",
                               "algorithm_version", "algorithm_state"});
    }
    // Bound to its run: the config it was made with (as on file and as given) and the seed.
    const json& bind = s.at("run");
    r.ExactKeys(bind, "state.run", {"config_hash", "seed"});
    const std::string on_file_text = ReadSmallFile(run.Path(kConfigFile), 1u << 20, "the run's config");
    if (bind.at("config_hash") != Hex(Fnv1a(on_file_text))) {
      ThrowInputError(run.Path(kConfigFile), 0, "",
                      "changed since the run began (its hash is not the checkpoint's), or the checkpoint is "
                      "another run's; the run was left untouched");
    }
    // The run's config.yaml, as pdw wrote it, is the resolved form of itself (RunConfigText). One
    // that is not was written by an older pdw in an older layout (a field it lacked, a range since
    // narrowed): the comparison with --config below would blame the user's config instead.
    std::string resolved;
    try {
      resolved = ToYaml(ParseConfig(on_file_text, run.Path(kConfigFile)));
    } catch (const InputError&) {
      // unreadable by this pdw: an older layout too
    }
    if (resolved != on_file_text) {
      ThrowInputError(run.Path(kConfigFile), 0, "",
                      "is in an older pdw's layout, and this pdw cannot resume the run (it has no converter): "
                      "start the run again with pdw evolve and another --out; the run was left untouched");
    }
    if (bind.at("config_hash") != ConfigHash(config)) {
      ThrowInputError(config.source, 0, "--config",
                      "differs from the run's own config (" + run.Path(kConfigFile) +
                          "); resume with that config and seed, or start a new run");
    }
    if (!bind.at("seed").is_number_unsigned() || bind.at("seed").get<std::uint64_t>() != config.evolution.seed) {
      r.Fail("state.run.seed", "is not the run's seed " + std::to_string(config.evolution.seed));
    }

    const EvolutionDef& e = config.evolution;
    if (!s.at("algorithm").is_string()) r.Fail("state.algorithm", "must be a string");
    state.algorithm = s.at("algorithm").get<std::string>();
    const AlgorithmCodec* codec = FindAlgorithmCodec(state.algorithm);
    if (!codec) r.Fail("state.algorithm", "'" + state.algorithm + "' is not an algorithm this pdw knows");
    if (state.algorithm != ToString(e.algorithm)) {
      r.Fail("state.algorithm", "'" + state.algorithm + "' is not the config's evolution.algorithm " +
                                    std::string(ToString(e.algorithm)));
    }
    // With generations of one size P (the GA), generation g holds ids [g P, (g + 1) P); otherwise
    // (p = 0 below) ids run on and the CSV says where each generation begins.
    const std::int64_t p = codec->fixed_size ? e.population : 0;
    state.generation = static_cast<int>(r.Whole(s, "state.", "generation", 0, e.generations - 1));
    const std::int64_t g = state.generation;
    state.next_id = r.Whole(s, "state.", "next_id", 0, std::numeric_limits<std::int64_t>::max());
    if (p == 0 && state.next_id < g + 1) {
      r.Fail("state.next_id", std::to_string(state.next_id) + " is fewer ids than generations 0.." + std::to_string(g));
    }
    if (p > 0 && state.next_id != (g + 1) * p) {
      r.Fail("state.next_id", std::to_string(state.next_id) + " is not (generation + 1) x population = " +
                                  std::to_string((g + 1) * p));
    }
    if (!s.at("finished").is_boolean() || !s.at("stop_reason").is_string()) {
      r.Fail("state.finished", "finished must be true or false and stop_reason a string");
    }
    state.finished = s.at("finished").get<bool>();
    state.stop_reason = s.at("stop_reason").get<std::string>();
    static const std::set<std::string> kReasons = {"",           "generations",     "target_fitness",
                                                   "target_steps", "max_evaluations", "converged", "certified"};
    // The budget is spent exactly when next_id reaches it; a run at its last generation stops for
    // "generations" first (evo/evolution.cpp's order of the stop rules).
    const bool budget_spent = e.max_evaluations > 0 && state.next_id >= e.max_evaluations;
    if (!kReasons.count(state.stop_reason) || state.finished == state.stop_reason.empty() ||
        (state.stop_reason == "generations") != (g == e.generations - 1) ||
        (state.stop_reason == "max_evaluations" && !budget_spent) || (!state.finished && budget_spent)) {
      r.Fail("state.stop_reason", "'" + state.stop_reason + "' does not fit generation " + std::to_string(g) +
                                      " of " + std::to_string(e.generations));
    }
    state.champion_generation = static_cast<int>(r.Whole(s, "state.", "champion_generation", 0, g));
    state.champion = IndividualFromJson(s.at("champion"), config, state.next_id, cp, "state.champion");
    if (p > 0 && state.champion->id / p != state.champion_generation) {
      r.Fail("state.champion.id", "is not an id of generation " + std::to_string(state.champion_generation));
    }
    if (s.at("algorithm_version") != codec->version) {
      r.Fail("state.algorithm_version", "this pdw reads version " + std::to_string(codec->version) + " of the " +
                                            state.algorithm + "'s state");
    }
    codec->load(s.at("algorithm_state"), config, cp, state);
    if (e.certify_hall > 0) ReadHall(r, s.at("hall"), config, p, state);

    // The CSVs: as long as the checkpoint says, ending at a row's end, holding exactly the rows of
    // generations 0..g, whose last generation and champion are the checkpoint's.
    const std::string ind_path = run.Path(kIndividualsFile), gen_path = run.Path(kGenerationsFile);
    const auto max_bytes = static_cast<std::int64_t>(std::numeric_limits<std::int64_t>::max());
    const auto ind_size = static_cast<std::uintmax_t>(r.Whole(s, "state.", "individuals_bytes", 1, max_bytes));
    const auto gen_size = static_cast<std::uintmax_t>(r.Whole(s, "state.", "generations_bytes", 1, max_bytes));
    if (SizeOf(ind_path) < ind_size || SizeOf(gen_path) < gen_size) {
      ThrowInputError(dir, 0, "", "damaged run: a CSV is shorter than its checkpoint says; the run was left untouched");
    }
    const auto& icols = IndividualColumns();
    const std::size_t c_gen = ColumnIndex(icols, "generation"), c_id = ColumnIndex(icols, "id"),
                      c_fit = ColumnIndex(icols, "fitness");
    // The checkpoint's generation: the last ids given.
    const std::int64_t last_first = state.next_id - static_cast<std::int64_t>(state.population.size());
    std::int64_t rows = 0;
    double previous_generation = -1;
    ReadRunCsv(ind_path, icols, [&](const CsvRecord& row) {
      if (p > 0 && (row.values[c_gen] != double(rows / p) || row.values[c_id] != double(rows))) {
        CsvFail(ind_path, row, "id", "row " + std::to_string(rows + 1) + " should be individual " + std::to_string(rows) +
                                         " of generation " + std::to_string(rows / p) + "; the run was left untouched");
      }
      if (p == 0) {
        // Generations of any size, in order, none empty; the last one exactly the checkpoint's.
        const double gen = row.values[c_gen];
        const bool in_last = rows >= last_first;
        if (row.values[c_id] != double(rows) || (gen != previous_generation && gen != previous_generation + 1) ||
            (in_last != (gen == double(g)))) {
          CsvFail(ind_path, row, "id", "row " + std::to_string(rows + 1) + " should be individual " +
                                           std::to_string(rows) + (in_last ? " of generation " + std::to_string(g) : "") +
                                           ", generations in order; the run was left untouched");
        }
        if (rows == state.champion->id && gen != double(state.champion_generation)) {
          CsvFail(ind_path, row, "generation", "is not the checkpoint's champion_generation; the run was left untouched");
        }
        previous_generation = gen;
      }
      for (const Individual* expect :
           {rows >= last_first && rows - last_first < static_cast<std::int64_t>(state.population.size())
                ? &state.population[static_cast<std::size_t>(rows - last_first)]
                : nullptr,
            rows == state.champion->id ? &*state.champion : nullptr}) {
        if (expect && row.values[c_fit] != expect->result.fitness) {
          CsvFail(ind_path, row, "fitness", "is not the checkpoint's; the checkpoint belongs to another run");
        }
      }
      for (const HallEntry& h : state.hall) {
        if (rows == h.individual.id && (row.values[c_fit] != h.individual.result.fitness ||
                                        row.values[c_gen] != double(h.generation))) {
          CsvFail(ind_path, row, "fitness", "is not the checkpoint's hall entry's (fitness, generation); "
                                            "the checkpoint belongs to another run");
        }
      }
      ++rows;
    }, ind_size);
    if (p == 0 && rows != state.next_id) {
      ThrowInputError(ind_path, 0, "", std::to_string(rows) + " rows within the checkpoint's size, not its next_id " +
                                           std::to_string(state.next_id) + "; the run was left untouched");
    }
    if (p > 0 && rows != (g + 1) * p) {
      ThrowInputError(ind_path, 0, "", std::to_string(rows) + " rows within the checkpoint's size; generations 0.." +
                                           std::to_string(g) + " have " + std::to_string((g + 1) * p) +
                                           "; the run was left untouched");
    }
    const std::size_t c_ggen = ColumnIndex(GenerationColumns(), "generation");
    std::int64_t gens = 0;
    ReadRunCsv(gen_path, GenerationColumns(), [&](const CsvRecord& row) {
      if (row.values[c_ggen] != double(gens)) {
        CsvFail(gen_path, row, "generation", "should be " + std::to_string(gens) + "; the run was left untouched");
      }
      ++gens;
    }, gen_size);
    if (gens != g + 1) {
      ThrowInputError(gen_path, 0, "", std::to_string(gens) + " rows within the checkpoint's size, not " +
                                           std::to_string(g + 1) + "; the run was left untouched");
    }
    run.config_hash_ = ConfigHash(config);
    run.seed_ = config.evolution.seed;
    run.keeps_hall_ = e.certify_hall > 0;

    // Every check passed: from here on the run is changed.
    CleanTemporaries(dir);
    // Rows written after this checkpoint belong to a generation that will be redone.
    fs::resize_file(ind_path, ind_size);
    fs::resize_file(gen_path, gen_size);
    RecordHolder(run.lock_);
  } catch (...) {
    std::error_code ec;
    if (!had_mark) fs::remove(run.Path(kMark), ec);
    throw;
  }
  return run;
}

void RunDirectory::WriteGeneration(const Population& pop, const GenerationSummary& summary, const RunState& state) {
  std::string rows;
  for (const Individual& ind : pop) rows += CsvRow(IndividualColumns(), IndividualSource{summary.generation, ind});
  AppendDurably(Path(kIndividualsFile), rows);
  AppendDurably(Path(kGenerationsFile), CsvRow(GenerationColumns(), SummarizeGeneration(pop, summary)));
  if (state.champion) WriteFileAtomically(Path(kChampionFile), ChampionText(*state.champion, state.champion_generation));
  WriteCheckpoint(state);
}

void RunDirectory::WriteCheckpoint(const RunState& state) {
  const AlgorithmCodec* codec = FindAlgorithmCodec(state.algorithm);
  assert(codec && state.champion);
  json s = {{"run", {{"config_hash", config_hash_}, {"seed", seed_}}},
            {"generation", state.generation},
            {"next_id", state.next_id},
            {"finished", state.finished},
            {"stop_reason", state.stop_reason},
            {"individuals_bytes", SizeOf(Path(kIndividualsFile))},
            {"generations_bytes", SizeOf(Path(kGenerationsFile))},
            {"champion", IndividualToJson(*state.champion)},
            {"champion_generation", state.champion_generation},
            {"algorithm", state.algorithm},
            {"algorithm_version", codec->version},
            {"algorithm_state", codec->save(state)}};
  if (keeps_hall_) {
    json hall = json::array();
    for (const HallEntry& h : state.hall) {
      hall.push_back({{"generation", h.generation}, {"individual", IndividualToJson(h.individual)}});
    }
    s["hall"] = std::move(hall);
  }
  const std::string body = s.dump();
  const json j = {{"format", "pdw-checkpoint"}, {"version", kCheckpointVersion}, {"checksum", Fnv1a(body)}, {"state", s}};
  WriteFileAtomically(Path(kCheckpointFile), j.dump() + "\n");
}

}  // namespace pdw
