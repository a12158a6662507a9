#include "reports/run_data.hpp"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/input_error.hpp"

namespace pdw::reports {
namespace {

namespace fs = std::filesystem;

std::string ReadWholeFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) ThrowInputError(path, 0, "", "cannot open the run file (is this a run directory written by pdw evolve?)");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// A CSV file with a header: columns are found by name, so the report names exactly the column a
/// value was expected in when a row is short or a field is not a number.
class CsvTable {
 public:
  CsvTable(std::string path, std::string text) : path_(std::move(path)), text_(std::move(text)) {
    std::string_view rest(text_);
    int line_no = 0;
    while (!rest.empty()) {
      const std::size_t nl = rest.find('\n');
      std::string_view line = rest.substr(0, nl);
      rest = nl == std::string_view::npos ? std::string_view() : rest.substr(nl + 1);
      ++line_no;
      if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
      if (line.empty()) continue;
      if (header_.empty()) {
        header_ = SplitCsvLine(line);
        continue;
      }
      rows_.push_back({line_no, SplitCsvLine(line)});
    }
    if (header_.empty()) ThrowInputError(path_, 0, "", "the file is empty (no header line)");
  }

  /// Index of a column; InputError (naming line 1) if the header lacks it.
  std::size_t Column(std::string_view name) const {
    for (std::size_t i = 0; i < header_.size(); ++i) {
      if (header_[i] == name) return i;
    }
    ThrowInputError(path_, 1, std::string(name), "missing column in the header");
  }

  struct Row {
    int line;
    std::vector<std::string_view> fields;
  };
  const std::vector<Row>& rows() const { return rows_; }

  std::string_view Field(const Row& r, std::size_t col) const {
    if (col >= r.fields.size()) {
      ThrowInputError(path_, r.line, std::string(header_[col]),
                      "the row has " + std::to_string(r.fields.size()) + " fields, the header " +
                          std::to_string(header_.size()));
    }
    return r.fields[col];
  }

  double Number(const Row& r, std::size_t col, bool finite = true) const {
    const std::string_view f = Field(r, col);
    double x = 0;
    const auto [end, ec] = std::from_chars(f.data(), f.data() + f.size(), x);
    if (ec != std::errc() || end != f.data() + f.size() || (finite && !std::isfinite(x))) {
      ThrowInputError(path_, r.line, std::string(header_[col]), "'" + std::string(f) + "' is not a finite number");
    }
    return x;
  }

  std::int64_t Integer(const Row& r, std::size_t col) const {
    const std::string_view f = Field(r, col);
    std::int64_t x = 0;
    const auto [end, ec] = std::from_chars(f.data(), f.data() + f.size(), x);
    if (ec != std::errc() || end != f.data() + f.size()) {
      ThrowInputError(path_, r.line, std::string(header_[col]), "'" + std::string(f) + "' is not a whole number");
    }
    return x;
  }

  int SmallInt(const Row& r, std::size_t col, std::int64_t lo) const {
    const std::int64_t x = Integer(r, col);
    if (x < lo || x > 2'000'000'000) {
      ThrowInputError(path_, r.line, std::string(header_[col]), std::to_string(x) + " is out of range");
    }
    return static_cast<int>(x);
  }

  [[noreturn]] void Fail(const Row& r, std::size_t col, const std::string& what) const {
    ThrowInputError(path_, r.line, std::string(header_[col]), what);
  }

  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::string text_;  // the views in header_ and rows_ point into this
  std::vector<std::string_view> header_;
  std::vector<Row> rows_;
};

std::vector<IndividualRow> ReadIndividuals(const std::string& path) {
  const CsvTable t(path, ReadWholeFile(path));
  const std::size_t c_gen = t.Column("generation"), c_id = t.Column("id"), c_steps = t.Column("steps"),
                    c_dist = t.Column("distance"), c_fit = t.Column("fitness"),
                    c_death = t.Column("death_reason"), c_reused = t.Column("reused");
  std::vector<IndividualRow> out;
  out.reserve(t.rows().size());
  for (const auto& r : t.rows()) {
    IndividualRow row;
    row.generation = t.SmallInt(r, c_gen, 0);
    row.id = t.Integer(r, c_id);
    row.steps = t.SmallInt(r, c_steps, 0);
    // NOTE: distance may be NaN for a body whose state turned non-finite; that is data, not corruption.
    row.distance = t.Number(r, c_dist, /*finite=*/false);
    row.fitness = t.Number(r, c_fit);
    const std::string_view death = t.Field(r, c_death);
    row.death = -1;
    for (std::size_t i = 0; i < kDeathReasons.size(); ++i) {
      if (kDeathReasons[i] == death) row.death = static_cast<int>(i);
    }
    if (row.death < 0) t.Fail(r, c_death, "'" + std::string(death) + "' is not a known cause of death");
    const std::string_view reused = t.Field(r, c_reused);
    if (reused != "0" && reused != "1") t.Fail(r, c_reused, "'" + std::string(reused) + "' is not 0 or 1");
    row.reused = reused == "1";
    out.push_back(row);
  }
  if (out.empty()) ThrowInputError(path, 0, "", "no individuals (the run has not finished a generation)");
  return out;
}

std::vector<GenerationRow> ReadGenerations(const std::string& path) {
  const CsvTable t(path, ReadWholeFile(path));
  const std::size_t c_gen = t.Column("generation"), c_eval = t.Column("evaluated"), c_reused = t.Column("reused"),
                    c_fmax = t.Column("fitness_max"), c_fmean = t.Column("fitness_mean"),
                    c_fmed = t.Column("fitness_median"), c_fmin = t.Column("fitness_min"),
                    c_smax = t.Column("steps_max"), c_smean = t.Column("steps_mean"), c_best = t.Column("best_id"),
                    c_distinct = t.Column("distinct_genomes"), c_wall = t.Column("wall_time");
  std::vector<GenerationRow> out;
  for (const auto& r : t.rows()) {
    GenerationRow g;
    g.generation = t.SmallInt(r, c_gen, 0);
    g.evaluated = t.SmallInt(r, c_eval, 0);
    g.reused = t.SmallInt(r, c_reused, 0);
    g.fitness_max = t.Number(r, c_fmax);
    g.fitness_mean = t.Number(r, c_fmean);
    g.fitness_median = t.Number(r, c_fmed);
    g.fitness_min = t.Number(r, c_fmin);
    g.steps_max = t.SmallInt(r, c_smax, 0);
    g.steps_mean = t.Number(r, c_smean);
    g.best_id = t.Integer(r, c_best);
    g.distinct_genomes = t.SmallInt(r, c_distinct, 0);
    g.wall_time = t.Number(r, c_wall);
    out.push_back(g);
  }
  return out;
}

/// 1-based line of a byte offset (nlohmann reports byte positions).
int LineOf(const std::string& text, std::size_t byte) {
  byte = std::min(byte, text.size());
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(byte), '\n'));
}

Champion ReadChampion(const std::string& path) {
  const std::string text = ReadWholeFile(path);
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    ThrowInputError(path, LineOf(text, e.byte), "", "malformed JSON");
  }
  // The file is small and written by one program: name the missing key, the line is of little help.
  auto need = [&](const nlohmann::json& obj, const char* key, const std::string& where) -> const nlohmann::json& {
    if (!obj.is_object() || !obj.contains(key)) ThrowInputError(path, 0, where + key, "missing");
    return obj.at(key);
  };
  auto number = [&](const nlohmann::json& obj, const char* key, const std::string& where) {
    const nlohmann::json& v = need(obj, key, where);
    if (!v.is_number()) ThrowInputError(path, 0, where + key, "is not a number");
    return v.get<double>();
  };
  Champion c;
  const nlohmann::json& genes = need(j, "genes", "");
  if (!genes.is_object()) ThrowInputError(path, 0, "genes", "is not an object");
  for (auto it = genes.begin(); it != genes.end(); ++it) {
    const auto g = FindGene(it.key());
    if (!g) ThrowInputError(path, 0, "genes." + it.key(), "unknown gene; allowed: " + std::string(AllGeneNames()));
    if (!it->is_number()) ThrowInputError(path, 0, "genes." + it.key(), "is not a number");
    c.genes[Index(*g)] = it->get<double>();
    c.has_gene[Index(*g)] = true;
  }
  const nlohmann::json& res = need(j, "result", "");
  c.steps = static_cast<int>(number(res, "steps", "result."));
  c.distance = number(res, "distance", "result.");
  c.lifetime = number(res, "lifetime", "result.");
  c.avg_hip = number(res, "avg_hip", "result.");
  c.avg_roll = number(res, "avg_roll", "result.");
  c.froude = number(res, "froude", "result.");
  c.flight_time = number(res, "flight_time", "result.");
  c.fitness = number(res, "fitness", "result.");
  const nlohmann::json& death = need(res, "death_reason", "result.");
  if (!death.is_string()) ThrowInputError(path, 0, "result.death_reason", "is not a string");
  c.death_reason = death.get<std::string>();
  if (res.contains("energy")) {
    const nlohmann::json& e = res.at("energy");
    c.energy_initial = number(e, "initial", "result.energy.");
    c.energy_final = number(e, "final", "result.energy.");
    c.energy_max_rise = number(e, "max_rise", "result.energy.");
  }
  const nlohmann::json& origin = need(j, "origin", "");
  c.id = static_cast<std::int64_t>(number(origin, "id", "origin."));
  c.generation = static_cast<int>(number(origin, "generation", "origin."));
  return c;
}

}  // namespace

std::vector<std::string_view> SplitCsvLine(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    if (comma == std::string_view::npos) {
      out.push_back(line.substr(start));
      return out;
    }
    out.push_back(line.substr(start, comma - start));
    start = comma + 1;
  }
}

double RunData::SlopeDeg() const {
  const std::size_t s = Index(Gene::slope);
  if (config.genes[s].evolve && champion.has_gene[s]) return champion.genes[s];
  return config.world.slope_deg;
}

RunData LoadRun(const std::string& dir) {
  const fs::path d(dir);
  if (!fs::is_directory(d)) ThrowInputError(dir, 0, "", "not a run directory");
  RunData run;
  run.dir = dir;
  fs::path name_path = d;
  if (!name_path.has_filename()) name_path = name_path.parent_path();  // "runs/quick/" -> "quick"
  run.name = fs::absolute(name_path).lexically_normal().filename().string();
  run.config = LoadConfig((d / "config.yaml").string());
  run.individuals = ReadIndividuals((d / "individuals.csv").string());
  run.generations = ReadGenerations((d / "generations.csv").string());
  run.champion = ReadChampion((d / "champion.json").string());
  return run;
}

}  // namespace pdw::reports
