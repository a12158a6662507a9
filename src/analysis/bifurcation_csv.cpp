#include "analysis/bifurcation_csv.hpp"

#include <cstdio>

namespace pdw {

namespace {

/// %.17g: every double written reads back to the same bits.
std::string Num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}
std::string Int(int v) { return std::to_string(v); }
std::string Bool(bool v) { return v ? "1" : "0"; }
bool HasMultipliers(const ContinuationPoint& p) { return !p.floquet.multipliers.empty(); }

}  // namespace

const BifurcationColumn kBifurcationColumns[10] = {
    {"parameter", "the swept parameter's value (for a slope sweep: rad)",
     [](const ContinuationPoint& p, int) { return Num(p.parameter); }},
    {"converged", "1 if the branch's fixed point was found here",
     [](const ContinuationPoint& p, int) { return Bool(p.fixed_point.converged); }},
    {"period", "the branch orbit's least period (the requested one if not converged)",
     [](const ContinuationPoint& p, int) { return Int(p.fixed_point.period); }},
    {"residual", "the fixed point's residual (scaled max norm); inf where the map failed",
     [](const ContinuationPoint& p, int) { return Num(p.fixed_point.residual); }},
    {"max_abs", "the largest |multiplier| of the branch; empty if not converged",
     [](const ContinuationPoint& p, int) { return HasMultipliers(p) ? Num(p.floquet.max_abs) : std::string(); }},
    {"stable", "1 if every non-neutral multiplier is inside the unit circle; empty if not converged",
     [](const ContinuationPoint& p, int) { return HasMultipliers(p) ? Bool(p.floquet.stable) : std::string(); }},
    {"attractor_period", "1, 2 or 4: the attractor's period; 0: none of these, or it fell",
     [](const ContinuationPoint& p, int) { return Int(p.attractor_period); }},
    {"fell", "1 if the map failed while the attractor was iterated",
     [](const ContinuationPoint& p, int) { return Bool(p.fell); }},
    {"return_index", "0, 1, ...: the return's number after the transients; empty if none was recorded",
     [](const ContinuationPoint&, int r) { return r < 0 ? std::string() : Int(r); }},
    {"stride_variable", "the recorded section coordinate at that return; empty if none",
     [](const ContinuationPoint& p, int r) {
       return r < 0 ? std::string() : Num(p.returns[static_cast<std::size_t>(r)]);
     }},
};

std::string BifurcationCsv(const Continuation& c) {
  std::string out;
  auto row = [&](auto cell) {
    bool first = true;
    for (const BifurcationColumn& col : kBifurcationColumns) {
      if (!first) out += ',';
      first = false;
      out += cell(col);
    }
    out += '\n';
  };
  row([](const BifurcationColumn& col) { return std::string(col.name); });
  for (const ContinuationPoint& p : c.points) {
    if (p.returns.empty()) {
      row([&](const BifurcationColumn& col) { return col.cell(p, -1); });
      continue;
    }
    for (int r = 0; r < static_cast<int>(p.returns.size()); ++r)
      row([&](const BifurcationColumn& col) { return col.cell(p, r); });
  }
  return out;
}

}  // namespace pdw
