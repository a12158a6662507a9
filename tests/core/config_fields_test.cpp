// The field list (core/config_fields.hpp) is the one statement of every config field's range: these
// tests hold the docs to it (configs/README.md and the comments of core/config.hpp), and check that
// a config at the edge of every range is written and read back unchanged and gives finite metrics.

#include "core/config_fields.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/config.hpp"
#include "core/genome.hpp"
#include "core/input_error.hpp"
#include "sim/evaluate.hpp"

namespace pdw {
namespace {

std::string Num(double x) {
  std::ostringstream s;
  s.precision(10);
  s << x;
  return s.str();
}

std::string ReadSource(const std::string& relative) {
  std::ifstream in(std::string(PDW_SOURCE_DIR) + "/" + relative);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

template <typename E>
std::string Joined(E e, const std::string& separator) {
  std::string s;
  for (const auto name : EnumNames(e)) s += (s.empty() ? "" : separator) + std::string(name);
  return s;
}

/// One field as the docs state it.
struct DocumentedField {
  std::string key;          ///< "world.slope_deg"
  std::string readme_row;   ///< its row in configs/README.md's table of keys
  std::string header_range; ///< what its comment in core/config.hpp must say ("" for a bool)
  std::string unit;
};

/// Collects the documented form of each field from the field list.
struct DocVisitor {
  std::vector<DocumentedField> fields;
  std::string section;
  void Section(const char* name) { section += (section.empty() ? "" : ".") + std::string(name); }
  void EndSection() { section.resize(section.rfind('.') == std::string::npos ? 0 : section.rfind('.')); }
  void Add(const char* k, const std::string& unit, const std::string& def, const std::string& range,
           const std::string& header_range) {
    const std::string key = section + "." + k;
    fields.push_back({key, "| `" + key + "` | " + (unit.empty() ? "-" : unit) + " | " + def + " | " + range + " |",
                      header_range, unit});
  }
  void Number(const char* k, double& x, Range r, const char* unit) {
    Add(k, unit, Num(x), RangeText(r.lo, r.hi), "range " + RangeText(r.lo, r.hi));
  }
  void Integer(const char* k, int& x, int lo, int hi) {
    Add(k, "", std::to_string(x), RangeText(lo, hi), "range " + RangeText(lo, hi));
  }
  void Unsigned64(const char* k, std::uint64_t& x) { Add(k, "", std::to_string(x), "[0, 2^64)", "range [0, 2^64)"); }
  void Bool(const char* k, bool& x) { Add(k, "", x ? "true" : "false", "true, false", ""); }
  void Path(const char* k, std::string& x) {
    Add(k, "", x.empty() ? "none" : x, "a genome file, relative to the config's folder", "");
  }
  template <typename E>
  void Choice(const char* k, E& x) {
    Add(k, "", std::string(ToString(x)), Joined(x, ", "), Joined(x, " | "));
  }
};

std::vector<DocumentedField> AllFields() {
  Config c = Config::Defaults();
  DocVisitor v;
  VisitConfigFields(c, v);
  return v.fields;
}

TEST(ConfigDocs, ReadmeStatesEveryFieldWithTheEnforcedRangeAndDefault) {
  const std::string readme = ReadSource("configs/README.md");
  const auto fields = AllFields();
  ASSERT_GT(fields.size(), 40u);
  for (const auto& f : fields) EXPECT_NE(readme.find(f.readme_row), std::string::npos) << "configs/README.md lacks\n" << f.readme_row;
}

TEST(ConfigDocs, HeaderCommentsStateTheEnforcedRangeAndUnit) {
  const std::string header = ReadSource("src/core/config.hpp");
  for (const auto& f : AllFields()) {
    const std::string name = f.key.substr(f.key.rfind('.') + 1);
    // The line that declares the field (" name = default; ///< ...").
    const std::size_t at = header.find(" " + name + " = ");
    ASSERT_NE(at, std::string::npos) << f.key;
    const std::size_t begin = header.rfind('\n', at) + 1;
    const std::string line = header.substr(begin, header.find('\n', at) - begin);
    if (!f.header_range.empty()) {
      EXPECT_NE(line.find(f.header_range), std::string::npos) << f.key << ": " << line;
    }
    if (f.unit.empty()) {
      EXPECT_EQ(line.find("unit:"), std::string::npos) << f.key << ": " << line;
    } else {
      EXPECT_NE(line.find("unit: " + f.unit), std::string::npos) << f.key << ": " << line;
    }
  }
}

TEST(ConfigDocs, ReadmeStatesEveryGenesRangeAndLimits) {
  const std::string readme = ReadSource("configs/README.md");
  for (const GeneInfo& g : kGenes) {
    const std::string fixed = g.table_one ? "evolves"
                              : g.name == "slope" ? "fixed at world.slope_deg"
                                                  : "fixed at " + Num(g.fixed);
    const std::string row = "| `" + std::string(g.name) + "` | " + std::string(g.unit) + " | " + RangeText(g.min, g.max) +
                            " | " + RangeText(g.limit_lo, g.limit_hi) + " | " + fixed + " |";
    EXPECT_NE(readme.find(row), std::string::npos) << "configs/README.md lacks\n" << row;
  }
}

TEST(GeneTable, DefaultsLieWithinTheLimitsAndConvertToSi) {
  for (std::size_t i = 0; i < kGeneCount; ++i) {
    const GeneInfo& g = kGenes[i];
    EXPECT_LE(g.limit_lo, g.min) << g.name;
    EXPECT_LE(g.min, g.max) << g.name;
    EXPECT_LE(g.max, g.limit_hi) << g.name;
    EXPECT_TRUE(g.min <= g.fixed && g.fixed <= g.max) << g.name;
    // Degrees become radians; "per degree" becomes "per radian"; everything else is SI already.
    const bool degrees = g.unit.find("degree") != std::string_view::npos;
    const bool per_degree = g.unit.find("degree^-1") != std::string_view::npos;
    const double expected = per_degree ? 180.0 / std::numbers::pi : degrees ? std::numbers::pi / 180.0 : 1.0;
    EXPECT_NEAR(ToSi(static_cast<Gene>(i), 1.0), expected, 1e-15 * expected) << g.name;
  }
}

TEST(GeneTable, TheBodyIsBuiltInSiThroughTheTable) {
  const Config c = LoadConfig(std::string(PDW_SOURCE_DIR) + "/configs/reference.yaml");
  const Genome g = LoadGenome(std::string(PDW_SOURCE_DIR) + "/configs/genomes/reference.json", c);
  const WalkerSpec s = SpecFor(g, c);
  EXPECT_EQ(s.slope, ToSi(Gene::slope, g[Gene::slope]));
  EXPECT_EQ(s.hip_stiffness, ToSi(Gene::kappa_hip, g[Gene::kappa_hip]));
  EXPECT_EQ(s.hip_damping, ToSi(Gene::C_hip, g[Gene::C_hip]));
  EXPECT_EQ(s.roll0, ToSi(Gene::r_ini, g[Gene::r_ini]));
  EXPECT_EQ(s.pitch0, ToSi(Gene::p_ini, g[Gene::p_ini]));
  EXPECT_EQ(s.split0, ToSi(Gene::theta_ini, g[Gene::theta_ini]));
  EXPECT_EQ(s.split_rate0, ToSi(Gene::omega_ini, g[Gene::omega_ini]));
  EXPECT_EQ(s.speed0, g[Gene::v_ini]);
  EXPECT_NEAR(s.hip_stiffness, g[Gene::kappa_hip] * 57.29577951308232, 1e-12);
}

/// Sets field number `target` of the list to the low (`high` false) or high edge of its range.
struct EdgeSetter {
  int target;
  bool high;
  int index = 0;
  std::string key;
  std::string section;
  bool Hit(const char* k) {
    if (index++ != target) return false;
    key = section + "." + k;
    return true;
  }
  void Section(const char* name) { section += (section.empty() ? "" : ".") + std::string(name); }
  void EndSection() { section.resize(section.rfind('.') == std::string::npos ? 0 : section.rfind('.')); }
  void Number(const char* k, double& x, Range r, const char*) {
    if (Hit(k)) x = high ? r.hi : r.lo;
  }
  void Integer(const char* k, int& x, int lo, int hi) {
    if (Hit(k)) x = high ? hi : lo;
  }
  void Unsigned64(const char* k, std::uint64_t& x) {
    if (Hit(k)) x = high ? std::numeric_limits<std::uint64_t>::max() : 0;
  }
  void Bool(const char* k, bool& x) {
    if (Hit(k)) x = high;
  }
  // NOTE: a path has no range: not counted as a field with edges (tests/core/config_test.cpp tests it).
  void Path(const char*, std::string&) {}
  template <typename E>
  void Choice(const char* k, E& x) {
    if (Hit(k)) x = static_cast<E>(high ? EnumNames(x).size() - 1 : 0);
  }
};

/// The reference config with field `target` at one edge; key names the field ("" past the end).
Config AtEdge(const Config& base, int target, bool high, std::string& key) {
  Config c = base;
  EdgeSetter set{target, high, 0, "", ""};
  VisitConfigFields(c, set);
  key = set.key;
  // The slope gene follows the world when fixed, as the parser makes it.
  if (key == "world.slope_deg") {
    GeneBounds& s = c.genes[Index(Gene::slope)];
    s.fixed = c.world.slope_deg;
    s.min = std::min(s.min, s.fixed);
    s.max = std::max(s.max, s.fixed);
  }
  // The power shapes the Froude floor's share, and is refused without a floor.
  if (key == "fitness.staged_froude_power") c.fitness.staged_froude_min = 0.01;
  // The half-step life judges the staged reward only, and is refused beside another fitness.
  if (key == "fitness.staged_half_step" && c.fitness.staged_half_step) c.fitness.function = FitnessFunction::kStaged;
  // The Froude ceiling shapes the staged fitness only, and is refused beside another too.
  if (key == "fitness.staged_froude_max" && c.fitness.staged_froude_max > 0.0) c.fitness.function = FitnessFunction::kStaged;
  return c;
}

void ExpectRoundTrip(const Config& c, const std::string& what) {
  ASSERT_NO_THROW(Validate(c)) << what;
  const std::string yaml = ToYaml(c);
  Config back;
  try {
    back = ParseConfig(yaml, "resolved.yaml");
  } catch (const InputError& e) {
    FAIL() << what << ": pdw refused what it wrote: " << e.what() << "\n" << yaml;
  }
  EXPECT_EQ(back, c) << what << "\n" << yaml;
  EXPECT_EQ(ToYaml(back), yaml) << what;
}

TEST(ConfigRoundTrip, EveryFileInConfigsResolvesAndReadsBackUnchanged) {
  int files = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(std::string(PDW_SOURCE_DIR) + "/configs")) {
    if (entry.path().extension() != ".yaml") continue;
    ++files;
    ExpectRoundTrip(LoadConfig(entry.path().string()), entry.path().string());
  }
  EXPECT_GE(files, 16);
}

TEST(ConfigRoundTrip, EveryFieldAtBothEdgesOfItsRange) {
  const Config base = Config::Defaults();
  std::string key;
  int fields = 0;
  for (int i = 0;; ++i) {
    const Config lo = AtEdge(base, i, false, key);
    if (key.empty()) break;
    ++fields;
    ExpectRoundTrip(lo, key + " at its low edge");
    ExpectRoundTrip(AtEdge(base, i, true, key), key + " at its high edge");
  }
  // A path (evolution.base_genome) has no edges: the parser reads and checks it
  // (tests/core/config_base_genome_test.cpp).
  EXPECT_EQ(fields + 1, static_cast<int>(AllFields().size()));
}

TEST(ConfigRoundTrip, EveryGeneAtItsPhysicalLimits) {
  for (std::size_t i = 0; i < kGeneCount; ++i) {
    const GeneInfo& g = kGenes[i];
    Config c = Config::Defaults();
    c.genes[i] = {g.limit_lo, g.limit_hi, true, 0.0};
    ExpectRoundTrip(c, std::string(g.name) + " evolving over its limits");
    c.genes[i] = {g.limit_hi, g.limit_hi, true, 0.0};
    ExpectRoundTrip(c, std::string(g.name) + " evolving at its upper limit only");
    c.genes[i] = {g.limit_lo, g.max, false, g.limit_lo};
    ExpectRoundTrip(c, std::string(g.name) + " fixed at its lower limit");
    c.genes[i] = {g.min, g.limit_hi, false, g.limit_hi};
    ExpectRoundTrip(c, std::string(g.name) + " fixed at its upper limit");
  }
}

/// Every metric of `e` is a finite number, and its JSON reads back to the same numbers.
void ExpectFiniteAndFaithful(const Evaluation& e, const std::string& what) {
  for (const double x : {e.distance, e.lifetime, e.avg_hip, e.avg_roll, e.froude, e.flight_time, e.fitness,
                         e.energy.initial, e.energy.final, e.energy.max_rise}) {
    EXPECT_TRUE(std::isfinite(x)) << what << ": " << ToJson(e).dump();
  }
  const std::string text = ToJson(e).dump();
  EXPECT_EQ(text.find("null"), std::string::npos) << what << ": " << text;
  const Evaluation back = EvaluationFromJson(nlohmann::json::parse(text));
  EXPECT_EQ(back.froude, e.froude) << what;
  EXPECT_EQ(back.fitness, e.fitness) << what;
  EXPECT_EQ(back.avg_hip, e.avg_hip) << what;
}

// NOTE: each life is cut to 1 s of simulated time (1000 steps at the default step) to keep the
// test short; a range whose edge makes a metric infinite does so from the first steps (a tiny
// gravity made the Froude number infinite whatever the life's length).
constexpr double kEdgeLife = 1.0;

TEST(ConfigEdges, EveryFieldAtBothEdgesGivesFiniteMetrics) {
  Config base = LoadConfig(std::string(PDW_SOURCE_DIR) + "/configs/reference.yaml");
  const Genome genome = LoadGenome(std::string(PDW_SOURCE_DIR) + "/configs/genomes/reference.json", base);
  std::string key;
  for (int i = 0;; ++i) {
    for (const bool high : {false, true}) {
      Config c = AtEdge(base, i, high, key);
      if (key.empty()) return;
      c.simulation.max_time = std::min(c.simulation.max_time, kEdgeLife);
      ExpectFiniteAndFaithful(Evaluate(genome, c), key + (high ? " high" : " low"));
    }
  }
}

TEST(ConfigEdges, EveryGeneAtItsPhysicalLimitsGivesFiniteMetrics) {
  Config base = LoadConfig(std::string(PDW_SOURCE_DIR) + "/configs/reference.yaml");
  base.simulation.max_time = kEdgeLife;
  const Genome reference = LoadGenome(std::string(PDW_SOURCE_DIR) + "/configs/genomes/reference.json", base);
  for (std::size_t i = 0; i < kGeneCount; ++i) {
    const GeneInfo& g = kGenes[i];
    for (const double value : {g.limit_lo, g.limit_hi}) {
      Config c = base;
      c.genes[i] = {g.limit_lo, g.limit_hi, true, 0.0};
      Genome body = reference;
      body.values[i] = value;
      ExpectFiniteAndFaithful(Evaluate(body, c), std::string(g.name) + " = " + Num(value));
    }
  }
}

TEST(ConfigEdges, TheLowestGravityKeepsTheFroudeNumberFinite) {
  // Fr = v^2 / (g l): with g = 1e-300 it was infinite, JSON got null and the run became unreadable.
  Config c = LoadConfig(std::string(PDW_SOURCE_DIR) + "/configs/reference.yaml");
  const Genome genome = LoadGenome(std::string(PDW_SOURCE_DIR) + "/configs/genomes/reference.json", c);
  c.world.gravity = 0.1;
  c.simulation.max_time = 2.0;
  const Evaluation e = Evaluate(genome, c);
  ExpectFiniteAndFaithful(e, "gravity 0.1");
  EXPECT_GT(e.froude, 0.0);
  c.world.gravity = 0.099;
  EXPECT_THROW(Validate(c), InputError);
}

}  // namespace
}  // namespace pdw
