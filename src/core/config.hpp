#pragma once
// One config format serves every command. A YAML file is parsed once into these definition structs
// (defaults below, each field validated where it is read); the resolved config is written beside
// every run. Units are SI unless a field's name says otherwise (_deg).

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/genes.hpp"

namespace pdw {

/// The incline and the contact model.
struct WorldDef {
  double slope_deg = 25.0;             ///< incline angle (unit: degree, range [4, 30]; the paper's best was ~25)
  double gravity = 9.81;               ///< (unit: m s^-2, range (0, 30])
  double friction = 1.0;               ///< Coulomb coefficient for dContactApprox1 (range (0, 10])
  double contact_stiffness = 2.0e5;    ///< soft contact spring (unit: N m^-1, range [1e3, 1e8])
  double contact_damping = 1.0e3;      ///< soft contact damper (unit: N s m^-1, range [0, 1e6])
  double time_step = 0.001;            ///< fixed physics step (unit: s, range [1e-5, 0.01])
  bool feet = true;                    ///< spherical feet on the lower legs
};

/// One body's life on the incline: how long, how it is watched, when it dies.
struct SimulationDef {
  double max_time = 20.0;              ///< the evolution timer (unit: s, range (0, 3600])
  double record_fps = 60.0;            ///< trajectory frames per simulated second (range (0, 1000])
  double touch_min_time = 0.02;        ///< a foot must bear load this long to count as a touch (unit: s)
  double touch_force_fraction = 0.05;  ///< load that counts, as a fraction of the body's weight
  double lift_clearance = 0.005;       ///< a foot is off only once it is this high (unit: m)
  double pass_margin = 0.01;           ///< one foot passes the other by this much along the slope (unit: m)
  double speed_limit = 50.0;           ///< any body faster than this has exploded (unit: m s^-1)
  double stall_speed = 0.01;           ///< slower than this everywhere counts as at rest (unit: m s^-1)
  double stall_time = 2.0;             ///< at rest this long ends the life (unit: s; 0 disables)
  double limit_cycle_tolerance = 0.02; ///< mean return distance that counts as on a limit cycle (dimensionless)
};

/// Parts of the body that the genome does not carry.
struct BodyDef {
  double arm_length_fraction = 0.8;    ///< arm length as a fraction of the upper leg length (range [0, 1])
  double arm_mass_fraction = 0.5;      ///< arm mass as a fraction of the upper leg mass (range [0, 2])
  double arm_radius_fraction = 1.0;    ///< arm radius as a fraction of the upper leg radius (range (0, 2])
  double leg_compression_max = 0.10;   ///< leg spring travel in compression (unit: m, range [0, 0.5])
  double leg_extension_max = 0.01;     ///< leg spring travel past its rest length (unit: m, range [0, 0.1])
  double hip_rest_deg = 0.0;           ///< rest angle of the hip spring between the legs (unit: degree)
};

/// The fitness functions of the paper, chosen by name.
struct FitnessDef {
  std::string function = "walking";    ///< "walking" (eq. 1), "running" (eq. 1 times eq. 2), or "cycle"
                                       ///< (eq. 1 times a reward for a limit cycle, the paper's future work E)
  double epsilon = 0.1;                ///< eq. 1's eps: rewards stability before the first step
  double froude_target = 0.5;          ///< eq. 2's Fr0 (running)
  double roll_floor = 1e-3;            ///< avg_roll below this is taken as this (unit: rad)
  double hip_floor = 1e-3;             ///< avg_hip below this is taken as this (unit: m)
  double froude_floor = 1e-3;          ///< |Fr - Fr0| below this is taken as this
  double cycle_scale = 0.02;           ///< "cycle": the return error at which the reward is ln 2 (dimensionless)
};

/// How the genetic algorithm treats one gene: its range, whether it evolves, its value if it doesn't.
struct GeneBounds {
  double min = 0.0;
  double max = 0.0;
  bool evolve = true;
  double fixed = 0.0;                  ///< used when evolve is false
};

/// The genetic algorithm of Section IV, Table II.
struct EvolutionDef {
  int population = 256;                ///< P (a multiple of 4, range [4, 100000])
  int generations = 100;               ///< G (range [1, 1000000])
  double crossover_rate = 0.7;         ///< p_c, per gene (range [0, 1])
  double mutation_rate = 0.25;         ///< p_m, per gene (range [0, 1])
  double mutation_amount = 0.10;       ///< M: a mutation moves a gene by +-M of its value (range [0, 1])
  std::string mutation_scale = "value";///< "value" (the paper), "range" (+-M of the range), "mixed" (range for genes whose range spans 0)
  double target_fitness = 0.0;         ///< stop once reached (0: never)
  int target_steps = 0;                ///< stop once reached (0: never)
  double wall_time_limit = 0.0;        ///< stop after this long (unit: s; 0: never)
  std::uint64_t seed = 1;              ///< run seed; --seed overrides
};

struct Config {
  std::string source;                  ///< the file it was read from (for messages)
  WorldDef world;
  SimulationDef simulation;
  BodyDef body;
  FitnessDef fitness;
  EvolutionDef evolution;
  std::array<GeneBounds, kGeneCount> genes;  ///< indexed by Gene

  /// The default config: Table I ranges, Table II rates, optional genes fixed (v_ini = 0,
  /// omega_ini = 0, slope = world.slope_deg).
  static Config Defaults();
};

/// Reads and validates a config file. Throws InputError naming the file, line, key and valid range.
Config LoadConfig(const std::string& path);

/// Parses YAML text; `source` names it in messages.
Config ParseConfig(const std::string& yaml_text, const std::string& source);

/// The resolved config (every default filled in) as YAML; ParseConfig(ToYaml(c)) == c.
std::string ToYaml(const Config& config);

}  // namespace pdw
