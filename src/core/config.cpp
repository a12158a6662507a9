#include "core/config.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <list>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <vector>

#include "core/config_fields.hpp"
#include "core/genome.hpp"
#include "core/input_error.hpp"
#include "core/input_file.hpp"

namespace pdw {
namespace {

/// A number as messages print it: up to 10 significant digits, no trailing zeros.
std::string Num(double x) {
  std::ostringstream s;
  s.precision(10);
  s << x;
  return s.str();
}

template <typename E>
std::string NameList(E e) {
  std::string list;
  for (const std::string_view name : EnumNames(e)) list += (list.empty() ? "" : ", ") + std::string(name);
  return list;
}

/// Reads one YAML mapping, field by field, remembering which keys were used so that an unknown or
/// misspelt key is an error rather than a silent default. It only converts types: ranges are
/// Validate's (one check for parsed configs and configs built in code alike).
class SectionReader {
 public:
  /// `lines`, if given, receives the line of every key read (owned by the caller).
  SectionReader(const YAML::Node& node, std::string file, std::string prefix, std::map<std::string, int>* lines)
      : node_(node), file_(std::move(file)), prefix_(std::move(prefix)), lines_(lines) {
    if (!node_ || node_.IsNull()) return;
    if (!node_.IsMap()) Fail(node_, prefix_, "must be a mapping of key: value");
    // NOTE: YAML forbids duplicate keys, but yaml-cpp keeps both and node[key] finds the first, so
    // `slope_deg: 5` then `slope_deg: 30` would silently mean 5. Refuse them here, per mapping read,
    // which also keeps the work linear however many aliases a file holds.
    for (auto it = node_.begin(); it != node_.end(); ++it) {
      if (!it->first.IsScalar()) Fail(it->first, prefix_, "a key must be a plain name, not a list or a mapping");
      const std::string k = it->first.Scalar();
      const int line = LineOf(it->first);
      const auto [seen, fresh] = key_lines_.emplace(k, line);
      if (!fresh) {
        Fail(it->first, Key(k), "duplicate key (first given at line " + std::to_string(seen->second) +
                                    "); a key may appear once in a mapping");
      }
    }
  }

  /// `allowed` and `unit` only make the message of a non-number helpful; Validate checks ranges.
  void Number(const char* key, double& out, Range allowed, const std::string& unit) {
    const YAML::Node v = Take(key);
    if (!v) return;
    try {
      if (!v.IsScalar()) throw YAML::Exception(v.Mark(), "");
      out = v.as<double>();
    } catch (const YAML::Exception&) {
      Fail(v, Key(key), "'" + Scalar(v) + "' is not a number; allowed " + RangeText(allowed.lo, allowed.hi, unit));
    }
  }

  void Integer(const char* key, int& out, int lo, int hi) {
    const YAML::Node v = Take(key);
    if (!v) return;
    long long x = 0;
    try {
      if (!v.IsScalar()) throw YAML::Exception(v.Mark(), "");
      x = v.as<long long>();
    } catch (const YAML::Exception&) {
      Fail(v, Key(key), "'" + Scalar(v) + "' is not a whole number; allowed " + RangeText(lo, hi));
    }
    // Out of int's range it cannot be stored for Validate to judge: say so here, with the range.
    if (x < lo || x > hi) Fail(v, Key(key), std::to_string(x) + " is out of range " + RangeText(lo, hi));
    out = static_cast<int>(x);
  }

  void Unsigned64(const char* key, std::uint64_t& out) {
    const YAML::Node v = Take(key);
    if (!v) return;
    try {
      if (!v.IsScalar() || Scalar(v).starts_with("-")) throw YAML::Exception(v.Mark(), "");
      out = v.as<std::uint64_t>();
    } catch (const YAML::Exception&) {
      Fail(v, Key(key), "'" + Scalar(v) + "' is not a whole number in [0, 2^64)");
    }
  }

  void Bool(const char* key, bool& out) {
    const YAML::Node v = Take(key);
    if (!v) return;
    try {
      if (!v.IsScalar()) throw YAML::Exception(v.Mark(), "");
      out = v.as<bool>();
    } catch (const YAML::Exception&) {
      Fail(v, Key(key), "'" + Scalar(v) + "' is not true or false");
    }
  }

  void Path(const char* key, std::string& out) {
    const YAML::Node v = Take(key);
    if (!v) return;
    if (!v.IsScalar() || v.Scalar().empty()) Fail(v, Key(key), "'" + Scalar(v) + "' is not a file name");
    out = v.Scalar();
  }

  template <typename E>
  void Choice(const char* key, E& out) {
    const YAML::Node v = Take(key);
    if (!v) return;
    const auto names = EnumNames(out);
    for (std::size_t i = 0; i < names.size(); ++i) {
      if (v.IsScalar() && names[i] == v.Scalar()) {
        out = static_cast<E>(i);
        return;
      }
    }
    Fail(v, Key(key), "'" + Scalar(v) + "' is not one of: " + NameList(out));
  }

  YAML::Node Take(const char* key) {
    if (!node_ || !node_.IsMap()) return YAML::Node(YAML::NodeType::Undefined);
    seen_.insert(key);
    YAML::Node v = node_[key];
    // NOTE: the key's line, not the value's: an empty value's mark is where the next token starts
    // (the line below), and a section's value starts on the line below its key.
    const auto line = key_lines_.find(key);
    if (v && lines_) (*lines_)[Key(key)] = line != key_lines_.end() ? line->second : LineOf(v);
    if (v && v.IsNull()) ThrowInputError(file_, line != key_lines_.end() ? line->second : LineOf(v), Key(key), "has no value");
    return v;
  }

  /// Every key of the mapping must have been read.
  void Finish(const std::string& allowed_hint = "") const {
    if (!node_ || !node_.IsMap()) return;
    for (auto it = node_.begin(); it != node_.end(); ++it) {
      const std::string k = it->first.Scalar();
      if (!seen_.count(k)) {
        std::string allowed = allowed_hint;
        if (allowed.empty()) {
          for (const auto& s : seen_) allowed += (allowed.empty() ? "" : ", ") + s;
        }
        Fail(it->first, Key(k), "unknown key; allowed: " + allowed);
      }
    }
  }

  [[noreturn]] void Fail(const YAML::Node& at, const std::string& key, const std::string& what) const {
    ThrowInputError(file_, LineOf(at), key, what);
  }

  std::string Key(const std::string& k) const { return prefix_.empty() ? k : prefix_ + "." + k; }

  static int LineOf(const YAML::Node& n) { return n.Mark().is_null() ? 0 : n.Mark().line + 1; }

 private:
  static std::string Scalar(const YAML::Node& v) {
    if (v.IsScalar()) return v.Scalar();
    return v.IsSequence() ? "a list" : "a mapping";
  }
  YAML::Node node_;
  std::string file_;
  std::string prefix_;
  std::map<std::string, int>* lines_;
  std::map<std::string, int> key_lines_;  ///< the line of each key of the mapping (1-based)
  std::set<std::string> seen_;
};

/// Reads the fields of VisitConfigFields from the YAML sections.
class ParseVisitor {
 public:
  ParseVisitor(SectionReader& top, std::string file, std::map<std::string, int>& lines)
      : top_(top), file_(std::move(file)), lines_(lines) {}
  /// A section at the top, or nested in the open one (evolution.map_elites).
  void Section(const char* name) {
    if (sections_.empty()) {
      sections_.emplace_back(top_.Take(name), file_, name, &lines_);
    } else {
      SectionReader& outer = sections_.back();
      sections_.emplace_back(outer.Take(name), file_, outer.Key(name), &lines_);
    }
  }
  void EndSection() {
    sections_.back().Finish();
    sections_.pop_back();
  }
  void Number(const char* k, double& x, Range r, const char* unit) { sections_.back().Number(k, x, r, unit); }
  void Integer(const char* k, int& x, int lo, int hi) { sections_.back().Integer(k, x, lo, hi); }
  void Unsigned64(const char* k, std::uint64_t& x) { sections_.back().Unsigned64(k, x); }
  void Bool(const char* k, bool& x) { sections_.back().Bool(k, x); }
  void Path(const char* k, std::string& x) { sections_.back().Path(k, x); }
  template <typename E>
  void Choice(const char* k, E& x) { sections_.back().Choice(k, x); }

 private:
  SectionReader& top_;
  std::string file_;
  std::map<std::string, int>& lines_;
  // NOTE: a std::list, not a vector: an open reader stays where it is while one nested in it is added.
  std::list<SectionReader> sections_;
};

/// Checks the fields of VisitConfigFields against their ranges.
class ValidateVisitor {
 public:
  explicit ValidateVisitor(const Config& c) : config_(c) {}
  void Section(const char* name) { section_ += (section_.empty() ? "" : ".") + std::string(name); }
  void EndSection() {
    const std::size_t dot = section_.rfind('.');
    section_.resize(dot == std::string::npos ? 0 : dot);
  }
  void Number(const char* k, double& x, Range r, const char* unit) {
    if (!r.Contains(x)) Fail(k, Num(x) + " is out of range " + RangeText(r.lo, r.hi, unit));
  }
  void Integer(const char* k, int& x, int lo, int hi) {
    if (x < lo || x > hi) Fail(k, std::to_string(x) + " is out of range " + RangeText(lo, hi));
  }
  void Unsigned64(const char*, std::uint64_t&) {}
  void Bool(const char*, bool&) {}
  void Path(const char*, std::string&) {}  // read, and so checked, by ParseConfig (ApplyBaseGenome)
  template <typename E>
  void Choice(const char* k, E& x) {
    if (!IsNamed(x)) Fail(k, "value " + std::to_string(static_cast<long long>(x)) + " is not one of: " + NameList(x));
  }

 private:
  [[noreturn]] void Fail(const char* k, const std::string& what) const {
    ThrowConfigError(config_, section_ + "." + k, what);
  }
  const Config& config_;
  std::string section_;
};

/// Writes the fields of VisitConfigFields as YAML. A section named in `omit` is left out whole
/// (with the sections nested in it).
struct EmitVisitor {
  YAML::Emitter& y;
  std::string omit;
  std::vector<std::string> omit_keys;  // keys left out wherever they appear (field names are unique)
  int omitting = 0;  // depth inside an omitted section (0: writing)
  void Section(const char* name) {
    if (omitting > 0 || name == omit) {
      ++omitting;
      return;
    }
    y << YAML::Key << name << YAML::Value << YAML::BeginMap;
  }
  void EndSection() {
    if (omitting > 0) {
      --omitting;
      return;
    }
    y << YAML::EndMap;
  }
  template <typename T>
  void Put(const char* k, const T& x) {
    if (omitting == 0 && std::find(omit_keys.begin(), omit_keys.end(), k) == omit_keys.end()) {
      y << YAML::Key << k << YAML::Value << x;
    }
  }
  void Number(const char* k, double& x, Range, const char*) { Put(k, x); }
  void Integer(const char* k, int& x, int, int) { Put(k, x); }
  void Unsigned64(const char* k, std::uint64_t& x) { Put(k, x); }
  void Bool(const char* k, bool& x) { Put(k, x); }
  // NOTE: not written: the genes section holds what the file fixed (Config::base_genome).
  void Path(const char*, std::string&) {}
  template <typename E>
  void Choice(const char* k, E& x) { Put(k, std::string(ToString(x))); }
};

/// Reads the genes section. A gene either evolves within [min, max] or is fixed at a value:
/// - `fixed: V` fixes it (and `evolve: true` beside it is refused: it cannot be both);
/// - a gene that does not evolve takes no range unless it is given with its fixed value (the form
///   ToYaml writes, where the range must hold the value): a range alone would be ignored, so it
///   is refused;
/// - fixed without a range, a gene's range is the default one widened to hold the value.
void ReadGenes(const YAML::Node& node, const std::string& file, Config& c) {
  SectionReader genes(node, file, "genes", &c.lines);
  std::array<bool, kGeneCount> range_given{};
  if (node && !node.IsNull()) {
    for (auto it = node.begin(); it != node.end(); ++it) {
      const std::string name = it->first.Scalar();
      const auto gene = FindGene(name);
      if (!gene) genes.Fail(it->first, "genes." + name, "unknown gene; allowed: " + std::string(AllGeneNames()));
      GeneBounds& b = c.genes[Index(*gene)];
      const std::string unit(Info(*gene).unit);
      const std::string key = "genes." + name;
      SectionReader g(genes.Take(name.c_str()), file, key, &c.lines);
      std::optional<bool> evolve;
      std::optional<double> min, max, fixed;
      auto read = [&](const char* k, std::optional<double>& out) {
        double x = 0.0;
        if (!g.Take(k)) return;
        g.Number(k, x, GeneLimits(*gene), unit);
        out = x;
      };
      read("min", min);
      read("max", max);
      read("fixed", fixed);
      if (g.Take("evolve")) {
        bool e = false;
        g.Bool("evolve", e);
        evolve = e;
      }
      g.Finish("min, max, evolve, fixed");
      if (fixed && evolve.value_or(false)) {
        g.Fail(g.Take("fixed"), key + ".fixed",
               "a gene with evolve: true has no fixed value; give evolve: true with min and max, or fixed alone");
      }
      const bool evolving = fixed ? false : evolve.value_or(b.evolve);
      if (!evolving && !fixed && (min || max)) {
        const char* k = min ? "min" : "max";
        g.Fail(g.Take(k), key + "." + k,
               name + " does not evolve here (fixed at " + Num(b.fixed) + (unit.empty() ? "" : " " + unit) +
                   "), so a range would be ignored; add evolve: true to search it, or give fixed: VALUE");
      }
      b.evolve = evolving;
      if (min) b.min = *min;
      if (max) b.max = *max;
      if (fixed) b.fixed = *fixed;
      range_given[Index(*gene)] = min || max;
    }
  }
  genes.Finish();
  // A fixed value outside the default range widens it, so the gene stays inside its bounds (this
  // is also how the slope gene holds a world.slope_deg outside the slope gene's default range).
  for (std::size_t i = 0; i < kGeneCount; ++i) {
    GeneBounds& b = c.genes[i];
    if (b.evolve || range_given[i] || !std::isfinite(b.fixed)) continue;
    b.min = std::min(b.min, b.fixed);
    b.max = std::max(b.max, b.fixed);
  }
}

void ValidateGenes(const Config& c) {
  for (std::size_t i = 0; i < kGeneCount; ++i) {
    const GeneInfo& info = kGenes[i];
    const GeneBounds& b = c.genes[i];
    const std::string key = "genes." + std::string(info.name);
    const std::string unit(info.unit);
    const Range limits = GeneLimits(static_cast<Gene>(i));
    auto within_limits = [&](const char* field, double x) {
      if (!limits.Contains(x)) {
        ThrowConfigError(c, key + "." + field, Num(x) + " is out of range " + RangeText(limits.lo, limits.hi, unit));
      }
    };
    if (!b.evolve) within_limits("fixed", b.fixed);
    within_limits("min", b.min);
    within_limits("max", b.max);
    if (!(b.min <= b.max)) ThrowConfigError(c, key, "min " + Num(b.min) + " is above max " + Num(b.max));
    if (!b.evolve && !(b.min <= b.fixed && b.fixed <= b.max)) {
      ThrowConfigError(c, key + ".fixed", Num(b.fixed) + " is outside the gene's range " + RangeText(b.min, b.max, unit) +
                                              "; a fixed gene's range must hold its value");
    }
  }
}

/// evolution.base_genome: reads the genome file named relative to the config's folder and fixes
/// every gene BaseGenomeFixes names at the file's value, its range widened to hold it (as a fixed
/// value in the genes section would be). The genes section may set only the launch genes and the
/// slope beside it: a body gene given there too would be a second, contradicting statement.
void ApplyBaseGenome(Config& c) {
  const std::string key = "evolution.base_genome";
  const std::filesystem::path given(c.base_genome);
  const std::filesystem::path folder = std::filesystem::path(c.source).parent_path();
  c.base_genome = (given.is_absolute() ? given : folder / given).lexically_normal().string();
  for (std::size_t i = 0; i < kGeneCount; ++i) {
    const std::string gene_key = "genes." + std::string(kGenes[i].name);
    if (BaseGenomeFixes(static_cast<Gene>(i)) && c.lines.count(gene_key)) {
      ThrowConfigError(c, gene_key,
                       "is fixed by evolution.base_genome (" + c.base_genome +
                           "); beside it the genes section may set only r_ini, p_ini, theta_ini, v_ini, omega_ini, slope");
    }
  }
  // The file's values are checked against the genes' physical limits only: the body need not lie
  // in the config's search ranges, since those genes no longer evolve.
  Config limits = Config::Defaults();
  for (std::size_t i = 0; i < kGeneCount; ++i) {
    limits.genes[i].min = kGenes[i].limit_lo;
    limits.genes[i].max = kGenes[i].limit_hi;
  }
  Genome body;
  try {
    body = LoadGenome(c.base_genome, limits);
  } catch (const InputError& e) {
    ThrowConfigError(c, key, std::string(e.what()) + " (a genome file, relative to the config's folder)");
  }
  for (std::size_t i = 0; i < kGeneCount; ++i) {
    if (!BaseGenomeFixes(static_cast<Gene>(i))) continue;
    GeneBounds& b = c.genes[i];
    b.evolve = false;
    b.fixed = body.values[i];
    b.min = std::min(kGenes[i].min, b.fixed);
    b.max = std::max(kGenes[i].max, b.fixed);
  }
}

}  // namespace

bool BaseGenomeFixes(Gene gene) {
  switch (gene) {
    case Gene::r_ini: case Gene::p_ini: case Gene::theta_ini: case Gene::v_ini: case Gene::omega_ini:
    case Gene::slope:
      return false;
    default:
      return true;
  }
}

Config Config::Defaults() {
  Config c;
  for (std::size_t i = 0; i < kGeneCount; ++i) {
    c.genes[i] = {kGenes[i].min, kGenes[i].max, kGenes[i].table_one, kGenes[i].fixed};
  }
  c.genes[Index(Gene::slope)].fixed = c.world.slope_deg;
  return c;
}

void ThrowConfigError(const Config& config, const std::string& key, const std::string& what) {
  int line = 0;
  for (std::string k = key; !k.empty() && line == 0;) {
    const auto it = config.lines.find(k);
    if (it != config.lines.end()) line = it->second;
    const std::size_t dot = k.rfind('.');
    k = dot == std::string::npos ? std::string() : k.substr(0, dot);
  }
  ThrowInputError(config.source, line, key, what);
}

void Validate(const Config& config) {
  Config copy = config;  // the visitor takes fields by reference; validating never changes them
  ValidateVisitor check(config);
  VisitConfigFields(copy, check);
  ValidateGenes(config);
  // NOTE: launch refinement compares a refined genome's fitness with the body's: under noise both
  // would be one draw of a random number, and the comparison would keep the luckier draw. Refused
  // rather than given a meaning no one asked for.
  if (config.evaluation.noise.samples > 0 && config.evolution.refine_launch) {
    ThrowConfigError(config, "evaluation.noise.samples",
                     std::to_string(config.evaluation.noise.samples) +
                         " noisy samples cannot be combined with evolution.refine_launch: true; "
                         "set samples to 0 or refine_launch to false");
  }
  if (config.fitness.staged_froude_power != FitnessDef{}.staged_froude_power && !(config.fitness.staged_froude_min > 0.0)) {
    ThrowConfigError(config, "fitness.staged_froude_power",
                     Num(config.fitness.staged_froude_power) +
                         ", but fitness.staged_froude_min is 0 (no Froude share to shape); "
                         "set staged_froude_min in (0, 10] or staged_froude_power to 1");
  }
  // Keys that shape the staged fitness only: beside another fitness they would be silently inert.
  const auto refuse_unless_staged = [&config](bool set, const char* key, const std::string& value, const char* why,
                                              const char* off) {
    if (!set || config.fitness.function == FitnessFunction::kStaged) return;
    ThrowConfigError(config, std::string("fitness.") + key,
                     value + ", but fitness.function is " + std::string(ToString(config.fitness.function)) + " (" +
                         why + "); set function to staged or " + key + " to " + off);
  };
  refuse_unless_staged(config.fitness.staged_froude_max > 0.0, "staged_froude_max", Num(config.fitness.staged_froude_max),
                       "the ceiling shapes the staged fitness only", "0");
  refuse_unless_staged(config.fitness.staged_half_step, "staged_half_step", "true",
                       "the key halves the step for the staged reward only", "false");
  if (config.body.foot_width > 0.0 && !config.world.feet) {
    ThrowConfigError(config, "body.foot_width",
                     Num(config.body.foot_width) + ", but world.feet is false (no feet to widen); "
                                                   "set feet to true or foot_width to 0");
  }
  // NOTE: a noisy life at half the step would need the same noise on another step grid (pushes
  // land at the first step past their time); refused rather than given a meaning no one asked for.
  if (config.fitness.staged_half_step && config.evaluation.noise.samples > 0) {
    ThrowConfigError(config, "fitness.staged_half_step",
                     "true cannot be combined with evaluation.noise.samples: " +
                         std::to_string(config.evaluation.noise.samples) +
                         "; set samples to 0 or staged_half_step to false");
  }
}

Config ParseConfig(const std::string& yaml_text, const std::string& source) {
  std::vector<YAML::Node> documents;
  try {
    documents = YAML::LoadAll(yaml_text);
  } catch (const YAML::ParserException& e) {
    ThrowInputError(source, e.mark.line + 1, "", "malformed YAML: " + e.msg);
  }
  if (documents.size() > 1) {
    ThrowInputError(source, SectionReader::LineOf(documents[1]), "",
                    "a second YAML document (after ---); a config is one document");
  }
  Config c = Config::Defaults();
  c.source = source;
  const YAML::Node root = documents.empty() ? YAML::Node() : documents[0];
  if (root && !root.IsNull()) {
    if (!root.IsMap()) {
      ThrowInputError(source, SectionReader::LineOf(root), "",
                      "a config must be a mapping of sections (world, simulation, body, fitness, evolution, evaluation, genes)");
    }
    // The sections' lines too, so that a check of a whole section ("genes": nothing to search)
    // names the line of its key.
    SectionReader top(root, source, "", &c.lines);
    ParseVisitor reader(top, source, c.lines);
    VisitConfigFields(c, reader);
    // The slope gene's fixed value follows the world unless genes.slope says otherwise.
    c.genes[Index(Gene::slope)].fixed = c.world.slope_deg;
    ReadGenes(top.Take("genes"), source, c);
    top.Finish("world, simulation, body, fitness, evolution, evaluation, genes");
    if (!c.base_genome.empty()) ApplyBaseGenome(c);
  }
  Validate(c);
  return c;
}

Config LoadConfig(const std::string& path) { return ParseConfig(ReadInputFile(path, "config"), path); }

std::string ToYaml(const Config& c) {
  Validate(c);
  YAML::Emitter y;
  y.SetDoublePrecision(17);
  y << YAML::BeginMap;
  // A default evaluation section is not written: the config.yaml of a run without noise stays as
  // it was before the section existed.
  // NOTE: so are keys newer than the runs of earlier sessions, at their defaults
  // (evolution.portfolio_cmaes_bodies, evolution.refine_top, fitness.target_gait,
  // fitness.staged_froude_min, _power, _max and staged_half_step, evolution.restart_stall_timer, certify_half_step and
  // certify_quarter_step, body.foot_width): a resume would otherwise refuse those runs as written in an older layout.
  EmitVisitor writer{y, c.evaluation == EvaluationDef{} ? "evaluation" : "", {}};
  const EvolutionDef defaults;
  if (c.evolution.portfolio_cmaes_bodies == defaults.portfolio_cmaes_bodies) writer.omit_keys.push_back("portfolio_cmaes_bodies");
  if (c.evolution.refine_top == defaults.refine_top) writer.omit_keys.push_back("refine_top");
  if (c.fitness.target_gait == FitnessDef{}.target_gait) writer.omit_keys.push_back("target_gait");
  if (c.fitness.staged_froude_min == FitnessDef{}.staged_froude_min) writer.omit_keys.push_back("staged_froude_min");
  if (c.fitness.staged_froude_power == FitnessDef{}.staged_froude_power) writer.omit_keys.push_back("staged_froude_power");
  if (c.fitness.staged_froude_max == FitnessDef{}.staged_froude_max) writer.omit_keys.push_back("staged_froude_max");
  if (!c.fitness.staged_half_step) writer.omit_keys.push_back("staged_half_step");
  if (!c.evolution.certify_half_step) writer.omit_keys.push_back("certify_half_step");
  if (!c.evolution.certify_quarter_step) writer.omit_keys.push_back("certify_quarter_step");
  if (c.evolution.restart_stall_timer == defaults.restart_stall_timer) writer.omit_keys.push_back("restart_stall_timer");
  if (c.body.foot_width == BodyDef{}.foot_width) writer.omit_keys.push_back("foot_width");
  Config copy = c;  // the visitor takes fields by reference; writing never changes them
  VisitConfigFields(copy, writer);
  y << YAML::Key << "genes" << YAML::Value << YAML::BeginMap;
  for (std::size_t i = 0; i < kGeneCount; ++i) {
    const GeneBounds& g = c.genes[i];
    y << YAML::Key << std::string(kGenes[i].name) << YAML::Value << YAML::Flow << YAML::BeginMap;
    y << YAML::Key << "min" << YAML::Value << g.min;
    y << YAML::Key << "max" << YAML::Value << g.max;
    if (g.evolve) {
      y << YAML::Key << "evolve" << YAML::Value << true;
    } else {
      y << YAML::Key << "fixed" << YAML::Value << g.fixed;
    }
    y << YAML::EndMap;
  }
  y << YAML::EndMap;
  y << YAML::EndMap;
  return std::string(y.c_str()) + "\n";
}

}  // namespace pdw
