#include "reports/analysis_figures.hpp"

#include <cmath>
#include <sstream>

#include "reports/gnuplot_script.hpp"

namespace pdw::reports {

namespace {

Figure PhasePortrait(const std::string& dir, const AnalysisFigureData& d) {
  Figure f{"phase_portrait", "Inter-leg angle against its rate: " + d.title,
           "The angle between the legs against its rate over the whole life (the paper's Fig. 2): a "
           "limit cycle is a closed loop the motion winds onto; a fall leaves it.",
           {"phase_portrait.csv"}};
  std::ostringstream csv;
  csv << "time,inter_leg_angle,inter_leg_rate\n";
  for (const auto& s : d.phase) csv << Num(s.time) << "," << Num(s.angle) << "," << Num(s.rate) << "\n";
  Write(dir, f.data_files[0], csv.str());
  std::ostringstream gp;
  gp << Prologue(f.stem, f.title, 700, 600) << "set title " << Quoted(f.title) << "\n"
     << "set xlabel 'inter-leg angle (rad)'\nset ylabel 'inter-leg rate (rad/s)'\nunset key\n"
     << "set cblabel 'time (s)'\nset palette defined (0 '#c6dbef', 1 '#08306b')\n"
     << "plot 'phase_portrait.csv' using 2:3:1 with lines lw 1 lc palette\n"
     << Epilogue(f.stem, 700, 600);
  Write(dir, f.stem + ".gp", gp.str());
  return f;
}

Figure ReturnMap(const std::string& dir, const AnalysisFigureData& d) {
  Figure f{"return_map", "Return map of the inter-leg angle at touchdown: " + d.title,
           "Each touchdown of foot A against the next one: a period-1 gait settles on the diagonal (the "
           "grey line), a period-2 gait on two points mirrored across it; the cross marks the fixed "
           "point found by Newton's method, if any.",
           {"return_map.csv"}};
  std::ostringstream csv;
  csv << "touchdown,angle,next_angle\n";
  for (std::size_t k = 0; k + 1 < d.returns.size(); ++k) {
    csv << k << "," << Num(d.returns[k]) << "," << Num(d.returns[k + 1]) << "\n";
  }
  Write(dir, f.data_files[0], csv.str());
  std::ostringstream gp;
  gp << Prologue(f.stem, f.title, 650, 600) << "set title " << Quoted(f.title) << "\n"
     << "set xlabel 'inter-leg angle at touchdown k (rad)'\nset ylabel 'at touchdown k+1 (rad)'\n"
     << "set size square\nset cblabel 'touchdown'\nset palette defined (0 '#fdd0a2', 1 '#7f2704')\n";
  if (!std::isnan(d.fixed_value)) gp << "fixed = " << Num(d.fixed_value) << "\n";
  gp << "plot x with lines lc rgb '#999999' title 'x(k+1) = x(k)', \\\n"
     << "     'return_map.csv' using 2:3:1 with linespoints pt 7 ps 0.6 lc palette title 'life'";
  if (!std::isnan(d.fixed_value)) gp << ", \\\n     '+' using (fixed):(fixed) every ::0::0 with points pt 2 ps 2.5 lw 2 lc rgb '#d62728' title 'fixed point'";
  gp << "\n" << Epilogue(f.stem, 650, 600);
  Write(dir, f.stem + ".gp", gp.str());
  return f;
}

Figure Multipliers(const std::string& dir, const AnalysisFigureData& d) {
  Figure f{"multipliers", "Floquet multipliers: " + d.title,
           "The eigenvalues of the stride map's Jacobian at the fixed point, in the complex plane: the gait "
           "is stable when every one lies inside the unit circle. One leaving through -1 makes the gait "
           "limp (period doubling), through +1 ends it.",
           {"multipliers.csv"}};
  std::ostringstream csv;
  csv << "re,im,abs\n";
  for (const auto& m : d.multipliers) csv << Num(m.real()) << "," << Num(m.imag()) << "," << Num(std::abs(m)) << "\n";
  Write(dir, f.data_files[0], csv.str());
  std::ostringstream gp;
  gp << Prologue(f.stem, f.title, 600, 600) << "set title " << Quoted(f.title) << "\n"
     << "set xlabel 'real part'\nset ylabel 'imaginary part'\nset size square\n"
     << "set xrange [-1.3:1.3]\nset yrange [-1.3:1.3]\nset parametric\nset trange [0:2*pi]\n"
     << "plot cos(t), sin(t) with lines lc rgb '#999999' title 'unit circle', \\\n"
     << "     'multipliers.csv' using 1:2 with points pt 7 ps 1.2 lc rgb '#1f77b4' title 'multipliers'\n"
     << Epilogue(f.stem, 600, 600);
  Write(dir, f.stem + ".gp", gp.str());
  return f;
}

Figure GaitDiagram(const std::string& dir, const AnalysisFigureData& d) {
  Figure f{"gait_diagram", "Gait diagram: " + d.title,
           "When each foot touches the incline (a bar per contact): in a walk the bars overlap (double "
           "support), in a run gaps separate them (flight).",
           {"gait_diagram.csv"}};
  std::ostringstream csv;
  csv << "foot,start,end\n";
  for (const auto& c : d.contacts) csv << c.foot << "," << Num(c.start) << "," << Num(c.end) << "\n";
  Write(dir, f.data_files[0], csv.str());
  std::ostringstream gp;
  gp << Prologue(f.stem, f.title, 1000, 300) << "set title " << Quoted(f.title) << "\n"
     << "set xlabel 'time (s)'\nset yrange [-0.6:1.6]\nset ytics ('left' 0, 'right' 1)\nunset key\n"
     << "plot 'gait_diagram.csv' using 2:1:2:3:($1-0.3):($1+0.3) with boxxyerror fs solid 0.8 noborder "
        "lc rgb '#1f77b4'\n"
     << Epilogue(f.stem, 1000, 300);
  Write(dir, f.stem + ".gp", gp.str());
  return f;
}

Figure EnergyFigure(const std::string& dir, const AnalysisFigureData& d) {
  Figure f{"energy", "Energy against time: " + d.title,
           "Kinetic, gravitational potential (zero at the slope's origin) and elastic energy (leg, hip and "
           "contact springs) over the life, and their sum (black): a passive body never gains energy, so "
           "the sum falls as the incline's drop is spent in the dampers and the impacts.",
           {"energy.csv"}};
  std::ostringstream csv;
  csv << "time,kinetic,potential,elastic,total\n";
  for (const auto& e : d.energy) {
    csv << Num(e.time) << "," << Num(e.kinetic) << "," << Num(e.potential) << "," << Num(e.elastic) << ","
        << Num(e.kinetic + e.potential + e.elastic) << "\n";
  }
  Write(dir, f.data_files[0], csv.str());
  // Two panels: the potential energy (tens of J, falling with the drop) would flatten the kinetic
  // and elastic energy (about a joule) on one axis.
  std::ostringstream panels;
  panels << "set multiplot layout 2,1 title " << Quoted(f.title) << "\n"
         << "set ylabel 'energy (J)'\nset format x ''\nset xlabel ''\n"
         << "plot 'energy.csv' using 1:5 with lines lw 2 lc rgb '#000000' title 'total', \\\n"
         << "     'energy.csv' using 1:3 with lines lw 1.5 lc rgb '#1f77b4' title 'potential'\n"
         << "set format x '% h'\nset xlabel 'time (s)'\n"
         << "plot 'energy.csv' using 1:2 with lines lw 1.5 lc rgb '#d62728' title 'kinetic', \\\n"
         << "     'energy.csv' using 1:4 with lines lw 1.5 lc rgb '#2ca02c' title 'elastic'\n"
         << "unset multiplot\n";
  std::ostringstream gp;
  gp << Prologue(f.stem, f.title, 1000, 560) << "set autoscale xfix\n" << panels.str()
     // NOTE: replot does not repeat a multiplot, so the SVG pass draws the panels again.
     << "set terminal svg size 1000,560 dynamic noenhanced font 'DejaVu Sans,11' background rgb 'white'\n"
     << "set output 'energy.svg'\n" << panels.str() << "unset output\n";
  Write(dir, f.stem + ".gp", gp.str());
  return f;
}

Figure SpringFigure(const std::string& dir, const AnalysisFigureData& d) {
  Figure f{"leg_springs", "Leg spring compression: " + d.title,
           "How much shorter than at rest each leg's compressional spring is over the life (negative: "
           "extended): it shortens under the body's weight in stance and springs back in swing.",
           {"leg_springs.csv"}};
  std::ostringstream csv;
  csv << "time,left_compression,right_compression\n";
  for (const auto& s : d.springs) csv << Num(s.time) << "," << Num(s.left) << "," << Num(s.right) << "\n";
  Write(dir, f.data_files[0], csv.str());
  std::ostringstream gp;
  gp << Prologue(f.stem, f.title, 1000, 380) << "set title " << Quoted(f.title) << "\n"
     << "set xlabel 'time (s)'\nset ylabel 'compression (mm)'\nset autoscale xfix\n"
     << "plot 'leg_springs.csv' using 1:($2*1000) with lines lw 1.5 lc rgb '#1f77b4' title 'left leg', \\\n"
     << "     'leg_springs.csv' using 1:($3*1000) with lines lw 1.5 lc rgb '#ff7f0e' title 'right leg'\n"
     << Epilogue(f.stem, 1000, 380);
  Write(dir, f.stem + ".gp", gp.str());
  return f;
}

Figure BifurcationDiagram(const std::string& dir, const AnalysisFigureData& d) {
  Figure f{"bifurcation", "Bifurcation diagram over the slope: " + d.title,
           "The inter-leg angle at each recorded touchdown after the transients, against the slope (dots: "
           "one per slope on a period-1 gait, two past a period doubling, a smear in chaos), and the "
           "largest |multiplier| of the continued orbit (line, on the right axis beside the dots; above 1 it "
           "is unstable).",
           {"bifurcation.csv"}};
  const std::string returns =
      "'bifurcation.csv' using (column('parameter')*180/pi):(column('stride_variable')) with points pt 7 ps 0.5 "
      "lc rgb '#1f77b4' title 'returns'";
  const std::string branch =
      "'bifurcation.csv' using (column('parameter')*180/pi):(column('max_abs')) with lines lw 2 "
      "lc rgb '#d62728' title 'max |multiplier|'";
  std::ostringstream gp;
  gp << Prologue(f.stem, f.title) << "set title " << Quoted(f.title) << "\n"
     << "set xlabel 'slope (degree)'\n"
     << "# Columns by name (docs/analysis.md): parameter is in rad.\n";
  // NOTE: a series only where the file has points (gnuplot fails on one without), and each axis
  // only for a series on it: alone, the branch's line is on the left axis.
  if (d.bifurcation.returns && d.bifurcation.branch) {
    gp << "set ylabel 'inter-leg angle at touchdown (rad)'\nset y2label 'max |multiplier|'\n"
       << "set ytics nomirror\nset y2tics\n"
       << "plot " << returns << ", \\\n     " << branch << " axes x1y2\n";
  } else if (d.bifurcation.returns) {
    gp << "set ylabel 'inter-leg angle at touchdown (rad)'\nplot " << returns << "\n";
  } else {
    gp << "set ylabel 'max |multiplier|'\nplot " << branch << "\n";
  }
  gp << Epilogue(f.stem);
  Write(dir, f.stem + ".gp", gp.str());
  return f;
}

}  // namespace

std::vector<Figure> WriteAnalysisFigures(const std::string& dir, const AnalysisFigureData& d) {
  std::vector<Figure> figures;
  if (!d.phase.empty()) figures.push_back(PhasePortrait(dir, d));
  if (d.returns.size() >= 2) figures.push_back(ReturnMap(dir, d));
  if (!d.multipliers.empty()) figures.push_back(Multipliers(dir, d));
  if (!d.contacts.empty()) figures.push_back(GaitDiagram(dir, d));
  if (!d.energy.empty()) figures.push_back(EnergyFigure(dir, d));
  if (!d.springs.empty()) figures.push_back(SpringFigure(dir, d));
  if (d.bifurcation.Any()) figures.push_back(BifurcationDiagram(dir, d));
  return figures;
}

}  // namespace pdw::reports
