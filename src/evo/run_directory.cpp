#include "evo/run_directory.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cinttypes>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numeric>
#include <sstream>

#include "core/input_error.hpp"
#include "util/atomic_file.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

namespace pdw {
namespace {

constexpr const char* kCheckpoint = "checkpoint.json";
constexpr const char* kIndividuals = "individuals.csv";
constexpr const char* kGenerations = "generations.csv";
constexpr const char* kChampion = "champion.json";
constexpr const char* kConfig = "config.yaml";

/// %.17g: every double written to a CSV reads back to the same bits.
std::string Num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

void AppendDurably(const std::string& path, const std::string& text) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_APPEND | O_CREAT, 0644);
  if (fd < 0) throw std::runtime_error("cannot open " + path);
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0) {
      ::close(fd);
      throw std::runtime_error("write failed: " + path);
    }
    done += static_cast<std::size_t>(n);
  }
  ::fsync(fd);
  ::close(fd);
}

std::uint64_t Checksum(const std::string& text) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

json IndividualToJson(const Individual& ind) {
  json genes = json::array();
  for (double v : ind.genome.values) genes.push_back(v);
  return {{"id", ind.id}, {"origin", std::string(ToString(ind.origin))}, {"parent1", ind.parent1},
          {"parent2", ind.parent2}, {"genes", genes}, {"result", ToJson(ind.result)}, {"reused", ind.reused}};
}

Individual IndividualFromJson(const json& j) {
  Individual ind;
  ind.id = j.at("id").get<std::int64_t>();
  const std::string origin = j.at("origin").get<std::string>();
  ind.origin = origin == "initial" ? Origin::kInitial : origin == "survivor" ? Origin::kSurvivor : Origin::kOffspring;
  ind.parent1 = j.at("parent1").get<std::int64_t>();
  ind.parent2 = j.at("parent2").get<std::int64_t>();
  const json& genes = j.at("genes");
  if (genes.size() != kGeneCount) throw json::other_error::create(501, "wrong gene count", &j);
  for (std::size_t i = 0; i < kGeneCount; ++i) ind.genome.values[i] = genes[i].get<double>();
  ind.result = EvaluationFromJson(j.at("result"));
  ind.evaluated = true;
  ind.reused = j.at("reused").get<bool>();
  return ind;
}

std::string IndividualRow(int generation, const Individual& ind) {
  std::string row = std::to_string(generation) + "," + std::to_string(ind.id) + "," +
                    std::string(ToString(ind.origin)) + "," + std::to_string(ind.parent1) + "," +
                    std::to_string(ind.parent2);
  for (double v : ind.genome.values) row += "," + Num(v);
  const Evaluation& r = ind.result;
  for (double v : {static_cast<double>(r.steps), r.distance, r.lifetime, r.avg_hip, r.avg_roll, r.froude,
                   r.flight_time, r.energy.initial, r.energy.final, r.energy.max_rise, r.fitness}) {
    row += "," + Num(v);
  }
  row += "," + std::string(ToString(r.death)) + "," + (ind.reused ? "1" : "0");
  row += "," + std::to_string(r.limit_cycle.period) + "," + Num(PeriodError(r.limit_cycle)) + "\n";
  return row;
}

std::string GenerationRow(const Population& pop, const GenerationSummary& s) {
  std::vector<double> f;
  double steps_sum = 0;
  int steps_max = 0;
  std::size_t best = 0;
  std::vector<std::uint64_t> hashes;
  for (std::size_t i = 0; i < pop.size(); ++i) {
    f.push_back(pop[i].result.fitness);
    steps_sum += pop[i].result.steps;
    steps_max = std::max(steps_max, pop[i].result.steps);
    if (pop[i].result.fitness > pop[best].result.fitness) best = i;
    hashes.push_back(pop[i].genome.Hash());
  }
  std::sort(hashes.begin(), hashes.end());
  const auto distinct = std::unique(hashes.begin(), hashes.end()) - hashes.begin();
  std::vector<double> sorted = f;
  std::sort(sorted.begin(), sorted.end());
  const std::size_t n = sorted.size();
  const double median = n % 2 ? sorted[n / 2] : 0.5 * (sorted[n / 2 - 1] + sorted[n / 2]);
  const double mean = std::accumulate(f.begin(), f.end(), 0.0) / n;
  return std::to_string(s.generation) + "," + std::to_string(s.counts.evaluated) + "," +
         std::to_string(s.counts.reused) + "," + Num(sorted.back()) + "," + Num(mean) + "," + Num(median) + "," +
         Num(sorted.front()) + "," + std::to_string(steps_max) + "," + Num(steps_sum / n) + "," +
         std::to_string(pop[best].id) + "," + std::to_string(distinct) + "," + Num(s.wall_time) + "\n";
}

std::uintmax_t SizeOf(const std::string& path) {
  std::error_code ec;
  const auto n = fs::file_size(path, ec);
  return ec ? 0 : n;
}

}  // namespace

std::string IndividualsHeader() {
  std::string h = "generation,id,origin,parent1,parent2";
  for (const GeneInfo& g : kGenes) h += "," + std::string(g.name);
  h += ",steps,distance,lifetime,avg_hip,avg_roll,froude,flight_time,energy_initial,energy_final,energy_max_rise,"
       "fitness,death_reason,reused,limit_cycle_period,limit_cycle_error\n";
  return h;
}

std::string GenerationsHeader() {
  return "generation,evaluated,reused,fitness_max,fitness_mean,fitness_median,fitness_min,steps_max,steps_mean,"
         "best_id,distinct_genomes,wall_time\n";
}

RunDirectory RunDirectory::Create(const std::string& dir, const Config& config) {
  RunDirectory run(dir);
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) ThrowInputError(dir, 0, "--out", "cannot create the run directory: " + ec.message());
  // NOTE: only a checkpoint makes a run. Files without one are a run killed before its first
  // generation was complete: nothing in them is kept, so it starts afresh (with or without --resume).
  if (fs::exists(run.Path(kCheckpoint))) {
    ThrowInputError(run.Path(kCheckpoint), 0, "--out",
                    "the directory already holds a run; use --resume to continue it or choose another --out");
  }
  run.config_yaml_ = ToYaml(config);
  WriteFileAtomically(run.Path(kConfig), run.config_yaml_);
  WriteFileAtomically(run.Path(kIndividuals), IndividualsHeader());
  WriteFileAtomically(run.Path(kGenerations), GenerationsHeader());
  return run;
}

RunDirectory RunDirectory::Resume(const std::string& dir, const Config& config, RunState& state) {
  RunDirectory run(dir);
  const std::string cp = run.Path(kCheckpoint);
  std::ifstream in(cp);
  if (!in) ThrowInputError(cp, 0, "--resume", "no checkpoint: nothing to resume in " + dir);
  std::stringstream text;
  text << in.rdbuf();
  json j;
  try {
    j = json::parse(text.str());
  } catch (const json::parse_error& e) {
    ThrowInputError(cp, 0, "", std::string("damaged checkpoint (not JSON); the run was left untouched: ") + e.what());
  }
  try {
    const std::string body = j.at("state").dump();
    if (j.at("checksum").get<std::uint64_t>() != Checksum(body)) {
      ThrowInputError(cp, 0, "checksum", "damaged checkpoint (checksum mismatch); the run was left untouched");
    }
    const json& s = j.at("state");
    run.config_yaml_ = s.at("config").get<std::string>();
    if (run.config_yaml_ != ToYaml(config)) {
      ThrowInputError(config.source, 0, "--config",
                      "differs from the run's own config (" + run.Path(kConfig) +
                          "); resume with that config and seed, or start a new run");
    }
    state.generation = s.at("generation").get<int>();
    state.next_id = s.at("next_id").get<std::int64_t>();
    state.finished = s.at("finished").get<bool>();
    state.stop_reason = s.at("stop_reason").get<std::string>();
    state.population.clear();
    for (const json& ind : s.at("population")) state.population.push_back(IndividualFromJson(ind));
    if (s.contains("champion")) {
      state.champion = IndividualFromJson(s.at("champion"));
      state.champion_generation = s.at("champion_generation").get<int>();
    }
    const auto ind_size = s.at("individuals_bytes").get<std::uintmax_t>();
    const auto gen_size = s.at("generations_bytes").get<std::uintmax_t>();
    if (SizeOf(run.Path(kIndividuals)) < ind_size || SizeOf(run.Path(kGenerations)) < gen_size) {
      ThrowInputError(dir, 0, "", "damaged run: a CSV is shorter than its checkpoint says; the run was left untouched");
    }
    // Rows written after this checkpoint belong to a generation that will be redone.
    fs::resize_file(run.Path(kIndividuals), ind_size);
    fs::resize_file(run.Path(kGenerations), gen_size);
  } catch (const json::exception& e) {
    ThrowInputError(cp, 0, "", std::string("damaged checkpoint; the run was left untouched: ") + e.what());
  }
  return run;
}

void RunDirectory::WriteGeneration(const Population& pop, const GenerationSummary& summary, const RunState& state) {
  std::string rows;
  for (const Individual& ind : pop) rows += IndividualRow(summary.generation, ind);
  AppendDurably(Path(kIndividuals), rows);
  AppendDurably(Path(kGenerations), GenerationRow(pop, summary));
  if (state.champion) {
    json champ = {{"description", "champion of the run in this directory"},
                  {"genes", GenesToJson(state.champion->genome)},
                  {"result", ToJson(state.champion->result)},
                  {"origin", {{"id", state.champion->id}, {"generation", state.champion_generation}}}};
    WriteFileAtomically(Path(kChampion), champ.dump(2) + "\n");
  }
  WriteCheckpoint(state);
}

void RunDirectory::WriteCheckpoint(const RunState& state) {
  json pop = json::array();
  for (const Individual& ind : state.population) pop.push_back(IndividualToJson(ind));
  json s = {{"config", config_yaml_},
            {"generation", state.generation},
            {"next_id", state.next_id},
            {"finished", state.finished},
            {"stop_reason", state.stop_reason},
            {"population", pop},
            {"individuals_bytes", SizeOf(Path(kIndividuals))},
            {"generations_bytes", SizeOf(Path(kGenerations))}};
  if (state.champion) {
    s["champion"] = IndividualToJson(*state.champion);
    s["champion_generation"] = state.champion_generation;
  }
  const std::string body = s.dump();
  const json j = {{"format", "pdw-checkpoint"}, {"version", 1}, {"checksum", Checksum(body)}, {"state", s}};
  WriteFileAtomically(Path(kCheckpoint), j.dump() + "\n");
}

}  // namespace pdw
