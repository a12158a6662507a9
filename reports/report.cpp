#include "reports/report.hpp"

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <future>
#include <memory>
#include <set>
#include <sstream>
#include <thread>

#include "core/genes.hpp"
#include "core/input_error.hpp"
#include "reports/champion_gait.hpp"
#include "reports/escape.hpp"
#include "reports/figure_data.hpp"
#include "reports/figures.hpp"
#include "reports/process.hpp"
#include "reports/run_data.hpp"
#include "util/atomic_file.hpp"

namespace pdw::reports {
namespace {

namespace fs = std::filesystem;

std::string Html(std::string_view s) { return HtmlText(s); }

std::string Num(double x, const char* fmt = "%.6g") {
  char buf[40];
  std::snprintf(buf, sizeof buf, fmt, x);
  return buf;
}

/// A file-name-safe, unique label for each run folder inside the report.
std::vector<std::string> UniqueLabels(const std::vector<RunData>& runs) {
  std::vector<std::string> labels;
  std::set<std::string> used{"comparison"};
  for (const RunData& r : runs) {
    std::string base;
    for (char c : r.name) base += (std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.') ? c : '_';
    if (base.empty() || base == "." || base == "..") base = "run";
    std::string label = base;
    for (int k = 2; used.count(label); ++k) label = base + "-" + std::to_string(k);
    used.insert(label);
    labels.push_back(label);
  }
  return labels;
}

/// The champion's video and filmstrip on the page: a copy from the run directory if `pdw render`
/// already put them there, else made now by the renderer, else a note why not.
struct Media {
  std::string video, filmstrip;   ///< relative to the report root; empty when not available
  std::string note;               ///< why the video is missing
};

bool RendererAvailable(const ReportOptions& o) {
  return o.render && PdwHasSubcommand(o.pdw_binary, "render");
}

Media ChampionMedia(const RunData& run, const std::string& label, const fs::path& folder, bool renderer,
                    const ReportOptions& o) {
  Media m;
  const std::string log = (folder / "render.log").string();
  fs::remove(log);
  struct Want {
    const char* file;
    std::string* rel;
    std::vector<std::string> extra;
  };
  for (const Want& w : {Want{"champion.mp4", &m.video, {}}, Want{"champion_filmstrip.png", &m.filmstrip, {"--filmstrip"}}}) {
    const fs::path target = folder / w.file;
    const fs::path archived = fs::path(run.dir) / w.file;
    fs::remove(target);
    if (fs::exists(archived)) {
      fs::copy_file(archived, target, fs::copy_options::overwrite_existing);
    } else if (renderer) {
      std::vector<std::string> argv{o.pdw_binary, "render", "--run", fs::absolute(run.dir).string(), "--champion"};
      argv.insert(argv.end(), w.extra.begin(), w.extra.end());
      argv.insert(argv.end(), {"--out", fs::absolute(target).string()});
      const int rc = RunProcess(argv, "", log);
      if (rc != 0) m.note = "the renderer failed (exit " + std::to_string(rc) + ", see " + label + "/render.log)";
    }
    if (fs::exists(target) && fs::file_size(target) > 0) *w.rel = label + "/" + w.file;
  }
  if (m.video.empty() && m.note.empty()) {
    m.note = renderer || !o.render ? "not rendered" : "pdw render is not available in this build";
  }
  return m;
}

void FigureHtml(std::ostringstream& h, const std::string& folder, const Figure& f) {
  const std::string base = folder + "/" + f.stem;
  h << "<figure id=\"" << Html(base) << "\">\n<h3>" << Html(f.title) << "</h3>\n"
    << "<a href=\"" << Html(base) << ".svg\"><img src=\"" << Html(base) << ".png\" alt=\"" << Html(f.title)
    << "\"></a>\n<figcaption>" << Html(f.caption) << "<br><span class=\"files\">SVG: <a href=\"" << Html(base)
    << ".svg\">" << Html(f.stem) << ".svg</a> &middot; data:";
  for (const std::string& d : f.data_files) h << " <a href=\"" << Html(folder + "/" + d) << "\">" << Html(d) << "</a>";
  h << " &middot; script: <a href=\"" << Html(base) << ".gp\">" << Html(f.stem) << ".gp</a></span></figcaption>\n</figure>\n";
}

void ChampionHtml(std::ostringstream& h, const RunData& run, const std::string& label, const Media& m) {
  const Champion& c = run.champion;
  h << "<h3>Champion</h3>\n<p>Body " << c.id << " of generation " << c.generation << ".</p>\n<div class=\"media\">\n";
  if (!m.video.empty()) {
    h << "<video controls loop muted playsinline src=\"" << Html(m.video) << "\"></video>\n";
  } else {
    h << "<p class=\"missing\">video not available: " << Html(m.note) << ".</p>\n";
  }
  if (!m.filmstrip.empty()) {
    h << "<a href=\"" << Html(m.filmstrip) << "\"><img class=\"filmstrip\" src=\"" << Html(m.filmstrip)
      << "\" alt=\"filmstrip of the champion\"></a>\n";
  } else {
    h << "<p class=\"missing\">filmstrip not available.</p>\n";
  }
  h << "</div>\n<div class=\"tables\">\n<table class=\"metrics\"><caption>Metrics</caption>\n"
    << "<tr><th>quantity</th><th>value</th><th>unit</th></tr>\n";
  auto row = [&](const char* name, const std::string& v, const char* unit) {
    h << "<tr><td>" << name << "</td><td class=\"num\">" << Html(v) << "</td><td>" << unit << "</td></tr>\n";
  };
  row("fitness", Num(c.fitness), "");
  row("steps", std::to_string(c.steps), "");
  row("distance", Num(c.distance), "m");
  row("lifetime", Num(c.lifetime), "s");
  row("average hip height", Num(c.avg_hip), "m");
  row("average roll", Num(c.avg_roll), "rad");
  row("Froude number", Num(c.froude), "");
  row("flight time", Num(c.flight_time), "s");
  row("cause of death", c.death_reason, "");
  row("energy at start", Num(c.energy_initial), "J");
  row("energy at death", Num(c.energy_final), "J");
  row("largest energy rise", Num(c.energy_max_rise), "J");
  h << "</table>\n<table class=\"genome\"><caption>Genome (<a href=\"" << Html(label)
    << "/champion_genome.csv\">CSV</a>)</caption>\n"
    << "<tr><th>gene</th><th>value</th><th>unit</th><th>range in this run</th><th>description</th></tr>\n";
  for (std::size_t i = 0; i < kGeneCount; ++i) {
    const GeneInfo& g = kGenes[i];
    const GeneBounds& b = run.config.genes[i];
    const std::string value = c.has_gene[i] ? Num(c.genes[i]) : "&mdash;";
    const std::string range = b.evolve ? "[" + Num(b.min) + ", " + Num(b.max) + "]" : "fixed at " + Num(b.fixed);
    h << "<tr" << (b.evolve ? "" : " class=\"fixed\"") << "><td><code>" << g.name << "</code></td><td class=\"num\">"
      << value << "</td><td>" << Html(g.unit) << "</td><td>" << Html(range) << "</td><td>" << Html(g.description)
      << "</td></tr>\n";
  }
  h << "</table>\n</div>\n";
}

void GaitHtml(std::ostringstream& h, const ChampionGait& g, const std::string& folder,
              const std::vector<Figure>& figures, const ChampionBody& champion) {
  // NOTE: the row "certified" is pdw analyze's judgement (its periods, no class-step screen), which
  // can differ from the run's own certificate in run.log; the caption says so.
  h << "<h3>The champion's gait</h3>\n<table class=\"gait\"><caption>Re-simulated from this run's files and "
       "analysed as pdw analyze --no-robustness --half-step would"
    << (g.quarter_step_analysed ? " (with --quarter-step, as this run's certificate asks)" : "")
    << "; its judgement, not the run's own certificate (run.log)</caption>\n"
       "<tr><th>quantity</th><th>value</th></tr>\n";
  auto row = [&](const char* name, const std::string& v) {
    h << "<tr><td>" << name << "</td><td class=\"num\">" << Html(v) << "</td></tr>\n";
  };
  row("gait class", g.gait_class);
  row("strides in its class", std::to_string(g.class_steps));
  if (g.converged) {
    row("limit cycle", "period " + std::to_string(g.period) + ", residual " + Num(g.residual, "%.2g"));
    row("max |Floquet multiplier|", Num(g.max_abs, "%.4g"));
  } else {
    row("limit cycle", g.has_section ? "not found" : "no touchdown to search from");
  }
  // A certificate is the body's only when it holds at half the time step too (docs/analysis.md),
  // and at a quarter when the run's certificate asked that (evolution.certify_quarter_step).
  const std::string step = Num(g.time_step, "%g") + " s", half = Num(g.time_step / 2, "%g") + " s",
                    quarter = Num(g.time_step / 4, "%g") + " s";
  if (!g.certified) {
    row("certified", "no");
  } else if (g.half_certified && g.quarter_step_analysed) {
    const std::string both = "at " + step + " and " + half + " only";
    if (g.quarter_certified) {
      row("certified", "yes, at all three time steps (" + step + ", " + half + " and " + quarter + ")");
    } else if (g.quarter_orbit_certified) {
      row("certified", both + ": at " + quarter + ", " + g.quarter_verdict +
                           ", but the body's life there does not keep to it");
    } else {
      row("certified", both + ", an orbit of the finer step grid: at " + quarter + ", " + g.quarter_verdict);
    }
  } else if (g.half_certified) {
    row("certified", "yes, at both time steps (" + step + " and " + half + ")");
  } else if (g.half_orbit_certified) {
    row("certified", "at " + step + " only: at " + half + ", " + g.half_verdict +
                         ", but the body's life there does not keep to it");
  } else {
    row("certified", "at " + step + " only, an orbit of the step grid: at " + half + ", " + g.half_verdict);
  }
  h << "<tr><td>verdict</td><td>" << Html(g.verdict) << "</td></tr>\n</table>\n";
  for (const Figure& f : figures) FigureHtml(h, folder, f);
  if (!champion.swept) {
    h << "<p class=\"files\">No bifurcation diagram: no slope sweep in this run directory. "
         "<code>pdw analyze --run RUN_DIR --champion --no-robustness --out RUN_DIR/analysis --sweep "
         "slope=A:B:N</code> leaves one, and the next report draws it.</p>\n";
  } else if (champion.bifurcation_csv.empty()) {
    h << "<p class=\"files\">No bifurcation diagram: the slope sweep in <code>" << kRunAnalysisDir
      << "/bifurcation.csv</code> found no periodic gait at any of its slopes.</p>\n";
  }
}

/// The best body of each gait class in a MAP-Elites archive.
void ArchiveHtml(std::ostringstream& h, const RunData& run) {
  h << "<table class=\"classes\"><caption>Best body of each gait class in the archive ("
    << run.archive.size() << " cells filled)</caption>\n<tr><th>class</th><th>cells</th><th>best fitness</th>"
       "<th>class steps</th><th>steps</th><th>id</th><th>cell</th></tr>\n";
  for (const ClassBest& b : BestOfEachClass(run.archive)) {
    h << "<tr><td>" << Html(ToString(b.gait)) << "</td><td class=\"num\">" << b.cells << "</td><td class=\"num\">"
      << Num(b.best.fitness) << "</td><td class=\"num\">" << b.best.class_steps << "</td><td class=\"num\">"
      << b.best.steps << "</td><td class=\"num\">" << b.best.id << "</td><td class=\"num\">(" << b.best.cell_x
      << ", " << b.best.cell_y << ")</td></tr>\n";
  }
  h << "</table>\n";
}

std::string GenomeCsv(const RunData& run) {
  std::ostringstream csv;
  csv << "gene,value,unit,min,max,evolve\n";
  for (std::size_t i = 0; i < kGeneCount; ++i) {
    const GeneBounds& b = run.config.genes[i];
    csv << kGenes[i].name << ',' << (run.champion.has_gene[i] ? Num(run.champion.genes[i], "%.10g") : "") << ','
        << kGenes[i].unit << ',' << Num(b.min, "%.10g") << ',' << Num(b.max, "%.10g") << ',' << (b.evolve ? 1 : 0) << '\n';
  }
  return csv.str();
}

constexpr const char* kStyle = R"(body{font-family:"DejaVu Sans",Helvetica,Arial,sans-serif;margin:0 auto;max-width:1180px;padding:0 16px 40px;color:#222;line-height:1.4}
h1{margin-top:24px}h2{border-bottom:2px solid #ccc;padding-bottom:4px;margin-top:40px}
nav ul{columns:3}figure{margin:16px 0 28px}figure img{max-width:100%;border:1px solid #ddd}
figcaption{font-size:.92em;color:#444;max-width:900px}.files{font-size:.9em;color:#666}
table{border-collapse:collapse;margin:10px 0;font-size:.9em}caption{font-weight:bold;text-align:left;padding:4px 0}
td,th{border:1px solid #ccc;padding:3px 7px;text-align:left;vertical-align:top}th{background:#f2f2f2}
td.num{text-align:right;font-variant-numeric:tabular-nums;white-space:nowrap}tr.fixed td{color:#888}
.media video{max-width:100%;width:720px;background:#000;display:block;margin-bottom:10px}
.media img.filmstrip{max-width:100%;border:1px solid #ddd}.missing{color:#a33;font-style:italic}
.broken{outline:3px solid #c00}.tables{display:flex;flex-wrap:wrap;gap:24px;align-items:flex-start})";

// Marks every image and video that failed to load, so a reader sees it and a headless browser test
// can find it in the DOM (data-check="ok|missing" on each, and a count on <body>).
constexpr const char* kCheckScript = R"(<script>
(function(){
  function mark(el, ok){ el.dataset.check = ok ? 'ok' : 'missing'; if(!ok) el.classList.add('broken'); }
  document.querySelectorAll('video').forEach(function(v){
    v.addEventListener('loadedmetadata', function(){ mark(v, true); });
    v.addEventListener('error', function(){ mark(v, false); });
    if (v.readyState > 0) mark(v, true);
  });
  window.addEventListener('load', function(){
    document.querySelectorAll('img').forEach(function(i){ mark(i, i.complete && i.naturalWidth > 0); });
    document.body.dataset.images = document.querySelectorAll('img').length;
    document.body.dataset.broken = document.querySelectorAll('img[data-check=missing]').length;
  });
})();
</script>)";

/// The file that marks a folder as pdw's own report (see CheckReportFolder).
constexpr const char* kReportMarker = ".pdw-report";

/// A report replaces files of fixed names (index.html, RUN/steps.png, ...) in its folder, so it may
/// only write into a new or empty folder, or one that an earlier report marked as its own. And no run
/// directory may be the folder of one of its runs (OUT/LABEL): the report would replace the run's
/// champion.mp4 with a copy of itself.
void CheckReportFolder(const fs::path& out, const std::vector<std::string>& run_dirs) {
  std::error_code ec;
  if (!fs::exists(out, ec)) return;
  if (!fs::is_directory(out, ec)) ThrowInputError(out.string(), 0, "--out", "exists and is not a directory");
  if (!fs::is_empty(out, ec) && !fs::exists(out / kReportMarker, ec)) {
    ThrowInputError(out.string(), 0, "--out",
                    "a folder that holds files and is not a report of pdw's; give a new or empty folder");
  }
  for (const std::string& d : run_dirs) {
    for (fs::path p = fs::weakly_canonical(fs::absolute(d), ec); !ec && p != p.parent_path(); p = p.parent_path()) {
      if (fs::equivalent(p, out, ec)) {
        ThrowInputError(out.string(), 0, "--out", "holds the run directory " + d + "; give a folder outside it");
      }
    }
  }
}

}  // namespace

ReportResult BuildReport(const std::vector<std::string>& run_dirs, const std::string& out_dir,
                         const ReportOptions& options) {
  if (run_dirs.empty()) ThrowInputError("", 0, "RUN_DIR", "give at least one run directory");
  if (options.density_bins < 2 || options.density_bins > 1000) {
    ThrowInputError("", 0, "--bins", std::to_string(options.density_bins) + " is out of range " + RangeText(2, 1000));
  }
  // Read every run before writing anything: a corrupt file stops the report with nothing half-made.
  std::vector<RunData> runs;
  for (const std::string& d : run_dirs) runs.push_back(LoadRun(d));
  std::vector<ChampionBody> champions;
  if (options.gait) {
    for (const RunData& r : runs) champions.push_back(LoadChampionBody(r));
  }
  std::vector<std::vector<GenerationStats>> stats;
  for (const RunData& r : runs) stats.push_back(ComputeGenerationStats(r));
  const std::vector<std::string> labels = UniqueLabels(runs);

  const fs::path out(out_dir);
  CheckReportFolder(out, run_dirs);
  fs::create_directories(out);
  // Marks the folder as a report, so that the next report may write into it again.
  WriteFileAtomically((out / kReportMarker).string(), "This folder is a report written by pdw report.\n");
  const bool renderer = RendererAvailable(options);
  ReportResult result;

  // The champions' analyses (about a second each) run on worker threads while this one writes the
  // run figures and waits for gnuplot; each run's section waits for its own. Results do not depend
  // on the threads: every analysis is a pure function of its body.
  std::vector<std::promise<ChampionGait>> promised(champions.size());
  std::vector<std::future<ChampionGait>> gaits;
  for (auto& p : promised) gaits.push_back(p.get_future());
  std::vector<std::jthread> workers;
  {
    const std::size_t cores = std::max(1u, std::thread::hardware_concurrency());
    const std::size_t n = std::min<std::size_t>(champions.size(), cores);
    // The cores a champion's analysis has for its Jacobians: all of them for one champion.
    const int threads = static_cast<int>(std::max<std::size_t>(1, cores / std::max<std::size_t>(1, n)));
    auto next = std::make_shared<std::atomic<std::size_t>>(0);
    for (std::size_t w = 0; w < n; ++w) {
      workers.emplace_back([&champions, &promised, next, threads] {
        for (std::size_t i; (i = next->fetch_add(1)) < champions.size();) {
          try {
            promised[i].set_value(AnalyzeChampion(champions[i], threads));
          } catch (...) {
            promised[i].set_exception(std::current_exception());
          }
        }
      });
    }
  }

  std::ostringstream body;
  std::ostringstream nav;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const RunData& run = runs[i];
    const std::string& label = labels[i];
    const fs::path folder = out / label;
    fs::create_directories(folder);
    result.run_folders.push_back(folder.string());

    const FitnessDensity density = ComputeFitnessDensity(run, stats[i], options.density_bins);
    std::vector<Figure> figures = {
        WriteFitnessDensityFigure(folder.string(), run, density), WriteStepsFigure(folder.string(), run, stats[i]),
        WriteFitnessFigure(folder.string(), run, stats[i]), WriteDeathsFigure(folder.string(), run, stats[i])};
    if (!run.archive.empty()) figures.push_back(WriteArchiveFigure(folder.string(), run));
    RunGnuplot(folder.string(), figures);
    result.figures += static_cast<int>(figures.size());
    WriteFileAtomically((folder / "champion_genome.csv").string(), GenomeCsv(run));
    const Media media = ChampionMedia(run, label, folder, renderer, options);
    if (!media.video.empty()) ++result.videos;

    const RunSummary s = Summarize(run, stats[i]);
    const Config& c = run.config;
    nav << "<li><a href=\"#run-" << Html(label) << "\">" << Html(run.name) << "</a></li>\n";
    body << "<section id=\"run-" << Html(label) << "\">\n<h2>Run " << Html(run.name) << "</h2>\n"
         << "<table class=\"summary\"><tr><th>algorithm</th><th>bodies a generation</th><th>generations</th><th>bodies tested</th>"
         << "<th>incline</th><th>feet</th><th>fitness</th><th>seed</th><th>best steps</th><th>best fitness</th>"
         << "<th>wall time</th></tr>\n<tr><td>" << Html(s.algorithm) << "</td><td class=\"num\">"
         << Html(ToText(s.per_generation)) << "</td><td class=\"num\">"
         << s.generations << "</td><td class=\"num\">" << s.bodies_tested << "</td><td class=\"num\">"
         << Num(s.slope_deg) << "&deg;" << (c.genes[Index(Gene::slope)].evolve ? " (evolved)" : "") << "</td><td>"
         << (c.world.feet ? "on" : "off") << "</td><td>" << Html(ToString(c.fitness.function)) << "</td><td class=\"num\">"
         << c.evolution.seed << "</td><td class=\"num\">" << s.best_steps << "</td><td class=\"num\">"
         << Num(s.best_fitness) << "</td><td class=\"num\">" << Num(s.wall_time, "%.1f") << " s</td></tr></table>\n"
         << "<p class=\"files\">From <code>" << Html(run.dir) << "</code>; its config as run: <a href=\""
         << Html(label) << "/config.yaml\">config.yaml</a>.</p>\n";
    fs::copy_file(fs::path(run.dir) / "config.yaml", folder / "config.yaml", fs::copy_options::overwrite_existing);
    for (const Figure& f : figures) FigureHtml(body, label, f);
    if (!run.archive.empty()) ArchiveHtml(body, run);
    ChampionHtml(body, run, label, media);
    if (options.gait) {
      const fs::path gait_folder = folder / "gait";
      fs::create_directories(gait_folder);
      const ChampionGait gait = gaits[i].get();
      const std::vector<Figure> gait_figures = WriteChampionGaitFigures(gait_folder.string(), champions[i], gait);
      RunGnuplot(gait_folder.string(), gait_figures);
      result.figures += static_cast<int>(gait_figures.size());
      GaitHtml(body, gait, label + "/gait", gait_figures, champions[i]);
    }
    body << "</section>\n";
  }

  if (runs.size() > 1) {
    const fs::path folder = out / "comparison";
    fs::create_directories(folder);
    std::vector<ComparedRun> compared;
    for (std::size_t i = 0; i < runs.size(); ++i) compared.push_back({labels[i], &stats[i], Summarize(runs[i], stats[i])});
    std::vector<Figure> figures = WriteBodiesTestedFigures(folder.string(), compared);
    figures.push_back(WriteSearchComparisonFigure(folder.string(), compared));
    std::set<double> slopes;
    std::set<bool> feet;
    for (const ComparedRun& r : compared) {
      slopes.insert(r.summary.slope_deg);
      feet.insert(r.summary.feet);
    }
    // A sweep or a feet comparison only means something when the runs differ in it.
    if (slopes.size() > 1) figures.push_back(WriteSlopeSweepFigure(folder.string(), compared));
    if (feet.size() > 1) figures.push_back(WriteFeetFigure(folder.string(), compared));
    RunGnuplot(folder.string(), figures);
    result.figures += static_cast<int>(figures.size());
    nav << "<li><a href=\"#comparison\">Comparison</a></li>\n";
    body << "<section id=\"comparison\">\n<h2>Comparison</h2>\n<table class=\"summary\"><tr><th>run</th>"
         << "<th>algorithm</th><th>bodies a generation x generations</th><th>bodies tested</th><th>incline</th><th>feet</th>"
         << "<th>best steps</th><th>best fitness</th><th>final mean steps</th></tr>\n";
    for (const ComparedRun& r : compared) {
      const RunSummary& s = r.summary;
      body << "<tr><td><a href=\"#run-" << Html(r.label) << "\">" << Html(s.name) << "</a></td><td>"
           << Html(s.algorithm) << "</td><td class=\"num\">" << Html(ToText(s.per_generation)) << " x "
           << s.generations << "</td><td class=\"num\">" << s.bodies_tested
           << "</td><td class=\"num\">" << Num(s.slope_deg) << "&deg;</td><td>" << (s.feet ? "on" : "off")
           << "</td><td class=\"num\">" << s.best_steps << "</td><td class=\"num\">" << Num(s.best_fitness)
           << "</td><td class=\"num\">" << Num(s.final_mean_steps, "%.3g") << "</td></tr>\n";
    }
    body << "</table>\n";
    for (const Figure& f : figures) FigureHtml(body, "comparison", f);
    body << "</section>\n";
  }

  std::ostringstream page;
  page << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
       << "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
       << "<title>pdw report: " << Html(runs.size() == 1 ? runs[0].name : std::to_string(runs.size()) + " runs")
       << "</title>\n<style>\n" << kStyle << "\n</style>\n</head>\n<body>\n"
       << "<h1>Passive dynamic walkers: evolution report</h1>\n"
       << "<p>Figures after Figs. 7, 8 and 9 of the paper, regenerated from the run files. Each figure links "
          "its SVG, its data (CSV) and the gnuplot script that drew it; see docs/reports.md to restyle one.</p>\n"
       << "<nav><ul>\n" << nav.str() << "</ul></nav>\n" << body.str() << kCheckScript << "\n</body>\n</html>\n";
  result.index_html = (out / "index.html").string();
  WriteFileAtomically(result.index_html, page.str());
  return result;
}

}  // namespace pdw::reports
