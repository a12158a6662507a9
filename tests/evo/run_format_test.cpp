// The run files' one description: pinned headers, every field written and read back to the same
// bits, and every kind of damaged field refused with the file, the line and the column.

#include "evo/run_format.hpp"
#include "sim/gait.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/input_error.hpp"

namespace fs = std::filesystem;

namespace pdw {
namespace {

fs::path TempFile(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("pdw_run_format_test_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d / name;
}

void Write(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

bool SameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

/// An individual whose every field differs from every other, with the awkward values a real run
/// can hold: a NaN distance, an infinite Froude number, a negative zero.
Individual Sample(std::int64_t id, DeathReason death) {
  Individual ind;
  ind.id = id;
  ind.origin = id % 3 == 0 ? Origin::kInitial : id % 3 == 1 ? Origin::kSurvivor : Origin::kOffspring;
  ind.parent1 = id - 1;
  ind.parent2 = id == 0 ? -1 : id - 2;
  for (std::size_t g = 0; g < kGeneCount; ++g) ind.genome.values[g] = 0.1 * double(g + 1) + 1e-13 * double(id) + 1.0 / 3.0;
  Evaluation& e = ind.result;
  e.steps = 7 + static_cast<int>(id);
  e.distance = id == 1 ? std::numeric_limits<double>::quiet_NaN() : 1.2345678901234567 + double(id);
  e.lifetime = 3.0000000000000004;
  e.avg_hip = 0.41;
  e.avg_roll = 0.017;
  e.froude = id == 2 ? std::numeric_limits<double>::infinity() : 0.33;
  e.flight_time = -0.0;
  e.energy = {12.5 + double(id), 11.75, 0.003};
  e.fitness = 98.765 + double(id);
  e.death = death;
  e.limit_cycle.crossings = 9;
  e.limit_cycle.period = 2;
  e.limit_cycle.return_error = {0.5, 0.0625 + double(id), 0.25};
  e.gait.gait = static_cast<GaitClass>(static_cast<std::size_t>(id) % kGaitClassCount);
  e.gait.class_steps = 3 + static_cast<int>(id);
  e.gait.strides = 5 + static_cast<int>(id);
  e.gait.duty_factor = {0.625, 0.5625 + 0.0078125 * double(id)};
  e.gait.flight_fraction = 0.03125;
  ind.reused = id % 2 == 1;
  ind.evaluated = true;
  return ind;
}

TEST(RunFormat, IndividualsHeaderIsPinned) {
  // Swapping two names in the column table (avg_hip and avg_roll, say) fails here.
  EXPECT_EQ(CsvHeader(IndividualColumns()),
            "generation,id,origin,parent1,parent2,r_ini,p_ini,theta_ini,m_h,m_l1,m_l2,m_foot,r_l1,r_l2,r_foot,l_l1,"
            "l_l2,hip_len,k_leg,c_leg,kappa_hip,C_hip,WH_torso,h_foot,foot_x,v_ini,omega_ini,slope,steps,distance,"
            "lifetime,avg_hip,avg_roll,froude,flight_time,energy_initial,energy_final,energy_max_rise,fitness,"
            "death_reason,reused,limit_cycle_period,limit_cycle_error,gait_class,class_steps,strides,"
            "duty_factor_left,duty_factor_right,flight_fraction\n");
}

TEST(RunFormat, GenerationsHeaderIsPinned) {
  EXPECT_EQ(CsvHeader(GenerationColumns()),
            "generation,evaluated,reused,fitness_max,fitness_mean,fitness_median,fitness_min,steps_max,steps_mean,"
            "best_id,distinct_genomes,filled_cells,coverage,qd_score,wall_time\n");
}

TEST(RunFormat, EveryIndividualFieldReadsBackToTheSameBits) {
  const std::vector<Individual> inds = {Sample(0, DeathReason::kTimeout), Sample(1, DeathReason::kNonFinite),
                                        Sample(2, DeathReason::kExploded), Sample(3, DeathReason::kArmContact)};
  const auto& cols = IndividualColumns();
  std::string text = CsvHeader(cols);
  for (const Individual& ind : inds) text += CsvRow(cols, IndividualSource{4, ind});
  const fs::path file = TempFile("roundtrip_individuals.csv");
  Write(file, text);
  std::vector<CsvRecord> rows;
  ReadRunCsv(file.string(), cols, [&](const CsvRecord& r) { rows.push_back(r); });
  ASSERT_EQ(rows.size(), inds.size());
  for (std::size_t k = 0; k < inds.size(); ++k) {
    const Individual& ind = inds[k];
    const Evaluation& e = ind.result;
    // What each column must hold, said independently of the table's getters.
    std::map<std::string, double> expect = {
        {"generation", 4}, {"id", double(ind.id)}, {"origin", double(ind.origin)}, {"parent1", double(ind.parent1)},
        {"parent2", double(ind.parent2)}, {"steps", double(e.steps)}, {"distance", e.distance},
        {"lifetime", e.lifetime}, {"avg_hip", e.avg_hip}, {"avg_roll", e.avg_roll}, {"froude", e.froude},
        {"flight_time", e.flight_time}, {"energy_initial", e.energy.initial}, {"energy_final", e.energy.final},
        {"energy_max_rise", e.energy.max_rise}, {"fitness", e.fitness}, {"death_reason", double(e.death)},
        {"reused", ind.reused ? 1.0 : 0.0}, {"limit_cycle_period", 2.0}, {"limit_cycle_error", 0.0625 + double(ind.id)},
        {"gait_class", double(e.gait.gait)}, {"class_steps", double(e.gait.class_steps)},
        {"strides", double(e.gait.strides)}, {"duty_factor_left", e.gait.duty_factor[0]},
        {"duty_factor_right", e.gait.duty_factor[1]}, {"flight_fraction", e.gait.flight_fraction}};
    for (std::size_t g = 0; g < kGeneCount; ++g) expect[std::string(kGenes[g].name)] = ind.genome.values[g];
    ASSERT_EQ(expect.size(), cols.size());
    EXPECT_EQ(rows[k].line, static_cast<int>(k) + 2);
    for (const auto& [name, value] : expect) {
      const double got = rows[k].values[ColumnIndex(cols, name)];
      EXPECT_TRUE(SameBits(got, value) || (std::isnan(got) && std::isnan(value)))
          << name << " of row " << k << ": " << got << " vs " << value;
    }
  }
  // The rows as text: the labels by name, the NaN and the infinity as printf writes them.
  EXPECT_NE(text.find(",non_finite,1,2,"), std::string::npos) << text;
  EXPECT_NE(text.find(",nan,"), std::string::npos);
  EXPECT_NE(text.find(",inf,"), std::string::npos);
}

// The gait columns are the evaluation's own gait: each descriptor from its own field (a getter that
// read the other foot's duty factor, or the class from the death reason, fails here).
TEST(RunFormat, GaitColumnsAreTheEvaluationsGait) {
  Individual ind = Sample(4, DeathReason::kTimeout);
  ind.result.gait.gait = GaitClass::kRun;
  ind.result.gait.class_steps = 17;
  ind.result.gait.strides = 19;
  ind.result.gait.duty_factor = {0.375, 0.4375};
  ind.result.gait.flight_fraction = 0.125;
  const auto& cols = IndividualColumns();
  const IndividualSource src{2, ind};
  EXPECT_EQ(FormatField(cols[ColumnIndex(cols, "gait_class")], cols[ColumnIndex(cols, "gait_class")].get(src)), "run");
  EXPECT_EQ(cols[ColumnIndex(cols, "class_steps")].get(src), 17);
  EXPECT_EQ(cols[ColumnIndex(cols, "strides")].get(src), 19);
  EXPECT_EQ(cols[ColumnIndex(cols, "duty_factor_left")].get(src), FindGaitDescriptor("duty_factor_left")->get(ind.result.gait));
  EXPECT_EQ(cols[ColumnIndex(cols, "duty_factor_right")].get(src), FindGaitDescriptor("duty_factor_right")->get(ind.result.gait));
  EXPECT_NE(cols[ColumnIndex(cols, "duty_factor_left")].get(src), cols[ColumnIndex(cols, "duty_factor_right")].get(src));
  EXPECT_EQ(cols[ColumnIndex(cols, "flight_fraction")].get(src), 0.125);
}

// The archive columns: nan without an archive (the GA, CMA-ES), the archive's figures with one.
TEST(RunFormat, ArchiveColumnsAreNanWithoutAnArchive) {
  Population pop = {Sample(0, DeathReason::kTimeout)};
  const auto& cols = GenerationColumns();
  const GenerationSource none = SummarizeGeneration(pop, {0, {1, 0}, 0.5});
  for (const char* name : {"filled_cells", "coverage", "qd_score"}) {
    EXPECT_TRUE(std::isnan(cols[ColumnIndex(cols, name)].get(none))) << name;
    EXPECT_EQ(FormatField(cols[ColumnIndex(cols, name)], cols[ColumnIndex(cols, name)].get(none)), "nan") << name;
  }
  const GenerationSource with = SummarizeGeneration(pop, {0, {1, 0}, 0.5, ArchiveFigures{3, 0.03, 7.5}});
  EXPECT_EQ(cols[ColumnIndex(cols, "filled_cells")].get(with), 3);
  EXPECT_EQ(cols[ColumnIndex(cols, "coverage")].get(with), 0.03);
  EXPECT_EQ(cols[ColumnIndex(cols, "qd_score")].get(with), 7.5);
  EXPECT_EQ(cols.back().name, "wall_time");
}

TEST(RunFormat, GenerationFiguresAreThoseOfThePopulation) {
  Population pop = {Sample(0, DeathReason::kTimeout), Sample(1, DeathReason::kTimeout), Sample(2, DeathReason::kTimeout),
                    Sample(3, DeathReason::kTimeout)};
  pop[0].result.fitness = 4;
  pop[1].result.fitness = 9;
  pop[2].result.fitness = 1;
  pop[3].result.fitness = 9;  // a tie for the best: the first wins
  pop[3].genome = pop[1].genome;
  const GenerationSource s = SummarizeGeneration(pop, {5, {3, 1}, 0.5});
  EXPECT_EQ(s.fitness_max, 9);
  EXPECT_EQ(s.fitness_min, 1);
  EXPECT_EQ(s.fitness_mean, 23.0 / 4);
  EXPECT_EQ(s.fitness_median, 6.5);  // (4 + 9) / 2
  EXPECT_EQ(s.best_id, 1);
  EXPECT_EQ(s.distinct_genomes, 3);
  EXPECT_EQ(s.steps_max, 10);
  EXPECT_EQ(s.steps_mean, 8.5);
  EXPECT_EQ(CsvRow(GenerationColumns(), s), "5,3,1,9,5.75,6.5,1,10,8.5,1,3,nan,nan,nan,0.5\n");
  EXPECT_EQ(Median({3, 1, 2}), 2);
}

/// The InputError of reading `text` as individuals.csv.
std::string IndividualsError(const std::string& text, std::uintmax_t max_bytes = std::numeric_limits<std::uintmax_t>::max()) {
  const fs::path file = TempFile("bad_individuals.csv");
  Write(file, text);
  try {
    ReadRunCsv(file.string(), IndividualColumns(), [](const CsvRecord&) {}, max_bytes);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

std::string GoodRow() { return CsvRow(IndividualColumns(), IndividualSource{0, Sample(0, DeathReason::kTimeout)}); }

std::string With(std::string row, const std::string& column, const std::string& value) {
  const std::size_t col = ColumnIndex(IndividualColumns(), column);
  std::size_t start = 0;
  for (std::size_t i = 0; i < col; ++i) start = row.find(',', start) + 1;
  const std::size_t end = row.find_first_of(",\n", start);
  return row.replace(start, end - start, value);
}

TEST(RunFormat, RefusesARowWithAnExtraField) {
  std::string row = GoodRow();
  row.insert(row.size() - 1, ",1");
  const std::string e = IndividualsError(CsvHeader(IndividualColumns()) + row);
  EXPECT_NE(e.find("bad_individuals.csv:2: the row has 50 fields, the header 49"), std::string::npos) << e;
}

TEST(RunFormat, RefusesAHeaderWithTwoColumnsSwapped) {
  std::string header = CsvHeader(IndividualColumns());
  header.replace(header.find("avg_hip,avg_roll"), 16, "avg_roll,avg_hip");
  const std::string e = IndividualsError(header + GoodRow());
  EXPECT_NE(e.find("bad_individuals.csv:1: avg_hip: the header is not pdw's: column 32 is 'avg_roll', expected 'avg_hip'"),
            std::string::npos)
      << e;
}

TEST(RunFormat, RefusesANonNumericGene) {
  const std::string e = IndividualsError(CsvHeader(IndividualColumns()) + With(GoodRow(), "m_h", "heavy"));
  EXPECT_NE(e.find("bad_individuals.csv:2: m_h: 'heavy' is not a finite number"), std::string::npos) << e;
}

TEST(RunFormat, RefusesAnOutOfRangeCountAnUnknownLabelAndAQuotedField) {
  const std::string h = CsvHeader(IndividualColumns());
  std::string e = IndividualsError(h + With(GoodRow(), "steps", "-3"));
  EXPECT_NE(e.find(":2: steps: -3 is out of range [0, 2000000000]"), std::string::npos) << e;
  e = IndividualsError(h + With(GoodRow(), "origin", "cloned"));
  EXPECT_NE(e.find(":2: origin: 'cloned' is not one of: initial, survivor, offspring"), std::string::npos) << e;
  e = IndividualsError(h + With(GoodRow(), "death_reason", "\"timeout\""));
  EXPECT_NE(e.find(":2: death_reason: '\"timeout\"' is not one of: timeout"), std::string::npos) << e;
  e = IndividualsError(h + With(GoodRow(), "reused", "2"));
  EXPECT_NE(e.find(":2: reused: 2 is out of range [0, 1]"), std::string::npos) << e;
}

TEST(RunFormat, RefusesALastLineCutShortAndAPrefixEndingInsideARow) {
  const std::string h = CsvHeader(IndividualColumns());
  std::string row = GoodRow();
  std::string e = IndividualsError(h + row.substr(0, row.size() - 1));
  EXPECT_NE(e.find(":2: the last line is cut short"), std::string::npos) << e;
  e = IndividualsError(h + row + row, h.size() + row.size() + 5);
  EXPECT_NE(e.find(":3: the checkpoint's size of this file ends inside this line"), std::string::npos) << e;
  EXPECT_EQ(IndividualsError(h + row + row, h.size() + row.size()), "(no error)");
  e = IndividualsError("");
  EXPECT_NE(e.find("the file is empty"), std::string::npos) << e;
}

// ---- champion.json

std::string ChampionError(const std::string& text) {
  const fs::path file = TempFile("champion.json");
  Write(file, text);
  try {
    ReadChampion(file.string());
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(RunFormat, ChampionReadsBackEveryField) {
  const Individual ind = Sample(1, DeathReason::kStalled);  // NaN distance: written as null
  const fs::path file = TempFile("champion_roundtrip.json");
  Write(file, ChampionText(ind, 3));
  const ChampionRecord c = ReadChampion(file.string());
  EXPECT_EQ(c.genome, ind.genome);
  for (bool has : c.has_gene) EXPECT_TRUE(has);
  EXPECT_EQ(c.id, 1);
  EXPECT_EQ(c.generation, 3);
  const Evaluation& e = c.result;
  EXPECT_EQ(e.steps, ind.result.steps);
  EXPECT_TRUE(std::isnan(e.distance));
  EXPECT_EQ(e.lifetime, ind.result.lifetime);
  EXPECT_EQ(e.avg_hip, ind.result.avg_hip);
  EXPECT_EQ(e.avg_roll, ind.result.avg_roll);
  EXPECT_EQ(e.froude, ind.result.froude);
  EXPECT_EQ(e.flight_time, ind.result.flight_time);
  EXPECT_EQ(e.fitness, ind.result.fitness);
  EXPECT_EQ(e.death, DeathReason::kStalled);
  EXPECT_EQ(e.energy.initial, ind.result.energy.initial);
  EXPECT_EQ(e.energy.final, ind.result.energy.final);
  EXPECT_EQ(e.energy.max_rise, ind.result.energy.max_rise);
  EXPECT_EQ(e.limit_cycle.period, 2);
  EXPECT_EQ(e.limit_cycle.return_error, ind.result.limit_cycle.return_error);
}

nlohmann::json ChampionJson() { return nlohmann::json::parse(ChampionText(Sample(0, DeathReason::kTimeout), 0)); }

TEST(RunFormat, ChampionKeysArePinned) {
  const nlohmann::json j = ChampionJson();
  std::string keys;
  for (const auto& [k, v] : j.items()) keys += k + ",";
  EXPECT_EQ(keys, "description,genes,origin,result,");
  EXPECT_EQ(j.at("origin"), nlohmann::json({{"id", 0}, {"generation", 0}}));
  EXPECT_EQ(j.at("genes").size(), kGeneCount);
}

TEST(RunFormat, ChampionRefusals) {
  nlohmann::json j = ChampionJson();
  j["result"]["steps"] = 1e300;
  std::string e = ChampionError(j.dump(2));
  EXPECT_NE(e.find("champion.json:"), std::string::npos) << e;
  EXPECT_NE(e.find(": result.steps: 1.0000000000000001e+300 is out of range [0, 2000000000]"), std::string::npos) << e;

  j = ChampionJson();
  j["colour"] = "red";
  e = ChampionError(j.dump(2));
  EXPECT_NE(e.find(": colour: unknown key; allowed: description, genes, result, origin"), std::string::npos) << e;

  j = ChampionJson();
  j["result"]["speed"] = 1;
  e = ChampionError(j.dump(2));
  EXPECT_NE(e.find(": result.speed: unknown key; allowed: "), std::string::npos) << e;

  j = ChampionJson();
  j["result"]["steps"] = 2.5;
  e = ChampionError(j.dump(2));
  EXPECT_NE(e.find(": result.steps: 2.5 is not a whole number"), std::string::npos) << e;

  j = ChampionJson();
  j["genes"].erase("m_h");
  e = ChampionError(j.dump(2));
  EXPECT_NE(e.find(": genes.m_h: missing; every Table I gene is required"), std::string::npos) << e;

  j = ChampionJson();
  j["genes"]["m_h"] = "heavy";
  e = ChampionError(j.dump(2));
  EXPECT_NE(e.find(": genes.m_h: is not a number"), std::string::npos) << e;

  j = ChampionJson();
  j["result"]["death_reason"] = "melted";
  e = ChampionError(j.dump(2));
  EXPECT_NE(e.find(": result.death_reason: is not one of: timeout"), std::string::npos) << e;

  j = ChampionJson();
  j["origin"]["generation"] = -1;
  e = ChampionError(j.dump(2));
  EXPECT_NE(e.find(": origin.generation: -1 is out of range"), std::string::npos) << e;

  std::string text = ChampionJson().dump(2);
  const std::size_t at = text.find("\"m_h\"");
  text.insert(at, "\"m_h\": 1.5,\n    ");
  e = ChampionError(text);
  EXPECT_NE(e.find(": m_h: given twice in one object"), std::string::npos) << e;
  EXPECT_NE(e.find("champion.json:" +
                   std::to_string(2 + std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n'))),
            std::string::npos)
      << e;

  e = ChampionError("{\n  \"genes\": {\n    \"m_h\": ,\n");
  EXPECT_NE(e.find("champion.json:3: malformed JSON"), std::string::npos) << e;
}

TEST(RunFormat, ChampionErrorsNameTheLineOfTheKey) {
  nlohmann::json j = ChampionJson();
  j["result"]["fitness"] = "high";
  const std::string text = j.dump(2);
  const std::string e = ChampionError(text);
  const std::size_t at = text.find("\"fitness\"");
  const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
  EXPECT_NE(e.find("champion.json:" + std::to_string(line) + ": result.fitness: is not a number"), std::string::npos) << e;
}

}  // namespace
}  // namespace pdw
