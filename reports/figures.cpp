#include "reports/figures.hpp"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

#include "evo/map_elites.hpp"
#include "reports/escape.hpp"
#include "reports/gnuplot_script.hpp"
#include "reports/process.hpp"
#include "util/atomic_file.hpp"

namespace pdw::reports {
namespace {

namespace fs = std::filesystem;

std::string RunLabel(const RunData& run) {
  // The bodies a generation as run: a CMA-ES run's generations hold lambda, not the config's P.
  return run.name + " (" + std::string(ToString(run.config.evolution.algorithm)) + ", " +
         ToText(BodiesPerGeneration(run)) + " a generation, " + Num(run.SlopeDeg()) +
         " deg, feet " + (run.config.world.feet ? "on" : "off") + ", " + std::string(ToString(run.config.fitness.function)) + ")";
}

/// Colours of the causes of death, in kDeathReasons order (numerical failures in greys).
constexpr std::array<const char*, kDeathReasons.size()> kDeathColours = {
    "#2ca02c", "#d62728", "#ff7f0e", "#9467bd", "#8c564b", "#1f77b4", "#7f7f7f", "#bbbbbb"};

}  // namespace

Figure WriteFitnessDensityFigure(const std::string& dir, const RunData& run, const FitnessDensity& d) {
  Figure f{"fitness_density", "Fitness density per generation (Fig. 7)",
           "Each column is one generation; the colour of a cell is the fraction of that generation's bodies "
           "whose fitness falls in the cell, in percent of the run's best fitness (" + Num(d.run_max) +
               "). The black line is the generation's average fitness. Dots above the line are newly found "
               "good bodies; those below are crossover and mutation probing remote parts of the fitness landscape.",
           {"fitness_density.csv", "fitness_density_mean.csv"}};
  const double width = 100.0 / d.bins;
  std::ostringstream csv;
  csv << "generation,fitness_percent_low,fitness_percent_high,fitness_percent_mid,count,fraction\n";
  for (std::size_t g = 0; g < d.generations.size(); ++g) {
    int population = 0;
    for (int c : d.counts[g]) population += c;
    for (int b = 0; b < d.bins; ++b) {
      const int c = d.counts[g][static_cast<std::size_t>(b)];
      csv << d.generations[g] << ',' << Num(b * width) << ',' << Num((b + 1) * width) << ','
          << Num((b + 0.5) * width) << ',' << c << ',' << Num(population ? double(c) / population : 0.0) << '\n';
    }
  }
  Write(dir, f.data_files[0], csv.str());
  std::ostringstream mean;
  mean << "generation,fitness_mean_percent\n";
  for (std::size_t g = 0; g < d.generations.size(); ++g) mean << d.generations[g] << ',' << Num(d.mean_percent[g]) << '\n';
  Write(dir, f.data_files[1], mean.str());

  std::ostringstream gp;
  gp << Prologue(f.stem, "Fig. 7: density of fitness values per generation, " + RunLabel(run))
     << "set title " << Quoted("Fitness density, " + RunLabel(run)) << "\n"
     << "set xlabel 'generation'\nset ylabel 'fitness (percent of the run maximum)'\n"
     << "set cblabel 'fraction of the generation'\n"
     << "set xrange [" << d.generations.front() - 0.5 << ":" << d.generations.back() + 0.5 << "]\n"
     << "set yrange [0:100]\n"
     << "set cbrange [0:*]\n"
     << "# Empty cells stay white; the first bodies in a cell already show.\n"
     << "set palette defined (0 'white', 0.001 '#fff5d6', 0.05 '#fdae61', 0.3 '#d7191c', 1 '#4d0012')\n"
     << "set style fill solid 1.0 noborder\n";
  // NOTE: `with image` needs a regular grid at least two cells wide; a one-generation run is drawn
  // with boxes instead (same picture, one column).
  if (d.generations.size() >= 2) {
    gp << "plot 'fitness_density.csv' using 1:4:6 with image notitle, \\\n";
  } else {
    gp << "set xrange [" << d.generations[0] - 1 << ":" << d.generations[0] + 1 << "]\n"
       << "plot 'fitness_density.csv' using 1:4:(0.5):(0.5):2:3:6 with boxxyerror fc palette notitle, \\\n";
  }
  gp << "     'fitness_density_mean.csv' using 1:2 with lines lw 2 lc rgb 'black' title 'average fitness'\n"
     << Epilogue(f.stem);
  Write(dir, f.stem + ".gp", gp.str());
  return f;
}

Figure WriteStepsFigure(const std::string& dir, const RunData& run, const std::vector<GenerationStats>& stats) {
  Figure f{"steps", "Maximum and average steps per generation (Figs. 8 and 9)",
           "The most steps any body of a generation took, and the generation's average. The paper shows "
           "population 256 over 150 generations (Fig. 8) and 32 over 1200 (Fig. 9); flat stretches are "
           "local maxima the GA struggles to leave.",
           {"steps.csv"}};
  std::ostringstream csv;
  csv << "generation,steps_max,steps_mean\n";
  for (const GenerationStats& s : stats) csv << s.generation << ',' << s.steps_max << ',' << Num(s.steps_mean) << '\n';
  Write(dir, f.data_files[0], csv.str());
  std::ostringstream gp;
  gp << Prologue(f.stem, "Figs. 8 and 9: maximum and average steps per generation, " + RunLabel(run))
     << "set title " << Quoted("Steps, " + RunLabel(run)) << "\n"
     << "set xlabel 'generation'\nset ylabel 'steps'\nset yrange [0:*]\nset autoscale xfix\n"
     << "set offsets 0, 0, graph 0.05, 0\n"
     << "plot 'steps.csv' using 1:2 with steps lw 2 lc rgb '#1f77b4' title 'maximum', \\\n"
     << "     'steps.csv' using 1:3 with lines lw 2 lc rgb '#ff7f0e' title 'average'\n"
     << Epilogue(f.stem);
  Write(dir, f.stem + ".gp", gp.str());
  return f;
}

Figure WriteFitnessFigure(const std::string& dir, const RunData& run, const std::vector<GenerationStats>& stats) {
  Figure f{"fitness", "Maximum and mean fitness per generation",
           "The best and the mean fitness of each generation (" + std::string(ToString(run.config.fitness.function)) +
               " fitness), with the median and the minimum for the spread.",
           {"fitness.csv"}};
  std::ostringstream csv;
  csv << "generation,fitness_max,fitness_mean,fitness_median,fitness_min\n";
  for (const GenerationStats& s : stats) {
    csv << s.generation << ',' << Num(s.fitness_max) << ',' << Num(s.fitness_mean) << ',' << Num(s.fitness_median)
        << ',' << Num(s.fitness_min) << '\n';
  }
  Write(dir, f.data_files[0], csv.str());
  std::ostringstream gp;
  gp << Prologue(f.stem, "Maximum and mean fitness per generation, " + RunLabel(run))
     << "set title " << Quoted("Fitness, " + RunLabel(run)) << "\n"
     << "set xlabel 'generation'\nset ylabel 'fitness'\nset autoscale xfix\n"
     << "plot 'fitness.csv' using 1:2 with lines lw 2 lc rgb '#1f77b4' title 'maximum', \\\n"
     << "     'fitness.csv' using 1:3 with lines lw 2 lc rgb '#ff7f0e' title 'mean', \\\n"
     << "     'fitness.csv' using 1:4 with lines lw 1 dt 2 lc rgb '#2ca02c' title 'median', \\\n"
     << "     'fitness.csv' using 1:5 with lines lw 1 dt 3 lc rgb '#7f7f7f' title 'minimum'\n"
     << Epilogue(f.stem);
  Write(dir, f.stem + ".gp", gp.str());
  return f;
}

Figure WriteDeathsFigure(const std::string& dir, const RunData& run, const std::vector<GenerationStats>& stats) {
  Figure f{"deaths", "Causes of death per generation",
           "How each body's life ended, stacked per generation: timeout means it was still up when the "
           "evolution timer ran out; the others name the part that touched the slope, a stall, or a numerical failure.",
           {"deaths.csv"}};
  std::ostringstream csv;
  csv << "generation";
  for (std::string_view r : kDeathReasons) csv << ',' << r;
  csv << '\n';
  for (const GenerationStats& s : stats) {
    csv << s.generation;
    for (int c : s.deaths) csv << ',' << c;
    csv << '\n';
  }
  Write(dir, f.data_files[0], csv.str());
  std::ostringstream gp;
  gp << Prologue(f.stem, "Causes of death per generation (stacked), " + RunLabel(run))
     << "set title " << Quoted("Causes of death, " + RunLabel(run)) << "\n"
     << "set xlabel 'generation'\nset ylabel 'bodies'\nset yrange [0:*]\n"
     << "set xrange [" << (stats.empty() ? 0 : stats.front().generation) - 0.5 << ":"
     << (stats.empty() ? 0 : stats.back().generation) + 0.5 << "]\n"
     << "set style fill solid 1.0 noborder\nset boxwidth 1.0 absolute\n"
     << "colour(i) = word(\"";
  for (std::size_t i = 0; i < kDeathColours.size(); ++i) gp << (i ? " " : "") << kDeathColours[i];
  gp << "\", i)\n"
     << "# Column i + 1 holds cause i; each box is the sum of causes 1..i, drawn tallest first.\n"
     << "plot for [i=" << kDeathReasons.size() << ":1:-1] 'deaths.csv' using 1:(sum [c=2:i+1] column(c)) "
     << "with boxes lc rgb colour(i) title columnheader(i+1)\n"
     << Epilogue(f.stem);
  Write(dir, f.stem + ".gp", gp.str());
  return f;
}

std::vector<Figure> WriteBodiesTestedFigures(const std::string& dir, const std::vector<ComparedRun>& runs) {
  Figure steps{"compare_steps", "Maximum steps against bodies tested",
               "Each run's best steps per generation against the number of bodies tested so far (population "
               "x generations), so that a large population with few generations (the paper's 256 x 150) and "
               "a small one with many (32 x 1200) share one axis.",
               {}};
  Figure fitness{"compare_fitness", "Maximum fitness against bodies tested",
                 "Each run's best fitness per generation against the number of bodies tested so far.", {}};
  for (const ComparedRun& r : runs) {
    const std::string file = "bodies_" + r.label + ".csv";
    std::ostringstream csv;
    csv << "bodies_tested,generation,steps_max,steps_mean,fitness_max,fitness_mean\n";
    for (const GenerationStats& s : *r.stats) {
      csv << s.bodies_tested << ',' << s.generation << ',' << s.steps_max << ',' << Num(s.steps_mean) << ','
          << Num(s.fitness_max) << ',' << Num(s.fitness_mean) << '\n';
    }
    Write(dir, file, csv.str());
    steps.data_files.push_back(file);
    fitness.data_files.push_back(file);
  }
  auto script = [&](const Figure& f, int column, const std::string& ylabel) {
    std::ostringstream gp;
    gp << Prologue(f.stem, f.title) << "set title " << Quoted(f.title) << "\n"
       << "set xlabel 'bodies tested'\nset ylabel " << Quoted(ylabel) << "\nset autoscale xfix\n";
    gp << "plot ";
    for (std::size_t i = 0; i < runs.size(); ++i) {
      const RunSummary& s = runs[i].summary;
      gp << (i ? ", \\\n     " : "") << Quoted(f.data_files[i]) << " using 1:" << column << " with "
         << (column == 3 ? "steps" : "lines") << " lw 2 title "
         << Quoted(s.name + " (" + ToText(s.per_generation) + " x " + std::to_string(s.generations) + ")");
    }
    gp << "\n" << Epilogue(f.stem);
    Write(dir, f.stem + ".gp", gp.str());
  };
  script(steps, 3, "maximum steps");
  script(fitness, 5, "maximum fitness");
  return {steps, fitness};
}

namespace {
std::string SummaryCsv(std::vector<ComparedRun> runs, bool by_slope) {
  if (by_slope) {
    std::stable_sort(runs.begin(), runs.end(),
                     [](const ComparedRun& a, const ComparedRun& b) { return a.summary.slope_deg < b.summary.slope_deg; });
  }
  std::ostringstream csv;
  csv << "run,slope_deg,feet,population,generations,best_steps,best_fitness,final_mean_steps\n";
  for (const ComparedRun& r : runs) {
    const RunSummary& s = r.summary;
    csv << r.label << ',' << Num(s.slope_deg) << ',' << (s.feet ? 1 : 0) << ',' << s.population << ','
        << s.generations << ',' << s.best_steps << ',' << Num(s.best_fitness) << ',' << Num(s.final_mean_steps) << '\n';
  }
  return csv.str();
}
}  // namespace

Figure WriteSlopeSweepFigure(const std::string& dir, const std::vector<ComparedRun>& runs) {
  Figure f{"slope_sweep", "Best steps and fitness against the incline",
           "The most steps (left axis) and the best fitness (right axis) of each run against its incline "
           "angle; the paper tried 4 to 30 degrees and found evolution went best near 25.",
           {"slope_sweep.csv"}};
  Write(dir, f.data_files[0], SummaryCsv(runs, true));
  std::ostringstream gp;
  gp << Prologue(f.stem, f.title) << "set title " << Quoted(f.title) << "\n"
     << "set xlabel 'incline (degree)'\nset ylabel 'best steps'\nset y2label 'best fitness'\n"
     << "set ytics nomirror\nset y2tics\nset yrange [0:*]\n"
     << "# Column 3 is feet (1 on, 0 off): one series for each.\n"
     << "plot 'slope_sweep.csv' using 2:($3==1 ? $6 : 1/0) with linespoints pt 7 lw 2 lc rgb '#1f77b4' title 'best steps, feet', \\\n"
     << "     'slope_sweep.csv' using 2:($3==0 ? $6 : 1/0) with linespoints pt 5 lw 2 lc rgb '#17becf' title 'best steps, no feet', \\\n"
     << "     'slope_sweep.csv' using 2:($3==1 ? $7 : 1/0) axes x1y2 with linespoints pt 6 dt 2 lc rgb '#d62728' title 'best fitness, feet', \\\n"
     << "     'slope_sweep.csv' using 2:($3==0 ? $7 : 1/0) axes x1y2 with linespoints pt 4 dt 2 lc rgb '#ff7f0e' title 'best fitness, no feet'\n"
     << Epilogue(f.stem);
  Write(dir, f.stem + ".gp", gp.str());
  return f;
}

Figure WriteFeetFigure(const std::string& dir, const std::vector<ComparedRun>& runs) {
  Figure f{"feet", "Feet against no feet",
           "The most steps and the best fitness of each run, blue with spherical feet, orange without; the "
           "paper found that its feet hindered walking.",
           {"feet.csv"}};
  Write(dir, f.data_files[0], SummaryCsv(runs, false));
  std::ostringstream gp;
  gp << Prologue(f.stem, f.title, 1000, 480) << "set multiplot layout 1,2 title " << Quoted(f.title) << "\n"
     << "set style fill solid 0.8 noborder\nset boxwidth 0.6\nset yrange [0:*]\nset xtics rotate by -30\n"
     << "# Room above the tallest bar and beside the outer ones.\n"
     << "set offsets 0.5, 0.5, graph 0.1, 0\n"
     << "unset key\n"
     << "feet_colour(feet) = feet == 1 ? 0x1f77b4 : 0xff7f0e\n"
     << "set ylabel 'best steps'\n"
     << "plot 'feet.csv' using 0:6:(feet_colour($3)):xtic(1) with boxes lc rgb variable\n"
     << "set ylabel 'best fitness'\n"
     << "plot 'feet.csv' using 0:7:(feet_colour($3)):xtic(1) with boxes lc rgb variable\n"
     << "unset multiplot\n"
     // NOTE: replot does not repeat a multiplot, so the SVG pass loads this script's plots again.
     << "set terminal svg size 1000,480 dynamic noenhanced font 'DejaVu Sans,11' background rgb 'white'\n"
     << "set output 'feet.svg'\n"
     << "set multiplot layout 1,2 title " << Quoted(f.title) << "\n"
     << "set ylabel 'best steps'\n"
     << "plot 'feet.csv' using 0:6:(feet_colour($3)):xtic(1) with boxes lc rgb variable\n"
     << "set ylabel 'best fitness'\n"
     << "plot 'feet.csv' using 0:7:(feet_colour($3)):xtic(1) with boxes lc rgb variable\n"
     << "unset multiplot\nunset output\n";
  Write(dir, f.stem + ".gp", gp.str());
  return f;
}

Figure WriteSearchComparisonFigure(const std::string& dir, const std::vector<ComparedRun>& runs) {
  const bool certified = std::all_of(runs.begin(), runs.end(), [](const ComparedRun& r) {
    return r.summary.fitness_function == "certified_steps";
  });
  const std::string what = certified ? "certified steps" : "fitness";
  Figure f{"search", "Best " + what + " against evaluations",
           "The best " + what + " any body of each run reached so far against the bodies it simulated "
           "(survivors carried over are not counted again), one line per run and its algorithm: the search "
           "that climbs higher for fewer evaluations is the better one on this problem." +
               (certified ? "" : " The runs do not all use the certified_steps fitness, so this is each run's own fitness."),
           {}};
  std::ostringstream gp;
  gp << Prologue(f.stem, f.title) << "set title " << Quoted(f.title) << "\n"
     << "set xlabel 'evaluations (bodies simulated)'\nset ylabel " << Quoted("best " + what + " so far") << "\n"
     << "set autoscale xfix\nplot ";
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const ComparedRun& r = runs[i];
    const std::string file = "search_" + r.label + ".csv";
    std::ostringstream csv;
    csv << "evaluations,generation,best_fitness\n";
    for (const GenerationStats& s : *r.stats) csv << s.evaluations << ',' << s.generation << ',' << Num(s.fitness_best) << '\n';
    Write(dir, file, csv.str());
    f.data_files.push_back(file);
    gp << (i ? ", \\\n     " : "") << Quoted(file) << " using 1:3 with steps lw 2 title "
       << Quoted(r.summary.name + " (" + r.summary.algorithm + ")");
  }
  gp << "\n" << Epilogue(f.stem);
  Write(dir, f.stem + ".gp", gp.str());
  return f;
}

Figure WriteArchiveFigure(const std::string& dir, const RunData& run) {
  const MapElitesDef& m = run.config.evolution.map_elites;
  const std::string x_name(DescriptorName(m.descriptor_x)), y_name(DescriptorName(m.descriptor_y));
  const std::string x_unit(DescriptorUnit(m.descriptor_x)), y_unit(DescriptorUnit(m.descriptor_y));
  auto label = [](const std::string& name, const std::string& unit) { return unit.empty() ? name : name + " (" + unit + ")"; };
  Figure f{"archive", "MAP-Elites archive: " + run.name,
           "Each filled cell of the archive over " + x_name + " and " + y_name + ", coloured by its elite's "
           "fitness and lettered with its gait class (W walk, R run, H hop, K skip, B bound, L slide, O roll, S stand, "
           "F fall); empty cells are white. The table below gives the best body of each class.",
           {"archive_cells.csv"}};
  std::ostringstream csv;
  csv << "cell_x,cell_y,x_low,x_high,y_low,y_high,fitness,gait_class,letter,id\n";
  const double dx = (m.x_max - m.x_min) / m.x_bins, dy = (m.y_max - m.y_min) / m.y_bins;
  for (const ArchiveCell& c : run.archive) {
    const std::string cls(ToString(c.gait));
    // NOTE: slide, roll and skip share a first letter with others, so every class has its own letter.
    const char* letter = c.gait == GaitClass::kSlide ? "L"
                         : c.gait == GaitClass::kRoll ? "O"
                         : c.gait == GaitClass::kSkip ? "K"
                                                      : nullptr;
    const std::string l = letter ? letter : std::string(1, static_cast<char>(std::toupper(cls[0])));
    csv << c.cell_x << ',' << c.cell_y << ',' << Num(m.x_min + c.cell_x * dx) << ',' << Num(m.x_min + (c.cell_x + 1) * dx)
        << ',' << Num(m.y_min + c.cell_y * dy) << ',' << Num(m.y_min + (c.cell_y + 1) * dy) << ',' << Num(c.fitness) << ','
        << cls << ',' << l << ',' << c.id << '\n';
  }
  Write(dir, f.data_files[0], csv.str());
  std::ostringstream gp;
  gp << Prologue(f.stem, f.title, 800, 640) << "set title " << Quoted(f.title) << "\n"
     << "set xlabel " << Quoted(label(x_name, x_unit)) << "\nset ylabel " << Quoted(label(y_name, y_unit)) << "\n"
     << "set xrange [" << Num(m.x_min) << ":" << Num(m.x_max) << "]\nset yrange [" << Num(m.y_min) << ":"
     << Num(m.y_max) << "]\nset cbrange [0:*]\nset cblabel 'fitness'\nset palette defined (0 '#fff5b0', 0.5 '#f03b20', 1 '#67000d')\n"
     << "unset key\nset grid front\n"
     << "# Columns by name: the cell's edges, its elite's fitness, its class's letter.\n"
     << "plot 'archive_cells.csv' using ((column('x_low')+column('x_high'))/2):((column('y_low')+column('y_high'))/2):"
        "(column('x_low')):(column('x_high')):(column('y_low')):(column('y_high')):(column('fitness')) "
        "with boxxyerror fs solid 1.0 noborder lc palette, \\\n"
     << "     '' using ((column('x_low')+column('x_high'))/2):((column('y_low')+column('y_high'))/2):"
        "(stringcolumn('letter')) with labels font ',9' tc rgb '#000000'\n"
     << Epilogue(f.stem, 800, 640);
  Write(dir, f.stem + ".gp", gp.str());
  return f;
}

void RunGnuplot(const std::string& dir, const std::vector<Figure>& figures) {
  if (figures.empty()) return;
  if (!ProgramExists("gnuplot")) {
    throw std::runtime_error("gnuplot is not installed (Debian package gnuplot-nox; run scripts/bootstrap)");
  }
  const std::string log = (fs::path(dir) / "gnuplot.log").string();
  fs::remove(log);
  // Stale pictures from an earlier report must not pass for new ones.
  for (const Figure& f : figures) {
    fs::remove(fs::path(dir) / (f.stem + ".png"));
    fs::remove(fs::path(dir) / (f.stem + ".svg"));
  }
  std::vector<std::string> argv{"gnuplot"};
  for (const Figure& f : figures) argv.push_back(f.stem + ".gp");
  const int rc = RunProcess(argv, dir, log);
  std::string missing;
  for (const Figure& f : figures) {
    for (const char* ext : {".png", ".svg"}) {
      const fs::path p = fs::path(dir) / (f.stem + ext);
      if (!fs::exists(p) || fs::file_size(p) == 0) missing += " " + f.stem + ext;
    }
  }
  if (rc != 0 || !missing.empty()) {
    throw std::runtime_error("gnuplot failed in " + dir + " (exit " + std::to_string(rc) + ", see " + log + ")" +
                             (missing.empty() ? "" : "; not written:" + missing));
  }
}

}  // namespace pdw::reports
