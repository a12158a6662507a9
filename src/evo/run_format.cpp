#include "evo/run_format.hpp"

#include <algorithm>
#include <cassert>
#include <charconv>
#include <cmath>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numeric>
#include <sstream>
#include <system_error>

#include "core/input_error.hpp"

namespace pdw {
namespace {

using nlohmann::json;

// Ranges a reader accepts: counts fit an int; ids are counts of individuals (exact in a double).
constexpr double kMaxCount = 2'000'000'000.0;
constexpr double kMaxId = 9'007'199'254'740'992.0;  // 2^53

/// Any double: the default range of a ColumnSpec.
constexpr ColumnSpec kAny{};

using IC = Column<IndividualSource>;
using GC = Column<GenerationSource>;

IC Int(std::string_view name, double lo, double hi, std::function<double(const IndividualSource&)> get) {
  return {{name, "", ColumnType::kInteger, lo, hi, {}}, std::move(get)};
}
IC Real(std::string_view name, std::string_view unit, std::function<double(const IndividualSource&)> get) {
  return {{name, unit, ColumnType::kNumber, kAny.lo, kAny.hi, {}}, std::move(get)};
}
const Evaluation& R(const IndividualSource& s) { return s.individual.result; }

std::string RangeOf(const ColumnSpec& c) {
  if (c.type == ColumnType::kInteger) {
    return "[" + std::to_string(static_cast<std::int64_t>(c.lo)) + ", " + std::to_string(static_cast<std::int64_t>(c.hi)) + "]";
  }
  return RangeText(c.lo, c.hi, std::string(c.unit));
}

std::string Vocabulary(std::span<const std::string_view> labels) {
  std::string out;
  for (std::string_view l : labels) (out += out.empty() ? "" : ", ") += l;
  return out;
}

/// Parses one field as its column says; returns an error text, empty when the field is good.
std::string ParseField(const ColumnSpec& c, std::string_view f, double& value) {
  switch (c.type) {
    case ColumnType::kInteger: {
      std::int64_t x = 0;
      const auto [end, ec] = std::from_chars(f.data(), f.data() + f.size(), x);
      if (ec != std::errc() || end != f.data() + f.size() || f.empty()) {
        return "'" + std::string(f) + "' is not a whole number";
      }
      value = static_cast<double>(x);
      if (value < c.lo || value > c.hi) return std::string(f) + " is out of range " + RangeOf(c);
      return "";
    }
    case ColumnType::kNumber:
    case ColumnType::kFinite: {
      double x = 0;
      const auto [end, ec] = std::from_chars(f.data(), f.data() + f.size(), x);
      const bool finite = c.type == ColumnType::kFinite;
      if (ec != std::errc() || end != f.data() + f.size() || f.empty() || (finite && !std::isfinite(x))) {
        return "'" + std::string(f) + (finite ? "' is not a finite number" : "' is not a number");
      }
      if (c.type == ColumnType::kFinite && (x < c.lo || x > c.hi)) return std::string(f) + " is out of range " + RangeOf(c);
      value = x;
      return "";
    }
    case ColumnType::kLabel:
      for (std::size_t i = 0; i < c.labels.size(); ++i) {
        if (c.labels[i] == f) {
          value = static_cast<double>(i);
          return "";
        }
      }
      return "'" + std::string(f) + "' is not one of: " + Vocabulary(c.labels);
  }
  return "unknown column type";
}

}  // namespace

std::span<const std::string_view> OriginNames() {
  static const std::array<std::string_view, 4> names = {ToString(Origin::kInitial), ToString(Origin::kSurvivor),
                                                        ToString(Origin::kOffspring), ToString(Origin::kSample)};
  return names;
}

std::span<const std::string_view> GaitClassNames() {
  static const std::array<std::string_view, kGaitClassCount> names = [] {
    std::array<std::string_view, kGaitClassCount> n{};
    for (std::size_t i = 0; i < n.size(); ++i) n[i] = ToString(static_cast<GaitClass>(i));
    return n;
  }();
  return names;
}

bool IsIndividualsCsvDescriptor(std::string_view name) {
  return name == "duty_factor_left" || name == "duty_factor_right" || name == "flight_fraction";
}

std::string FormatNumber(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

double Median(std::vector<double> values) {
  assert(!values.empty());
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

std::string FormatField(const ColumnSpec& column, double value) {
  switch (column.type) {
    case ColumnType::kInteger: return std::to_string(static_cast<std::int64_t>(value));
    case ColumnType::kNumber:
    case ColumnType::kFinite: return FormatNumber(value);
    case ColumnType::kLabel: {
      const auto i = static_cast<std::size_t>(value);
      assert(i < column.labels.size());
      return std::string(column.labels[i]);
    }
  }
  return "";
}

const std::vector<Column<IndividualSource>>& IndividualColumns() {
  static const std::vector<IC> columns = [] {
    // NOTE: the order is the file's. A new column goes where it should appear; other branches append
    // after limit_cycle_error so that older columns keep their positions.
    std::vector<IC> c = {
        Int("generation", 0, kMaxCount, [](const IndividualSource& s) { return s.generation; }),
        Int("id", 0, kMaxId, [](const IndividualSource& s) { return static_cast<double>(s.individual.id); }),
        {{"origin", "", ColumnType::kLabel, 0, 0, OriginNames()},
         [](const IndividualSource& s) { return static_cast<double>(s.individual.origin); }},
        Int("parent1", -1, kMaxId, [](const IndividualSource& s) { return static_cast<double>(s.individual.parent1); }),
        Int("parent2", -1, kMaxId, [](const IndividualSource& s) { return static_cast<double>(s.individual.parent2); }),
    };
    for (std::size_t g = 0; g < kGeneCount; ++g) {
      c.push_back({{kGenes[g].name, kGenes[g].unit, ColumnType::kFinite, kAny.lo, kAny.hi, {}},
                   [g](const IndividualSource& s) { return s.individual.genome.values[g]; }});
    }
    const std::vector<IC> results = {
        Int("steps", 0, kMaxCount, [](const IndividualSource& s) { return R(s).steps; }),
        Real("distance", "m", [](const IndividualSource& s) { return R(s).distance; }),
        Real("lifetime", "s", [](const IndividualSource& s) { return R(s).lifetime; }),
        Real("avg_hip", "m", [](const IndividualSource& s) { return R(s).avg_hip; }),
        Real("avg_roll", "rad", [](const IndividualSource& s) { return R(s).avg_roll; }),
        Real("froude", "", [](const IndividualSource& s) { return R(s).froude; }),
        Real("flight_time", "s", [](const IndividualSource& s) { return R(s).flight_time; }),
        Real("energy_initial", "J", [](const IndividualSource& s) { return R(s).energy.initial; }),
        Real("energy_final", "J", [](const IndividualSource& s) { return R(s).energy.final; }),
        Real("energy_max_rise", "J", [](const IndividualSource& s) { return R(s).energy.max_rise; }),
        {{"fitness", "", ColumnType::kFinite, kAny.lo, kAny.hi, {}}, [](const IndividualSource& s) { return R(s).fitness; }},
        {{"death_reason", "", ColumnType::kLabel, 0, 0, DeathReasonNames()},
         [](const IndividualSource& s) { return static_cast<double>(R(s).death); }},
        Int("reused", 0, 1, [](const IndividualSource& s) { return s.individual.reused ? 1 : 0; }),
        Int("limit_cycle_period", 0, 4, [](const IndividualSource& s) { return R(s).limit_cycle.period; }),
        Real("limit_cycle_error", "", [](const IndividualSource& s) { return PeriodError(R(s).limit_cycle); }),
        // The gait (sim/gait.hpp, docs/gaits.md): what the body did, the strides credited to it, and
        // the three descriptors that tell a walk from a run at a glance.
        {{"gait_class", "", ColumnType::kLabel, 0, 0, GaitClassNames()},
         [](const IndividualSource& s) { return static_cast<double>(R(s).gait.gait); }},
        Int("class_steps", 0, kMaxCount, [](const IndividualSource& s) { return R(s).gait.class_steps; }),
        Int("strides", 0, kMaxCount, [](const IndividualSource& s) { return R(s).gait.strides; }),
    };
    c.insert(c.end(), results.begin(), results.end());
    for (const GaitDescriptor& d : GaitDescriptors()) {
      if (!IsIndividualsCsvDescriptor(d.name)) continue;
      c.push_back({{d.name, d.unit, ColumnType::kNumber, kAny.lo, kAny.hi, {}},
                   [get = d.get](const IndividualSource& s) { return get(R(s).gait); }});
    }
    return c;
  }();
  return columns;
}

const std::vector<Column<GenerationSource>>& GenerationColumns() {
  auto count = [](std::string_view name, double hi, double (*get)(const GenerationSource&)) {
    return GC{{name, "", ColumnType::kInteger, 0, hi, {}}, get};
  };
  auto finite = [](std::string_view name, std::string_view unit, double (*get)(const GenerationSource&)) {
    return GC{{name, unit, ColumnType::kFinite, kAny.lo, kAny.hi, {}}, get};
  };
  auto archive = [](std::string_view name, double (*get)(const ArchiveFigures&)) {
    return GC{{name, "", ColumnType::kNumber, kAny.lo, kAny.hi, {}}, [get](const GenerationSource& s) {
                return s.summary.archive ? get(*s.summary.archive) : std::numeric_limits<double>::quiet_NaN();
              }};
  };
  static const std::vector<GC> columns = {
      count("generation", kMaxCount, [](const GenerationSource& s) { return double(s.summary.generation); }),
      count("evaluated", kMaxCount, [](const GenerationSource& s) { return double(s.summary.counts.evaluated); }),
      count("reused", kMaxCount, [](const GenerationSource& s) { return double(s.summary.counts.reused); }),
      finite("fitness_max", "", [](const GenerationSource& s) { return s.fitness_max; }),
      finite("fitness_mean", "", [](const GenerationSource& s) { return s.fitness_mean; }),
      finite("fitness_median", "", [](const GenerationSource& s) { return s.fitness_median; }),
      finite("fitness_min", "", [](const GenerationSource& s) { return s.fitness_min; }),
      count("steps_max", kMaxCount, [](const GenerationSource& s) { return double(s.steps_max); }),
      finite("steps_mean", "", [](const GenerationSource& s) { return s.steps_mean; }),
      count("best_id", kMaxId, [](const GenerationSource& s) { return double(s.best_id); }),
      count("distinct_genomes", kMaxCount, [](const GenerationSource& s) { return double(s.distinct_genomes); }),
      // NOTE: before wall_time, which stays last (readers and tests drop the one irreproducible
      // column by position). nan for an algorithm without an archive (docs/run_directory.md).
      archive("filled_cells", [](const ArchiveFigures& a) { return double(a.filled_cells); }),
      archive("coverage", [](const ArchiveFigures& a) { return a.coverage; }),
      archive("qd_score", [](const ArchiveFigures& a) { return a.qd_score; }),
      GC{{"wall_time", "s", ColumnType::kFinite, 0.0, kAny.hi, {}}, [](const GenerationSource& s) { return s.summary.wall_time; }},
  };
  return columns;
}

GenerationSource SummarizeGeneration(const Population& pop, const GenerationSummary& summary) {
  assert(!pop.empty());
  GenerationSource s;
  s.summary = summary;
  std::vector<double> f;
  double steps_sum = 0;
  std::size_t best = 0;
  std::vector<std::uint64_t> hashes;
  for (std::size_t i = 0; i < pop.size(); ++i) {
    f.push_back(pop[i].result.fitness);
    steps_sum += pop[i].result.steps;
    s.steps_max = std::max(s.steps_max, pop[i].result.steps);
    if (pop[i].result.fitness > pop[best].result.fitness) best = i;
    hashes.push_back(pop[i].genome.Hash());
  }
  std::sort(hashes.begin(), hashes.end());
  s.distinct_genomes = static_cast<int>(std::unique(hashes.begin(), hashes.end()) - hashes.begin());
  const double n = static_cast<double>(pop.size());
  // NOTE: the mean sums in population order (not sorted): that order is part of the bits on file.
  s.fitness_mean = std::accumulate(f.begin(), f.end(), 0.0) / n;
  s.fitness_max = *std::max_element(f.begin(), f.end());
  s.fitness_min = *std::min_element(f.begin(), f.end());
  s.fitness_median = Median(std::move(f));
  s.steps_mean = steps_sum / n;
  s.best_id = pop[best].id;
  return s;
}

std::size_t ColumnIndex(std::span<const ColumnSpec* const> columns, std::string_view name) {
  for (std::size_t i = 0; i < columns.size(); ++i) {
    if (columns[i]->name == name) return i;
  }
  assert(false && "a column of pdw's own table");
  return 0;
}

namespace {

/// The refusal of a run file that could not be opened: a missing one suggests the wrong folder, an
/// existing one names the system's reason (no permission, most often), so a user knows which to fix.
[[noreturn]] void RefuseUnopenedRunFile(const std::string& path) {
  const int reason = errno;  // NOTE: read first: the filesystem query below may set errno itself
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) {
    ThrowInputError(path, 0, "", "cannot open the run file (is this a run directory written by pdw evolve?)");
  }
  ThrowInputError(path, 0, "", std::string("cannot open the run file (") +
                                   (reason != 0 ? std::strerror(reason) : "unreadable") + ")");
}

}  // namespace

void CsvFail(const std::string& path, const CsvRecord& row, std::string_view column, const std::string& what) {
  ThrowInputError(path, row.line, std::string(column), what);
}

void ReadRunCsv(const std::string& path, std::span<const ColumnSpec* const> columns,
                const std::function<void(const CsvRecord&)>& on_row, std::uintmax_t max_bytes) {
  errno = 0;  // so that a failed open leaves its own reason there, not an older one
  std::ifstream in(path, std::ios::binary);
  if (!in) RefuseUnopenedRunFile(path);
  std::string expected;
  for (const ColumnSpec* c : columns) (expected += expected.empty() ? "" : ",") += c->name;

  std::string line;
  std::uintmax_t offset = 0;
  int line_no = 0;
  CsvRecord rec;
  rec.values.resize(columns.size());
  std::vector<std::string_view> fields;
  while (offset < max_bytes && std::getline(in, line)) {
    ++line_no;
    const bool has_newline = !in.eof();
    offset += line.size() + (has_newline ? 1 : 0);
    if (offset > max_bytes) ThrowInputError(path, line_no, "", "the checkpoint's size of this file ends inside this line");
    if (!has_newline) ThrowInputError(path, line_no, "", "the last line is cut short (no newline): a damaged or unfinished file");
    fields.clear();
    std::size_t start = 0;
    while (true) {
      const std::size_t comma = line.find(',', start);
      fields.push_back(std::string_view(line).substr(start, comma == std::string::npos ? std::string::npos : comma - start));
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
    if (line_no == 1) {
      if (line == expected) continue;
      // An older pdw's file: its columns are this pdw's, in order, with some of today's missing (the
      // gait columns of individuals.csv, the archive columns of generations.csv came later). Said as
      // such, rather than as a header that is "not pdw's".
      // Only those later columns may be missing: any other gap is a damaged header, said below.
      static constexpr std::string_view kAddedLater[] = {"gait_class",       "class_steps",       "strides",
                                                         "duty_factor_left", "duty_factor_right", "flight_fraction",
                                                         "filled_cells",     "coverage",          "qd_score"};
      std::size_t matched = 0;
      bool older = true;
      std::string missing;
      for (const ColumnSpec* c : columns) {
        if (matched < fields.size() && fields[matched] == c->name) {
          ++matched;
        } else {
          older = older && std::find(std::begin(kAddedLater), std::end(kAddedLater), c->name) != std::end(kAddedLater);
          (missing += missing.empty() ? "" : ", ") += c->name;
        }
      }
      if (older && matched == fields.size() && matched < columns.size()) {
        ThrowInputError(path, 1, "",
                        "written by an older pdw, without the columns " + missing +
                            " that this pdw writes and reads; make the run again with this pdw (or read it "
                            "with the pdw that wrote it)");
      }
      for (std::size_t i = 0; i < columns.size(); ++i) {
        if (i >= fields.size() || fields[i] != columns[i]->name) {
          ThrowInputError(path, 1, std::string(columns[i]->name),
                          "the header is not pdw's: column " + std::to_string(i + 1) + " is '" +
                              (i < fields.size() ? std::string(fields[i]) : std::string()) + "', expected '" +
                              std::string(columns[i]->name) + "'");
        }
      }
      ThrowInputError(path, 1, std::string(fields[columns.size()]),
                      "the header is not pdw's: it has " + std::to_string(fields.size()) + " columns, pdw writes " +
                          std::to_string(columns.size()));
    }
    if (fields.size() != columns.size()) {
      ThrowInputError(path, line_no, "",
                      "the row has " + std::to_string(fields.size()) + " fields, the header " + std::to_string(columns.size()));
    }
    for (std::size_t i = 0; i < columns.size(); ++i) {
      const std::string error = ParseField(*columns[i], fields[i], rec.values[i]);
      if (!error.empty()) ThrowInputError(path, line_no, std::string(columns[i]->name), error);
    }
    rec.line = line_no;
    rec.end_offset = offset;
    on_row(rec);
  }
  if (line_no == 0) ThrowInputError(path, 0, "", "the file is empty (no header line)");
}

json ParseRunJson(const std::string& text, const std::string& path) {
  auto line_of = [&](std::size_t byte) {
    byte = std::min(byte, text.size());
    return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(byte), '\n'));
  };
  // The keys seen in each open object; a key seen twice is refused where its second copy is.
  std::vector<std::vector<std::string>> open;
  std::string duplicate;
  std::size_t searched = 0;
  const json::parser_callback_t on_event = [&](int, json::parse_event_t event, json& parsed) {
    if (event == json::parse_event_t::object_start) open.emplace_back();
    if (event == json::parse_event_t::object_end && !open.empty()) open.pop_back();
    if (event == json::parse_event_t::key && !open.empty() && duplicate.empty()) {
      const std::string key = parsed.get<std::string>();
      auto& seen = open.back();
      if (std::find(seen.begin(), seen.end(), key) != seen.end()) duplicate = key;
      seen.push_back(key);
    }
    return true;
  };
  json j;
  try {
    j = json::parse(text, on_event);
  } catch (const json::parse_error& e) {
    ThrowInputError(path, line_of(e.byte), "", "malformed JSON");
  }
  if (!duplicate.empty()) {
    // NOTE: nlohmann reports no positions for keys: the line is that of the key's second appearance.
    const std::string quoted = "\"" + duplicate + "\"";
    searched = text.find(quoted);
    const std::size_t second = searched == std::string::npos ? 0 : text.find(quoted, searched + 1);
    ThrowInputError(path, line_of(second == std::string::npos ? searched : second), duplicate,
                    "given twice in one object");
  }
  return j;
}

// ---- champion.json ----

std::string ChampionText(const Individual& champion, int generation) {
  const json j = {{"description", "champion of the run in this directory"},
                  {"genes", GenesToJson(champion.genome)},
                  {"result", ToJson(champion.result)},
                  {"origin", {{"id", champion.id}, {"generation", generation}}}};
  return j.dump(2) + "\n";
}

namespace {

using KeyPath = std::vector<std::string_view>;

/// 1-based line of `"k1"`, then `"k2"` after it, ... (nlohmann reports no positions for values).
int LineOfKey(const std::string& text, const KeyPath& keys) {
  std::size_t at = 0;
  for (std::string_view k : keys) {
    const std::size_t found = text.find("\"" + std::string(k) + "\"", at);
    if (found == std::string::npos) break;
    at = found;
  }
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
}

KeyPath Then(KeyPath where, std::string_view key) {
  where.push_back(key);
  return where;
}

class ChampionReader {
 public:
  ChampionReader(std::string path, std::string text) : path_(std::move(path)), text_(std::move(text)) {}

  [[noreturn]] void Fail(const KeyPath& keys, const std::string& what) const {
    std::string key;
    for (std::string_view k : keys) (key += key.empty() ? "" : ".") += k;
    ThrowInputError(path_, LineOfKey(text_, keys), key, what);
  }

  /// Refuses any key of `obj` outside `allowed`.
  void OnlyKeys(const json& obj, const KeyPath& where, std::initializer_list<std::string_view> allowed) const {
    for (const auto& [key, value] : obj.items()) {
      if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
        std::string list;
        for (std::string_view a : allowed) (list += list.empty() ? "" : ", ") += a;
        Fail(Then(where, key), "unknown key; allowed: " + list);
      }
    }
  }

  /// Refuses any key of `obj` that `written` (what pdw's writer makes) does not have.
  void OnlyKeysOf(const json& obj, const KeyPath& where, const json& written) const {
    for (const auto& [key, value] : obj.items()) {
      if (!written.contains(key)) {
        std::string list;
        for (const auto& [k, v] : written.items()) (list += list.empty() ? "" : ", ") += k;
        Fail(Then(where, key), "unknown key; allowed: " + list);
      }
    }
  }

  const json& Need(const json& obj, const KeyPath& where, std::string_view key) const {
    if (!obj.contains(key)) Fail(Then(where, key), "missing");
    return obj.at(std::string(key));
  }

  /// A number; null stands for a non-finite value when `null_is_nan` (JSON has no NaN).
  double Number(const json& obj, const KeyPath& where, std::string_view key, bool null_is_nan,
                double lo = -HUGE_VAL, double hi = HUGE_VAL) const {
    const json& v = Need(obj, where, key);
    if (v.is_null() && null_is_nan) return std::nan("");
    if (!v.is_number()) Fail(Then(where, key), "is not a number");
    const double x = v.get<double>();
    if (!std::isfinite(x) || x < lo || x > hi) {
      Fail(Then(where, key), FormatNumber(x) + " is out of range " + RangeText(lo, hi));
    }
    return x;
  }

  std::int64_t Whole(const json& obj, const KeyPath& where, std::string_view key, double lo, double hi) const {
    const double x = Number(obj, where, key, false, lo, hi);
    if (x != std::floor(x)) Fail(Then(where, key), FormatNumber(x) + " is not a whole number");
    return static_cast<std::int64_t>(x);
  }

  ChampionRecord Read() const {
    const json j = ParseRunJson(text_, path_);
    if (!j.is_object()) ThrowInputError(path_, 1, "", "champion.json must be a JSON object");
    OnlyKeys(j, {}, {"description", "genes", "result", "origin"});
    ChampionRecord c;
    const json& genes = Need(j, {}, "genes");
    if (!genes.is_object()) Fail({"genes"}, "is not an object");
    for (const auto& [key, value] : genes.items()) {
      const auto g = FindGene(key);
      if (!g) Fail({"genes", key}, "unknown gene; allowed: " + std::string(AllGeneNames()));
      c.genome.values[Index(*g)] = Number(genes, {"genes"}, key, false);
      c.has_gene[Index(*g)] = true;
    }
    for (std::size_t g = 0; g < kTableOneGeneCount; ++g) {
      if (!c.has_gene[g]) Fail({"genes", kGenes[g].name}, "missing; every Table I gene is required");
    }
    const json& res = Need(j, {}, "result");
    if (!res.is_object()) Fail({"result"}, "is not an object");
    // The keys pdw writes are those of its own writer (so a result field added there is known here).
    OnlyKeysOf(res, {"result"}, ToJson(Evaluation{}));
    Evaluation& e = c.result;
    e.steps = static_cast<int>(Whole(res, {"result"}, "steps", 0, kMaxCount));
    e.distance = Number(res, {"result"}, "distance", true);
    e.lifetime = Number(res, {"result"}, "lifetime", true);
    e.avg_hip = Number(res, {"result"}, "avg_hip", true);
    e.avg_roll = Number(res, {"result"}, "avg_roll", true);
    e.froude = Number(res, {"result"}, "froude", true);
    e.flight_time = Number(res, {"result"}, "flight_time", true);
    e.fitness = Number(res, {"result"}, "fitness", false);
    const json& death = Need(res, {"result"}, "death_reason");
    const auto reason = death.is_string() ? ParseDeathReason(death.get<std::string>()) : std::nullopt;
    if (!reason) Fail({"result", "death_reason"}, "is not one of: " + Vocabulary(DeathReasonNames()));
    e.death = *reason;
    if (res.contains("energy")) {
      const json& en = res.at("energy");
      if (!en.is_object()) Fail({"result", "energy"}, "is not an object");
      OnlyKeysOf(en, {"result", "energy"}, ToJson(Evaluation{}).at("energy"));
      e.energy.initial = Number(en, {"result", "energy"}, "initial", true);
      e.energy.final = Number(en, {"result", "energy"}, "final", true);
      e.energy.max_rise = Number(en, {"result", "energy"}, "max_rise", true);
    }
    if (res.contains("engine_messages")) {
      e.engine_messages = static_cast<int>(Whole(res, {"result"}, "engine_messages", 0, kMaxCount));
    }
    if (res.contains("limit_cycle")) {
      // The limit cycle's own reader; what it would write back must be what is on file, so an unknown
      // key or a wrong type inside it is refused too.
      const json& lc = res.at("limit_cycle");
      try {
        e.limit_cycle = LimitCycleFromJson(lc);
      } catch (const json::exception&) {
        Fail({"result", "limit_cycle"}, "is not a limit cycle as pdw writes it");
      }
      if (ToJson(e.limit_cycle) != lc || e.limit_cycle.period < 0 || e.limit_cycle.period > 4) {
        Fail({"result", "limit_cycle"}, "is not a limit cycle as pdw writes it");
      }
    }
    const json& origin = Need(j, {}, "origin");
    if (!origin.is_object()) Fail({"origin"}, "is not an object");
    OnlyKeys(origin, {"origin"}, {"id", "generation"});
    c.id = Whole(origin, {"origin"}, "id", 0, kMaxId);
    c.generation = static_cast<int>(Whole(origin, {"origin"}, "generation", 0, kMaxCount));
    return c;
  }

 private:
  std::string path_;
  std::string text_;
};

}  // namespace

ChampionRecord ReadChampion(const std::string& path) {
  errno = 0;  // so that a failed open leaves its own reason there, not an older one
  std::ifstream in(path, std::ios::binary);
  if (!in) RefuseUnopenedRunFile(path);
  // A champion file is a few kilobytes; refuse a huge one before reading it into memory.
  constexpr std::streamoff kMaxBytes = 1 << 20;
  in.seekg(0, std::ios::end);
  if (in.tellg() > kMaxBytes) ThrowInputError(path, 0, "", "larger than 1 MiB: not a champion.json pdw wrote");
  in.seekg(0);
  std::ostringstream text;
  text << in.rdbuf();
  return ChampionReader(path, text.str()).Read();
}

nlohmann::json ChampionGenesJson(const ChampionRecord& champion) {
  json genes = json::object();
  for (std::size_t g = 0; g < kGeneCount; ++g) {
    if (champion.has_gene[g]) genes[std::string(kGenes[g].name)] = champion.genome.values[g];
  }
  return {{"genes", genes}};
}

}  // namespace pdw
