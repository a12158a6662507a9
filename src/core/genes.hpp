#pragma once
// The gene table: the paper's Table I (20 genes) plus three optional genes that the paper's future
// work asks for. Validation, mutation bounds, file keys, CSV headers and report labels all read this
// one table, so they cannot drift apart. Values are kept in the table's units (degrees, N m/degree);
// sim/walker_spec.cpp converts them to SI once.

#include <array>
#include <cstddef>
#include <optional>
#include <string_view>

namespace pdw {

enum class Gene : int {
  r_ini, p_ini, theta_ini,                  // initial conditions
  m_h, m_l1, m_l2, m_foot,                  // masses
  r_l1, r_l2, r_foot,                       // radii
  l_l1, l_l2, hip_len,                      // lengths
  k_leg, c_leg, kappa_hip, C_hip,           // springs and dampers
  WH_torso, h_foot, foot_x,                 // torso and foot placement
  v_ini, omega_ini, slope,                  // optional: launch state and the incline as a gene
  kCount
};

inline constexpr std::size_t kGeneCount = static_cast<std::size_t>(Gene::kCount);
inline constexpr std::size_t kTableOneGeneCount = 20;

struct GeneInfo {
  std::string_view name;         ///< key in genome files, configs and CSV headers
  std::string_view unit;         ///< Table I unit
  double min;                    ///< default lower bound (a config may narrow or widen it)
  double max;                    ///< default upper bound
  bool table_one;                ///< true for the paper's 20 genes; false for the optional three
  std::string_view description;  ///< one line, for reports and --help
};

/// The default ranges are at the scale of built passive walkers (legs 0.3-1 m, a few kg, springs
/// whose natural periods are comparable to a stride); configs/README.md explains each choice.
inline constexpr std::array<GeneInfo, kGeneCount> kGenes = {{
    {"r_ini", "degree", -5.0, 5.0, true, "initial body angle about the roll axis (positive tilts to the right)"},
    {"p_ini", "degree", -20.0, 20.0, true, "initial body angle about the pitch axis (positive leans downhill)"},
    {"theta_ini", "degree", 0.0, 40.0, true, "initial angle between the legs (left leg forward)"},
    {"m_h", "kg", 1.0, 10.0, true, "mass at the hip (the torso box)"},
    {"m_l1", "kg", 0.2, 3.0, true, "upper leg mass"},
    {"m_l2", "kg", 0.1, 2.0, true, "lower leg mass"},
    {"m_foot", "kg", 0.05, 1.0, true, "foot mass (used when feet are on)"},
    {"r_l1", "m", 0.01, 0.05, true, "upper leg radius"},
    {"r_l2", "m", 0.01, 0.05, true, "lower leg radius, also the radius of its end cap"},
    {"r_foot", "m", 0.02, 0.30, true, "radius of the spherical foot surface"},
    {"l_l1", "m", 0.10, 0.50, true, "upper leg length (between the capsule's cap centres)"},
    {"l_l2", "m", 0.10, 0.50, true, "lower leg length (between the capsule's cap centres)"},
    {"hip_len", "m", 0.05, 0.40, true, "separation between the legs along the hip axis"},
    {"k_leg", "N m^-1", 500.0, 20000.0, true, "leg spring constant (compressional, along the leg)"},
    {"c_leg", "N s m^-1", 0.0, 200.0, true, "leg damping constant"},
    {"kappa_hip", "N m degree^-1", 0.0, 0.5, true, "torsional hip spring constant (between the legs)"},
    {"C_hip", "kg m^2 degree^-1 s^-1", 0.0, 0.05, true, "torsional hip damping constant"},
    {"WH_torso", "m", 0.05, 0.30, true, "torso box width and height"},
    {"h_foot", "m", -0.10, 0.10, true, "distance along the leg from the lower leg's end to the foot centre"},
    {"foot_x", "m", -0.05, 0.15, true, "forward offset of the foot centre from the leg's centre line"},
    {"v_ini", "m s^-1", 0.0, 1.5, false, "optional: initial speed of the whole body down the slope"},
    {"omega_ini", "degree s^-1", -200.0, 200.0, false, "optional: initial rate of the angle between the legs"},
    {"slope", "degree", 4.0, 30.0, false, "optional: incline angle as a gene (else the config's world.slope_deg)"},
}};

constexpr const GeneInfo& Info(Gene g) { return kGenes[static_cast<std::size_t>(g)]; }
constexpr std::size_t Index(Gene g) { return static_cast<std::size_t>(g); }

/// Finds a gene by its table name; nullopt when unknown.
std::optional<Gene> FindGene(std::string_view name);

/// Comma-separated list of gene names (for error messages that list what is allowed).
std::string_view AllGeneNames();

}  // namespace pdw
