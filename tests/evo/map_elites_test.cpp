// MAP-Elites (evo/map_elites.hpp) as a library, on constructed evaluations and a toy problem: no ODE.

#include "evo/map_elites.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <set>
#include <string>

#include <nlohmann/json.hpp>

#include "core/input_error.hpp"
#include "evo/archive_csv.hpp"
#include "evo/run_format.hpp"
#include "sim/gait.hpp"

namespace pdw {
namespace {

using nlohmann::json;

// ---- cells ----

TEST(ArchiveAxis, ACellHoldsItsLowerEdgeAndTheLastAlsoTheUpperOne) {
  const ArchiveAxis a{ArchiveDescriptor::kFroude, 0.0, 1.0, 4};
  EXPECT_EQ(a.CellOf(0.0), 0);
  EXPECT_EQ(a.CellOf(std::nextafter(0.25, 0.0)), 0);
  EXPECT_EQ(a.CellOf(0.25), 1);
  EXPECT_EQ(a.CellOf(0.5), 2);
  EXPECT_EQ(a.CellOf(std::nextafter(0.75, 0.0)), 2);
  EXPECT_EQ(a.CellOf(0.75), 3);
  EXPECT_EQ(a.CellOf(1.0), 3);
  // An offset range: edges at -1, -0.5, 0, ..., 3 (exact in binary).
  const ArchiveAxis b{ArchiveDescriptor::kFroude, -1.0, 3.0, 8};
  EXPECT_EQ(b.CellOf(-1.0), 0);
  EXPECT_EQ(b.CellOf(-0.5), 1);
  EXPECT_EQ(b.CellOf(-1e-12), 1);  // (a denormal below 0 rounds onto the edge: 1 - 5e-324 is 1)
  EXPECT_EQ(b.CellOf(0.0), 2);
  EXPECT_EQ(b.CellOf(2.75), 7);
}

TEST(ArchiveAxis, ValuesOutsideTheRangeAreClampedIntoTheEdgeCellsAndNonFiniteOnesRejected) {
  const ArchiveAxis a{ArchiveDescriptor::kFroude, 0.0, 1.0, 4};
  EXPECT_EQ(a.CellOf(-0.1), 0);
  EXPECT_EQ(a.CellOf(-1e300), 0);
  EXPECT_EQ(a.CellOf(1.5), 3);
  EXPECT_EQ(a.CellOf(1e300), 3);  // far beyond an int's range: clamped as a double
  EXPECT_EQ(a.CellOf(std::nan("")), std::nullopt);
  EXPECT_EQ(a.CellOf(HUGE_VAL), std::nullopt);
  EXPECT_EQ(a.CellOf(-HUGE_VAL), std::nullopt);
}

TEST(ArchiveDescriptors, EveryNameIsAGaitDescriptorOrFroudeAndEveryGaitDescriptorIsOffered) {
  std::set<std::string> offered;
  for (std::string_view name : EnumNames(ArchiveDescriptor{})) {
    offered.insert(std::string(name));
    if (name != "froude") {
      EXPECT_NE(FindGaitDescriptor(name), nullptr) << name;
    }
  }
  for (const GaitDescriptor& g : GaitDescriptors()) EXPECT_TRUE(offered.count(std::string(g.name))) << g.name;
  EXPECT_EQ(offered.size(), GaitDescriptors().size() + 1);
}

TEST(ArchiveDescriptors, ValuesComeFromTheEvaluationsGaitOrItsFroudeNumber) {
  Evaluation e;
  e.froude = 0.7;
  e.gait.duty_factor = {0.56, 0.2};
  e.gait.flight_fraction = 0.3;
  EXPECT_EQ(DescriptorValue(ArchiveDescriptor::kFroude, e), 0.7);
  EXPECT_EQ(DescriptorValue(ArchiveDescriptor::kDutyFactorLeft, e), 0.56);
  EXPECT_EQ(DescriptorValue(ArchiveDescriptor::kDutyFactorRight, e), 0.2);
  EXPECT_EQ(DescriptorValue(ArchiveDescriptor::kFlightFraction, e), 0.3);
  EXPECT_EQ(DescriptorUnit(ArchiveDescriptor::kStepLength), "m");
}

/// A config whose archive is duty_factor_left x flight_fraction, both [0, 1] in 10 cells.
Config ToyConfig() {
  Config c = Config::Defaults();
  MapElitesDef& m = c.evolution.map_elites;
  m.descriptor_x = ArchiveDescriptor::kDutyFactorLeft;
  m.descriptor_y = ArchiveDescriptor::kFlightFraction;
  m.x_bins = 10;
  m.y_bins = 10;
  m.initial_batches = 2;
  c.evolution.seed = 11;
  return c;
}

/// An evaluated individual whose descriptors are (x, y) and whose eq. 1 fitness is `f`.
Individual Body(std::int64_t id, double x, double y, double f) {
  Individual ind;
  ind.id = id;
  ind.evaluated = true;
  ind.genome = Genome{};
  for (std::size_t g = 0; g < kGeneCount; ++g) ind.genome.values[g] = Config::Defaults().genes[g].min;
  ind.result.gait.duty_factor[0] = x;
  ind.result.gait.flight_fraction = y;
  ind.result.fitness = f;
  return ind;
}

TEST(MapElites, AnEmptyCellTakesABodyAndAFilledOneKeepsTheFitterOrOnATieTheIncumbent) {
  MapElites archive(ToyConfig());
  archive.Tell({Body(0, 0.05, 0.05, 1.0)});
  ASSERT_EQ(archive.elites().size(), 1u);
  EXPECT_EQ(archive.elites().begin()->first, archive.FlatIndex({0, 0}));
  archive.Tell({Body(1, 0.01, 0.09, 1.0)});  // the same cell, as fit: the incumbent stays
  EXPECT_EQ(archive.elites().at(0).id, 0);
  archive.Tell({Body(2, 0.02, 0.02, 0.5)});  // less fit: refused
  EXPECT_EQ(archive.elites().at(0).id, 0);
  archive.Tell({Body(3, 0.09, 0.0, 1.5)});  // fitter: replaces
  EXPECT_EQ(archive.elites().at(0).id, 3);
  archive.Tell({Body(4, 0.95, 0.15, 0.1)});  // another cell: (9, 1)
  EXPECT_EQ(archive.elites().size(), 2u);
  EXPECT_EQ(archive.elites().at(archive.FlatIndex({9, 1})).id, 4);
  EXPECT_EQ(archive.CellAt(archive.FlatIndex({9, 1})), (std::vector<int>{9, 1}));
  EXPECT_EQ(archive.FlatIndex({9, 1}), 91u);  // row-major, the first axis slowest
}

TEST(MapElites, NumericalFailuresAndNonFiniteDescriptorsFindNoCell) {
  MapElites archive(ToyConfig());
  Individual exploded = Body(0, 0.5, 0.5, 1.0);
  exploded.result.death = DeathReason::kExploded;
  Individual nan_descriptor = Body(1, std::nan(""), 0.5, 1.0);
  Individual inf_fitness = Body(2, 0.5, 0.5, HUGE_VAL);
  archive.Tell({exploded, nan_descriptor, inf_fitness});
  EXPECT_TRUE(archive.elites().empty());
  // A fall is data, not a failure: it has a cell.
  Individual fell = Body(3, 0.5, 0.5, 0.2);
  fell.result.death = DeathReason::kTorsoContact;
  archive.Tell({fell});
  EXPECT_EQ(archive.elites().size(), 1u);
}

TEST(MapElites, ABatchIsInsertedInIdOrderWhateverOrderItCameBackIn) {
  MapElites forward(ToyConfig()), backward(ToyConfig());
  const Population batch = {Body(5, 0.5, 0.5, 2.0), Body(6, 0.51, 0.52, 2.0), Body(7, 0.55, 0.55, 1.0)};
  forward.Tell(batch);
  backward.Tell({batch[2], batch[1], batch[0]});
  EXPECT_EQ(forward.elites().at(55).id, 5);
  EXPECT_EQ(backward.elites().at(55).id, 5);
}

TEST(MapElites, QdScoreSumsFitnessCountingNegativeAsZeroAndCoverageCountsCells) {
  MapElites archive(ToyConfig());
  archive.Tell({Body(0, 0.05, 0.05, 2.0), Body(1, 0.95, 0.95, -3.0), Body(2, 0.45, 0.05, 0.25)});
  EXPECT_EQ(archive.QdScore(), 2.25);
  EXPECT_EQ(archive.Coverage(), 3.0 / 100.0);
  archive.Tell({Body(3, 0.95, 0.95, -1.0)});  // the negative cell improves: the score does not fall
  EXPECT_EQ(archive.QdScore(), 2.25);
  const ArchiveFigures f = FiguresOf(archive);
  EXPECT_EQ(f.filled_cells, 3);
  EXPECT_EQ(f.qd_score, 2.25);
}

TEST(MapElites, RefusesAGridThatCannotBeBuilt) {
  Config c = ToyConfig();
  c.source = "me.yaml";
  c.evolution.map_elites.x_max = c.evolution.map_elites.x_min;
  try {
    MapElites archive(c);
    FAIL() << "an empty axis was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("me.yaml"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("evolution.map_elites.x_max: must be above x_min"), std::string::npos) << e.what();
  }
  c = ToyConfig();
  c.evolution.map_elites.descriptor_y = c.evolution.map_elites.descriptor_x;
  EXPECT_THROW(MapElites{c}, InputError);
  c = ToyConfig();
  c.evolution.map_elites.x_bins = 1000;
  c.evolution.map_elites.y_bins = 1001;  // out of its own range: core's Validate
  EXPECT_THROW(MapElites{c}, InputError);
  c.evolution.map_elites.y_bins = 1000;  // 1e6 cells: the limit, allowed
  EXPECT_NO_THROW(MapElites{c});
}

/// The message of the InputError that reading `yaml` as a config (and building its archive) throws.
std::string ConfigError(const std::string& yaml) {
  try {
    MapElites archive(ParseConfig(yaml, "me.yaml"));
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(MapElitesConfig, IsANestedSectionOfEvolutionReadWrittenAndRefusedByItsWholeKey) {
  const Config c = ParseConfig(
      "evolution:\n  population: 8\n  map_elites:\n    descriptor_x: froude\n    descriptor_y: flight_fraction\n"
      "    y_bins: 5\n    sigma_line: 0.5\n",
      "me.yaml");
  EXPECT_EQ(c.evolution.population, 8);
  EXPECT_EQ(c.evolution.map_elites.descriptor_x, ArchiveDescriptor::kFroude);
  EXPECT_EQ(c.evolution.map_elites.descriptor_y, ArchiveDescriptor::kFlightFraction);
  EXPECT_EQ(c.evolution.map_elites.y_bins, 5);
  EXPECT_EQ(c.evolution.map_elites.sigma_line, 0.5);
  EXPECT_EQ(c.evolution.map_elites.x_bins, 20);  // the default
  const std::string yaml = ToYaml(c);
  EXPECT_NE(yaml.find("  map_elites:\n    descriptor_x: froude\n"), std::string::npos) << yaml;
  EXPECT_EQ(ParseConfig(yaml, "resolved.yaml"), c);

  EXPECT_EQ(ConfigError("evolution:\n  map_elites:\n    bins: 5\n").substr(0, 55),
            "me.yaml:3: evolution.map_elites.bins: unknown key; allo");
  EXPECT_NE(ConfigError("evolution:\n  map_elites:\n    descriptor_x: speed\n")
                .find("me.yaml:3: evolution.map_elites.descriptor_x: 'speed' is not one of: froude, duty_factor_left,"),
            std::string::npos);
  EXPECT_EQ(ConfigError("evolution:\n  map_elites:\n    sigma_iso: 2\n"),
            "me.yaml:3: evolution.map_elites.sigma_iso: 2 is out of range [0, 1]");
  EXPECT_EQ(ConfigError("evolution:\n  map_elites:\n    x_min: 1\n    x_max: 0.5\n"),
            "me.yaml:4: evolution.map_elites.x_max: must be above x_min (1)");
  EXPECT_EQ(ConfigError("evolution:\n  map_elites:\n    descriptor_y: duty_factor_left\n"),
            "me.yaml:3: evolution.map_elites.descriptor_y: is descriptor_x (duty_factor_left) too; the two axes must differ");
}

// ---- variation ----

TEST(NormalDeviate, HasTheStandardNormalsMomentsAndTails) {
  RandomStream rng(3, 0, Purpose::kVariation, 0);
  const int n = 200000;
  double sum = 0, sq = 0;
  int beyond2 = 0;
  for (int i = 0; i < n; ++i) {
    const double z = NormalDeviate(rng);
    sum += z;
    sq += z * z;
    beyond2 += std::abs(z) > 2.0;
  }
  // Standard errors: 1/sqrt(n) = 0.0022 for the mean, sqrt(2/n) = 0.0032 for the variance.
  EXPECT_NEAR(sum / n, 0.0, 0.01);
  EXPECT_NEAR(sq / n, 1.0, 0.015);
  EXPECT_NEAR(static_cast<double>(beyond2) / n, 0.0455, 0.003);  // P(|z| > 2) = 0.0455
}

/// `u` of each evolving gene's range, as a genome of `c`.
Genome AtFraction(const Config& c, double u) {
  Genome g;
  for (std::size_t i = 0; i < kGeneCount; ++i) {
    const GeneBounds& b = c.genes[i];
    g.values[i] = b.evolve ? b.min + u * (b.max - b.min) : b.fixed;
  }
  return g;
}

TEST(IsoLine, ChildrenCentreOnTheFirstParentAlongTheLineWithTheSpreadsAsSet) {
  const Config c = ToyConfig();
  const double s_iso = 0.01, s_line = 0.2;
  const Genome a = AtFraction(c, 0.4), b = AtFraction(c, 0.6);
  std::vector<std::size_t> evolving;
  for (std::size_t i = 0; i < kGeneCount; ++i) {
    if (c.genes[i].evolve) evolving.push_back(i);
  }
  const double n_genes = static_cast<double>(evolving.size());
  // In normalised space the line is v = b - a = 0.2 in every evolving gene, |v|^2 = 0.04 n.
  const double v = 0.2, v2 = v * v * n_genes;
  const int n = 20000;
  double t_sum = 0, t_sq = 0, perp_sq = 0, perp_mean = 0;
  for (int k = 0; k < n; ++k) {
    RandomStream rng(c.evolution.seed, 5, Purpose::kVariation, k);
    const Genome child = IsoLineChild(a, b, c, s_iso, s_line, rng);
    std::vector<double> d;
    double dot = 0;
    for (std::size_t i : evolving) {
      const GeneBounds& r = c.genes[i];
      d.push_back((child.values[i] - a.values[i]) / (r.max - r.min));
      dot += d.back() * v;
    }
    const double t = dot / v2;  // the position along the line, in units of b - a
    t_sum += t;
    t_sq += t * t;
    for (double x : d) {
      perp_sq += (x - t * v) * (x - t * v);
      perp_mean += x - t * v;
    }
    for (std::size_t i = 0; i < kGeneCount; ++i) {
      if (!c.genes[i].evolve) {
        EXPECT_EQ(child.values[i], c.genes[i].fixed);
      }
    }
  }
  // Along the line: t = s_line z + s_iso (n . v) / |v|^2, mean 0 (the child centres on a, which is
  // on the line), variance s_line^2 + s_iso^2 / |v|^2.
  const double t_sd = std::sqrt(s_line * s_line + s_iso * s_iso / v2);
  EXPECT_NEAR(t_sum / n, 0.0, 4 * t_sd / std::sqrt(n));
  EXPECT_NEAR(std::sqrt(t_sq / n), t_sd, 0.03 * t_sd);
  // Across it: s_iso in each of the n - 1 other directions, centred on the line.
  EXPECT_NEAR(std::sqrt(perp_sq / (n * (n_genes - 1))), s_iso, 0.03 * s_iso);
  EXPECT_NEAR(perp_mean / (n * n_genes), 0.0, 4 * s_iso / std::sqrt(n * n_genes));
}

TEST(IsoLine, ChildrenStayWithinTheGeneRanges) {
  Config c = ToyConfig();
  c.genes[Index(Gene::v_ini)].evolve = true;
  const Genome a = AtFraction(c, 0.0), b = AtFraction(c, 1.0);
  int at_edge = 0;
  for (int k = 0; k < 2000; ++k) {
    RandomStream rng(1, 1, Purpose::kVariation, k);
    const Genome child = IsoLineChild(a, b, c, 0.5, 2.0, rng);
    for (std::size_t i = 0; i < kGeneCount; ++i) {
      const GeneBounds& r = c.genes[i];
      ASSERT_GE(child.values[i], r.min) << kGenes[i].name;
      ASSERT_LE(child.values[i], r.max) << kGenes[i].name;
      at_edge += r.evolve && (child.values[i] == r.min || child.values[i] == r.max);
    }
  }
  EXPECT_GT(at_edge, 1000);  // spreads this wide are clipped, not folded back or redrawn
}

// ---- the toy problem: a cheap function, no ODE ----

double U(const Config& c, const Genome& g, Gene gene) {
  const GeneBounds& b = c.genes[Index(gene)];
  return (g[gene] - b.min) / (b.max - b.min);
}

/// Evaluates a body of the toy problem: descriptors (u_r_ini + u_p_ini) / 2 and u_theta_ini^2, and
/// eq. 1 on a distance that peaks where every other gene sits at 0.3 of its range.
void ToyEvaluate(Individual& ind, const Config& c) {
  Evaluation& e = ind.result;
  e = Evaluation{};
  e.gait.duty_factor[0] = 0.5 * (U(c, ind.genome, Gene::r_ini) + U(c, ind.genome, Gene::p_ini));
  e.gait.flight_fraction = std::pow(U(c, ind.genome, Gene::theta_ini), 2);
  double sq = 0;
  for (std::size_t i = Index(Gene::m_h); i < kTableOneGeneCount; ++i) {
    const double u = U(c, ind.genome, static_cast<Gene>(i));
    sq += (u - 0.3) * (u - 0.3);
  }
  e.distance = std::exp(-10.0 * sq);
  e.lifetime = 10.0;
  e.avg_hip = 1.0;
  e.avg_roll = 1.0;
  e.fitness = Fitness(e, c.fitness);
  ind.evaluated = true;
}

/// `batches` batches of `size` through ask, evaluate, tell; coverage and QD score after each.
MapElites RunToy(const Config& c, int batches, int size, std::vector<ArchiveFigures>* figures = nullptr) {
  MapElites archive(c);
  std::int64_t next_id = 0;
  for (int g = 0; g < batches; ++g) {
    Population pop = archive.Ask(size, g, next_id);
    for (Individual& ind : pop) ToyEvaluate(ind, c);
    archive.Tell(pop);
    if (figures) figures->push_back(FiguresOf(archive));
  }
  return archive;
}

TEST(MapElitesToy, CoverageGrowsAndTheQdScoreNeverFalls) {
  const Config c = ToyConfig();
  std::vector<ArchiveFigures> f;
  RunToy(c, 40, 32, &f);
  for (std::size_t g = 1; g < f.size(); ++g) {
    EXPECT_GE(f[g].coverage, f[g - 1].coverage) << g;
    EXPECT_GE(f[g].qd_score, f[g - 1].qd_score) << g;
  }
  const std::size_t random_end = c.evolution.map_elites.initial_batches - 1;
  EXPECT_GT(f.back().coverage, f[random_end].coverage);
  EXPECT_GT(f.back().qd_score, 2.0 * f[random_end].qd_score);
  // Variation, not chance: random search with the same 1280 bodies fills its cells with worse elites.
  Config random_only = c;
  random_only.evolution.map_elites.initial_batches = 40;
  std::vector<ArchiveFigures> r;
  RunToy(random_only, 40, 32, &r);
  EXPECT_GT(f.back().qd_score, 1.5 * r.back().qd_score);
}

TEST(MapElitesToy, AsksRandomBodiesFirstThenChildrenOfTwoElites) {
  const Config c = ToyConfig();
  const MapElites archive = RunToy(c, 3, 16);
  std::int64_t next_id = 100;
  const Population early = archive.Ask(4, 1, next_id);  // batch 1 < initial_batches
  for (const Individual& ind : early) {
    EXPECT_EQ(ind.origin, Origin::kInitial);
    EXPECT_EQ(ind.parent1, -1);
  }
  EXPECT_EQ(early.front().id, 100);
  EXPECT_EQ(next_id, 104);
  const Population later = archive.Ask(8, 3, next_id);
  std::set<std::int64_t> elite_ids;
  for (const auto& [cell, elite] : archive.elites()) elite_ids.insert(elite.id);
  for (const Individual& ind : later) {
    EXPECT_EQ(ind.origin, Origin::kOffspring);
    EXPECT_TRUE(elite_ids.count(ind.parent1)) << ind.parent1;
    EXPECT_TRUE(elite_ids.count(ind.parent2)) << ind.parent2;
  }
}

void ExpectSameBits(const Population& a, const Population& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].id, b[i].id);
    EXPECT_EQ(a[i].parent1, b[i].parent1);
    EXPECT_EQ(a[i].parent2, b[i].parent2);
    EXPECT_EQ(std::memcmp(a[i].genome.values.data(), b[i].genome.values.data(), sizeof(double) * kGeneCount), 0) << i;
  }
}

TEST(MapElitesToy, AskIsAPureFunctionOfTheArchiveTheBatchNumberAndTheSeed) {
  const Config c = ToyConfig();
  const MapElites one = RunToy(c, 6, 16), two = RunToy(c, 6, 16);
  std::int64_t id1 = 500, id2 = 500, id3 = 500;
  const Population a = one.Ask(12, 6, id1);
  ExpectSameBits(a, two.Ask(12, 6, id2));
  // Each body has its own stream: the first 5 of a batch of 12 are a batch of 5.
  const Population first5 = one.Ask(5, 6, id3);
  ExpectSameBits(first5, Population(a.begin(), a.begin() + 5));
  // Another batch number, another seed: other bodies.
  std::int64_t id4 = 500;
  EXPECT_NE(one.Ask(12, 7, id4)[0].genome.values, a[0].genome.values);
  Config other = c;
  other.evolution.seed = 12;
  EXPECT_NE(RunToy(other, 6, 16).elites().begin()->second.genome.values, one.elites().begin()->second.genome.values);
}

// ---- Save and Load ----

TEST(MapElitesState, SaveAndLoadRoundTripBitForBit) {
  const Config c = ToyConfig();
  const MapElites archive = RunToy(c, 8, 32);
  const std::string text = archive.Save().dump();
  const MapElites back = MapElites::Load(json::parse(text), c, "checkpoint.json");
  EXPECT_EQ(back.Save().dump(), text);
  ASSERT_EQ(back.elites().size(), archive.elites().size());
  for (const auto& [cell, elite] : archive.elites()) {
    const Individual& b = back.elites().at(cell);
    EXPECT_EQ(std::memcmp(&b.result.fitness, &elite.result.fitness, sizeof(double)), 0);
    EXPECT_EQ(std::memcmp(b.genome.values.data(), elite.genome.values.data(), sizeof(double) * kGeneCount), 0);
  }
  EXPECT_EQ(back.QdScore(), archive.QdScore());
  // A resumed run asks for the same bodies.
  std::int64_t i1 = 256, i2 = 256;
  ExpectSameBits(archive.Ask(32, 8, i1), back.Ask(32, 8, i2));
}

/// Load of `j` must fail naming the source, `key` and `what`.
void ExpectRefused(const json& j, const Config& c, const std::string& key, const std::string& what) {
  try {
    MapElites::Load(j, c, "run/checkpoint.json");
    FAIL() << "accepted a forged archive (" << key << ")";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("run/checkpoint.json"), std::string::npos) << m;
    EXPECT_NE(m.find(key), std::string::npos) << m;
    EXPECT_NE(m.find(what), std::string::npos) << m;
  }
}

// fitness.staged_half_step: an elite's fitness keeps the smaller reward of its two lives, the second
// not on file, so a resume takes any fitness from eq. 1 up to what its one result scores, and no
// more. Would fail were the resume to ask for the one life's fitness bit for bit (every such run
// refused), or to take any number.
TEST(MapElitesState, UnderTheHalfStepRewardAnEliteScoresFromEquationOneToItsOwnLife) {
  Config c = ToyConfig();
  c.fitness.function = FitnessFunction::kStaged;
  c.fitness.staged_half_step = true;
  MapElites archive(c);
  std::int64_t next_id = 0;
  Population pop = archive.Ask(8, 0, next_id);
  for (Individual& ind : pop) {
    ToyEvaluate(ind, c);
    Evaluation& e = ind.result;  // a walk on a stable cycle, whose life at half the step earned half its reward
    e.gait.gait = GaitClass::kWalk;
    e.gait.class_steps = 12;
    e.limit_cycle.crossings = 13;
    e.limit_cycle.period = 1;
    e.limit_cycle.return_error = {0.01, 0.02, 0.03};
    e.limit_cycle.contraction = 0.8;
    ASSERT_GT(StagedBonus(e, c.fitness), 0.0);
    e.fitness = StagedFitness(e, c.fitness, 0.5 * StagedBonus(e, c.fitness));
  }
  archive.Tell(pop);
  const json good = archive.Save();
  ASSERT_GE(good["elites"].size(), 1u);
  EXPECT_NO_THROW(MapElites::Load(good, c, "run/checkpoint.json"));
  const Evaluation& first = archive.elites().begin()->second.result;
  const std::string e0 = "state.algorithm_state.elites[0].individual.result.fitness";
  json j = good;  // more than its life at the config's step scores
  j["elites"][0]["individual"]["result"]["fitness"] = Fitness(first, c.fitness) * 1.01;
  ExpectRefused(j, c, e0, "is not what its result scores");
  j = good;  // less than eq. 1
  j["elites"][0]["individual"]["result"]["fitness"] = StagedFitness(first, c.fitness, 0.0) * 0.99;
  ExpectRefused(j, c, e0, "is not what its result scores");
}

TEST(MapElitesState, AForgedArchiveIsRefusedNamingTheKey) {
  const Config c = ToyConfig();
  const json good = RunToy(c, 4, 32).Save();
  ASSERT_GE(good["elites"].size(), 3u);
  const std::string e1 = "state.algorithm_state.elites[1]";

  json j = good;  // a fitness its result does not give
  j["elites"][1]["individual"]["result"]["fitness"] = good["elites"][1]["individual"]["result"]["fitness"].get<double>() * 2;
  ExpectRefused(j, c, e1 + ".individual.result.fitness", "is not what its result scores");

  j = good;  // an elite moved to another cell (the next elite's: still in cell order)
  j["elites"][1]["cell"] = good["elites"][2]["cell"];
  ExpectRefused(j, c, e1 + ".cell", "its descriptors place the individual in cell " + good["elites"][1]["cell"].dump());

  j = good;  // a cell listed twice
  j["elites"][2]["cell"] = good["elites"][1]["cell"];
  ExpectRefused(j, c, "state.algorithm_state.elites[2].cell", "cells must be listed once each, in cell order");

  j = good;  // a cell outside the grid
  j["elites"][1]["cell"] = {10, 0};
  ExpectRefused(j, c, e1 + ".cell", "index 0 must be a whole number in [0, 10)");

  j = good;  // the same body in two cells
  j["elites"][2]["individual"]["id"] = good["elites"][1]["individual"]["id"];
  j["elites"][2]["cell"] = good["elites"][2]["cell"];
  ExpectRefused(j, c, "state.algorithm_state.elites[2].individual.id", "the elite of another cell too");

  j = good;  // a gene outside the run's range (IndividualFromJson's check)
  j["elites"][1]["individual"]["genes"][0] = 1e3;
  ExpectRefused(j, c, e1 + ".individual.genes[0]", "r_ini must be a number in the run's range");

  j = good;  // a survivor: the GA's word
  j["elites"][1]["individual"]["origin"] = "survivor";
  ExpectRefused(j, c, e1 + ".individual.origin", "must be initial or offspring");

  Config other = c;  // another run's grid
  other.evolution.map_elites.y_bins = 12;
  ExpectRefused(good, other, "state.algorithm_state.grid", "is not the run's grid");

  ExpectRefused(json::array(), c, "state.algorithm_state", "must be {\"grid\"");
  j = good;
  j["elites"][1]["cell"] = {1.5, 2};
  ExpectRefused(j, c, e1 + ".cell", "must be a whole number");
}

// ---- archive.csv ----

TEST(ArchiveCsv, OneRowPerFilledCellThatReadsBackToTheElitesBits) {
  const Config c = ToyConfig();
  const MapElites archive = RunToy(c, 6, 32);
  const std::string text = ArchiveCsv(archive);
  const std::string path = ::testing::TempDir() + "/map_elites_archive.csv";
  {
    std::FILE* f = std::fopen(path.c_str(), "wb");
    ASSERT_NE(f, nullptr);
    std::fwrite(text.data(), 1, text.size(), f);
    std::fclose(f);
  }
  const auto columns = ArchiveColumns(archive);
  EXPECT_EQ(text.substr(0, text.find('\n')).substr(0, 36), "cell_x,cell_y,x,y,id,origin,parent1,");
  const std::size_t cx = ColumnIndex(columns, "cell_x"), cy = ColumnIndex(columns, "cell_y");
  const std::size_t x = ColumnIndex(columns, "x"), id = ColumnIndex(columns, "id");
  const std::size_t gene = ColumnIndex(columns, "m_h"), fitness = ColumnIndex(columns, "fitness");
  const std::size_t klass = ColumnIndex(columns, "gait_class");
  auto it = archive.elites().begin();
  int rows = 0;
  ReadRunCsv(path, columns, [&](const CsvRecord& r) {
    ASSERT_NE(it, archive.elites().end());
    const Individual& e = it->second;
    EXPECT_EQ(archive.FlatIndex({static_cast<int>(r.values[cx]), static_cast<int>(r.values[cy])}), it->first);
    EXPECT_EQ(r.values[x], e.result.gait.duty_factor[0]);
    EXPECT_EQ(r.values[id], static_cast<double>(e.id));
    EXPECT_EQ(r.values[gene], e.genome[Gene::m_h]);
    EXPECT_EQ(r.values[fitness], e.result.fitness);
    EXPECT_EQ(r.values[klass], static_cast<double>(e.result.gait.gait));
    ++it;
    ++rows;
  });
  EXPECT_EQ(rows, static_cast<int>(archive.elites().size()));
  std::remove(path.c_str());
}

TEST(ArchiveCsv, GenerationColumnsAreFilledCellsCoverageAndQdScore) {
  const auto& cols = ArchiveGenerationColumns();
  EXPECT_EQ(CsvHeader(cols), "filled_cells,coverage,qd_score\n");
  EXPECT_EQ(CsvRow(cols, ArchiveFigures{3, 0.03, 0.1}), "3,0.029999999999999999,0.10000000000000001\n");
}

}  // namespace
}  // namespace pdw
