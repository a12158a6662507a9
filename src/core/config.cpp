#include "core/config.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <optional>
#include <set>
#include <sstream>

#include "core/input_error.hpp"

namespace pdw {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// Physical limits a config may widen a gene's range to (a mass must stay positive, and so on).
struct GeneLimit {
  double lo, hi;
};
GeneLimit PhysicalLimit(Gene g) {
  switch (g) {
    case Gene::r_ini: case Gene::p_ini: return {-45.0, 45.0};
    case Gene::theta_ini: return {-90.0, 90.0};
    case Gene::m_h: case Gene::m_l1: case Gene::m_l2: case Gene::m_foot: return {1e-3, 1000.0};
    case Gene::r_l1: case Gene::r_l2: case Gene::r_foot: return {1e-3, 2.0};
    case Gene::l_l1: case Gene::l_l2: return {1e-3, 5.0};
    case Gene::hip_len: case Gene::WH_torso: return {1e-3, 5.0};
    case Gene::k_leg: return {1.0, 1e7};
    case Gene::c_leg: return {0.0, 1e5};
    case Gene::kappa_hip: return {0.0, 1e3};
    case Gene::C_hip: return {0.0, 1e2};
    case Gene::h_foot: case Gene::foot_x: return {-2.0, 2.0};
    case Gene::v_ini: return {-10.0, 10.0};
    case Gene::omega_ini: return {-2000.0, 2000.0};
    case Gene::slope: return {0.0, 45.0};
    case Gene::kCount: break;
  }
  return {-kInf, kInf};
}

/// Reads one YAML mapping, field by field, remembering which keys were used so that an unknown or
/// misspelt key is an error rather than a silent default.
class SectionReader {
 public:
  SectionReader(const YAML::Node& node, std::string file, std::string prefix)
      : node_(node), file_(std::move(file)), prefix_(std::move(prefix)) {
    if (node_ && !node_.IsNull() && !node_.IsMap()) Fail(node_, prefix_, "must be a mapping of key: value");
  }

  void Number(const char* key, double& out, double lo, double hi, const char* unit = "",
              bool lo_open = false) {
    const YAML::Node v = Take(key);
    if (!v) return;
    double x = 0.0;
    try {
      if (!v.IsScalar()) throw YAML::Exception(v.Mark(), "");
      x = v.as<double>();
    } catch (const YAML::Exception&) {
      Fail(v, Key(key), "'" + Scalar(v) + "' is not a number; allowed " + RangeText(lo, hi, unit));
    }
    if (!std::isfinite(x) || x < lo || x > hi || (lo_open && x == lo)) {
      std::ostringstream s;
      s.precision(10);
      s << x << " is out of range " << (lo_open ? "(" : "[") << lo << ", " << hi << "]";
      if (*unit) s << " " << unit;
      Fail(v, Key(key), s.str());
    }
    out = x;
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

  void Choice(const char* key, std::string& out, const std::vector<std::string>& allowed) {
    const YAML::Node v = Take(key);
    if (!v) return;
    const std::string s = v.IsScalar() ? v.Scalar() : std::string();
    for (const auto& a : allowed) {
      if (a == s) {
        out = s;
        return;
      }
    }
    std::string list;
    for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
    Fail(v, Key(key), "'" + Scalar(v) + "' is not one of: " + list);
  }

  YAML::Node Take(const char* key) {
    if (!node_ || !node_.IsMap()) return YAML::Node(YAML::NodeType::Undefined);
    seen_.insert(key);
    YAML::Node v = node_[key];
    if (v && v.IsNull()) Fail(v, Key(key), "has no value");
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
    ThrowInputError(file_, at.Mark().is_null() ? 0 : at.Mark().line + 1, key, what);
  }

  std::string Key(const std::string& k) const { return prefix_.empty() ? k : prefix_ + "." + k; }

 private:
  static std::string Scalar(const YAML::Node& v) {
    if (v.IsScalar()) return v.Scalar();
    return v.IsSequence() ? "a list" : "a mapping";
  }
  YAML::Node node_;
  std::string file_;
  std::string prefix_;
  std::set<std::string> seen_;
};

void ReadGenes(const YAML::Node& node, const std::string& file, Config& c) {
  SectionReader genes(node, file, "genes");
  if (!node || node.IsNull()) return;
  for (auto it = node.begin(); it != node.end(); ++it) {
    const std::string name = it->first.Scalar();
    const auto gene = FindGene(name);
    if (!gene) genes.Fail(it->first, "genes." + name, "unknown gene; allowed: " + std::string(AllGeneNames()));
    GeneBounds& b = c.genes[Index(*gene)];
    const GeneLimit lim = PhysicalLimit(*gene);
    const std::string unit(Info(*gene).unit);
    SectionReader g(genes.Take(name.c_str()), file, "genes." + name);
    g.Number("min", b.min, lim.lo, lim.hi, unit.c_str());
    g.Number("max", b.max, lim.lo, lim.hi, unit.c_str());
    g.Bool("evolve", b.evolve);
    if (g.Take("fixed")) {
      g.Number("fixed", b.fixed, lim.lo, lim.hi, unit.c_str());
      b.evolve = false;
      // A fixed value outside the default range widens it, so the gene stays inside its bounds.
      b.min = std::min(b.min, b.fixed);
      b.max = std::max(b.max, b.fixed);
    }
    g.Finish("min, max, evolve, fixed");
    if (!(b.min <= b.max)) {
      g.Fail(it->second, "genes." + name, "min " + std::to_string(b.min) + " is above max " + std::to_string(b.max));
    }
  }
}

/// Every scalar field of a config, once: the parser and the writer both walk this list, so a field
/// cannot be read without being written to a run's config.yaml, or the other way round.
template <typename Visitor>
void VisitScalarFields(Config& c, Visitor& v) {
  v.Section("world");
  v.Number("slope_deg", c.world.slope_deg, 0.0, 45.0, "degree");
  v.Number("gravity", c.world.gravity, 0.0, 30.0, "m s^-2", true);
  v.Number("friction", c.world.friction, 0.0, 10.0, "", true);
  v.Number("contact_stiffness", c.world.contact_stiffness, 1e3, 1e8, "N m^-1");
  v.Number("contact_damping", c.world.contact_damping, 0.0, 1e6, "N s m^-1");
  v.Number("time_step", c.world.time_step, 1e-5, 0.01, "s");
  v.Bool("feet", c.world.feet);
  v.EndSection();

  v.Section("simulation");
  v.Number("max_time", c.simulation.max_time, 0.0, 3600.0, "s", true);
  v.Number("record_fps", c.simulation.record_fps, 0.0, 1000.0, "", true);
  v.Number("touch_min_time", c.simulation.touch_min_time, 0.0, 1.0, "s");
  v.Number("touch_force_fraction", c.simulation.touch_force_fraction, 0.0, 1.0);
  v.Number("lift_clearance", c.simulation.lift_clearance, 0.0, 0.1, "m");
  v.Number("pass_margin", c.simulation.pass_margin, 0.0, 0.5, "m");
  v.Number("speed_limit", c.simulation.speed_limit, 0.0, 1e4, "m s^-1", true);
  v.Number("stall_speed", c.simulation.stall_speed, 0.0, 10.0, "m s^-1");
  v.Number("stall_time", c.simulation.stall_time, 0.0, 3600.0, "s");
  v.Number("limit_cycle_tolerance", c.simulation.limit_cycle_tolerance, 0.0, 10.0);
  v.EndSection();

  v.Section("body");
  v.Number("arm_length_fraction", c.body.arm_length_fraction, 0.0, 1.0);
  v.Number("arm_mass_fraction", c.body.arm_mass_fraction, 0.0, 2.0);
  v.Number("arm_radius_fraction", c.body.arm_radius_fraction, 0.0, 2.0, "", true);
  v.Number("leg_compression_max", c.body.leg_compression_max, 0.0, 0.5, "m");
  v.Number("leg_extension_max", c.body.leg_extension_max, 0.0, 0.1, "m");
  v.Number("hip_rest_deg", c.body.hip_rest_deg, -90.0, 90.0, "degree");
  v.EndSection();

  v.Section("fitness");
  v.Choice("function", c.fitness.function, {"walking", "running", "cycle"});
  v.Number("epsilon", c.fitness.epsilon, 0.0, 1e3);
  v.Number("froude_target", c.fitness.froude_target, 0.0, 100.0);
  v.Number("roll_floor", c.fitness.roll_floor, 0.0, 1.0, "rad", true);
  v.Number("hip_floor", c.fitness.hip_floor, 0.0, 1.0, "m", true);
  v.Number("froude_floor", c.fitness.froude_floor, 0.0, 1.0, "", true);
  v.Number("cycle_scale", c.fitness.cycle_scale, 0.0, 10.0, "", true);
  v.EndSection();

  v.Section("evolution");
  v.Integer("population", c.evolution.population, 4, 100000);
  v.Integer("generations", c.evolution.generations, 1, 1000000);
  v.Number("crossover_rate", c.evolution.crossover_rate, 0.0, 1.0);
  v.Number("mutation_rate", c.evolution.mutation_rate, 0.0, 1.0);
  v.Number("mutation_amount", c.evolution.mutation_amount, 0.0, 1.0);
  v.Choice("mutation_scale", c.evolution.mutation_scale, {"value", "range", "mixed"});
  v.Number("target_fitness", c.evolution.target_fitness, 0.0, 1e300);
  v.Integer("target_steps", c.evolution.target_steps, 0, 1000000);
  v.Number("wall_time_limit", c.evolution.wall_time_limit, 0.0, 1e9, "s");
  v.Unsigned64("seed", c.evolution.seed);
  v.EndSection();
}

/// Reads the fields of VisitScalarFields from the YAML sections.
class ParseVisitor {
 public:
  ParseVisitor(SectionReader& top, std::string file) : top_(top), file_(std::move(file)) {}
  void Section(const char* name) { section_.emplace(top_.Take(name), file_, name); }
  void EndSection() {
    section_->Finish();
    section_.reset();
  }
  void Number(const char* k, double& x, double lo, double hi, const char* unit = "", bool lo_open = false) {
    section_->Number(k, x, lo, hi, unit, lo_open);
  }
  void Integer(const char* k, int& x, int lo, int hi) { section_->Integer(k, x, lo, hi); }
  void Unsigned64(const char* k, std::uint64_t& x) { section_->Unsigned64(k, x); }
  void Bool(const char* k, bool& x) { section_->Bool(k, x); }
  void Choice(const char* k, std::string& x, const std::vector<std::string>& allowed) { section_->Choice(k, x, allowed); }
  [[noreturn]] void Fail(const YAML::Node& at, const std::string& key, const std::string& what) const {
    top_.Fail(at, key, what);
  }

 private:
  SectionReader& top_;
  std::string file_;
  std::optional<SectionReader> section_;
};

/// Writes the fields of VisitScalarFields as YAML.
struct EmitVisitor {
  YAML::Emitter& y;
  void Section(const char* name) { y << YAML::Key << name << YAML::Value << YAML::BeginMap; }
  void EndSection() { y << YAML::EndMap; }
  template <typename T>
  void Put(const char* k, const T& x) { y << YAML::Key << k << YAML::Value << x; }
  void Number(const char* k, double& x, double, double, const char* = "", bool = false) { Put(k, x); }
  void Integer(const char* k, int& x, int, int) { Put(k, x); }
  void Unsigned64(const char* k, std::uint64_t& x) { Put(k, x); }
  void Bool(const char* k, bool& x) { Put(k, x); }
  void Choice(const char* k, std::string& x, const std::vector<std::string>&) { Put(k, x); }
};

}  // namespace

Config Config::Defaults() {
  Config c;
  for (std::size_t i = 0; i < kGeneCount; ++i) {
    c.genes[i] = {kGenes[i].min, kGenes[i].max, kGenes[i].table_one, 0.5 * (kGenes[i].min + kGenes[i].max)};
  }
  c.genes[Index(Gene::v_ini)].fixed = 0.0;
  c.genes[Index(Gene::omega_ini)].fixed = 0.0;
  c.genes[Index(Gene::slope)].fixed = c.world.slope_deg;
  return c;
}

Config ParseConfig(const std::string& yaml_text, const std::string& source) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::ParserException& e) {
    ThrowInputError(source, e.mark.line + 1, "", "malformed YAML: " + e.msg);
  }
  Config c = Config::Defaults();
  c.source = source;
  if (!root || root.IsNull()) return c;
  SectionReader top(root, source, "");
  if (!root.IsMap()) top.Fail(root, "", "a config must be a mapping of sections (world, simulation, body, fitness, evolution, genes)");

  ParseVisitor reader(top, source);
  VisitScalarFields(c, reader);
  if (c.evolution.population % 4 != 0) {
    reader.Fail(root["evolution"]["population"], "evolution.population",
                std::to_string(c.evolution.population) +
                    " is not a multiple of 4 (P/2 parents are paired to make P/2 offspring)");
  }

  // The slope gene's fixed value follows the world unless genes.slope says otherwise.
  c.genes[Index(Gene::slope)].fixed = c.world.slope_deg;
  ReadGenes(top.Take("genes"), source, c);
  top.Finish("world, simulation, body, fitness, evolution, genes");
  return c;
}

Config LoadConfig(const std::string& path) {
  std::ifstream in(path);
  if (!in) ThrowInputError(path, 0, "", "cannot open the config file");
  std::stringstream text;
  text << in.rdbuf();
  return ParseConfig(text.str(), path);
}

std::string ToYaml(const Config& c) {
  YAML::Emitter y;
  y.SetDoublePrecision(17);
  y << YAML::BeginMap;
  EmitVisitor writer{y};
  Config copy = c;  // the visitor takes fields by reference; writing never changes them
  VisitScalarFields(copy, writer);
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
