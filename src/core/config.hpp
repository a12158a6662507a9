#pragma once
// One config format serves every command. A YAML file is parsed once into these definition structs
// (defaults below, each field validated where it is read); the resolved config is written beside
// every run. Units are SI unless a field's name says otherwise (_deg).
//
// Every field's range is stated once, in the field list (core/config_fields.hpp): the parser,
// Validate and ToYaml walk that list. The ranges quoted in the comments below and in
// configs/README.md are checked against it by tests/core/config_docs_test.cpp.

#include <array>
#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <string_view>

#include "core/genes.hpp"

namespace pdw {

/// The fitness functions of the paper (and its future work E).
enum class FitnessFunction {
  kWalking,  ///< "walking": eq. 1
  kRunning,  ///< "running": eq. 1 times eq. 2
  kCycle,    ///< "cycle": eq. 1 times a reward for keeping to a limit cycle
  /// "certified_steps": the strides of the body's own gait class times a reward for keeping to its
  /// limit cycle; 0 for a roll, a slide, a stand or a fall (sim/evaluation.hpp, Fitness)
  kCertifiedSteps,
  /// "staged": eq. 1 times 1 + the class steps times a reward for keeping to a stable cycle
  /// (StagedReward): eq. 1 until the body walks or runs a cycle, and the cycle's steps beyond
  kStaged,
};

/// Which gait's steps the cycle fitnesses (certified_steps, staged) and a run's certification credit.
enum class TargetGait {
  kAny,   ///< "any": the steps of the body's own class, whichever (walk, run, skip, hop, bound; sim/gait.hpp)
  kWalk,  ///< "walk": only a body of class walk has steps; any other class (run, skip, hop, bound) has none
  kRun,   ///< "run": only a body of class run has steps
};

/// What a mutation's +-M is a fraction of.
enum class MutationScale {
  kValue,  ///< "value": of the gene's value (the paper)
  kRange,  ///< "range": of the gene's range
  kMixed,  ///< "mixed": of the range for genes whose range spans 0, else of the value
};

/// The search that `pdw evolve` runs.
enum class SearchAlgorithm {
  kGa,     ///< "ga": the paper's genetic algorithm (evo/population.hpp, evo/ga_search.hpp)
  kCmaes,  ///< "cmaes": CMA-ES in the genes' normalised space (evo/cmaes.hpp, evo/cmaes_search.hpp)
  kMapElites,  ///< "map_elites": a grid archive over gait descriptors (evo/map_elites.hpp, evo/map_elites_search.hpp)
  kPortfolio,  ///< "portfolio": CMA-ES for its first bodies, then the GA (evo/portfolio_search.hpp)
};

/// What CMA-ES does when a run meets a stop rule (docs/search.md).
enum class CmaesRestarts {
  kNone,   ///< "none": the search ends
  kIpop,   ///< "ipop": restart with the population doubled (Auger and Hansen 2005)
  kBipop,  ///< "bipop": alternate large (doubling) and small populations (Hansen 2009)
};

/// The file names of each enum's values, indexed by the enum: what the parser accepts and ToYaml
/// writes. An enum's values are 0..N-1 in this order.
constexpr std::array<std::string_view, 5> EnumNames(FitnessFunction) {
  return {"walking", "running", "cycle", "certified_steps", "staged"};
}
constexpr std::array<std::string_view, 3> EnumNames(TargetGait) { return {"any", "walk", "run"}; }
constexpr std::array<std::string_view, 3> EnumNames(MutationScale) { return {"value", "range", "mixed"}; }
constexpr std::array<std::string_view, 4> EnumNames(SearchAlgorithm) {
  return {"ga", "cmaes", "map_elites", "portfolio"};
}
constexpr std::array<std::string_view, 3> EnumNames(CmaesRestarts) { return {"none", "ipop", "bipop"}; }

/// How evaluation.noise makes one fitness of a body's K noisy lives.
enum class NoiseAggregate {
  kMean,  ///< "mean": the mean over the K samples (an estimate of the expected fitness)
  kMin,   ///< "min": the worst of the K samples (a body is as good as its worst life)
};
constexpr std::array<std::string_view, 2> EnumNames(NoiseAggregate) { return {"mean", "min"}; }

/// What a MAP-Elites archive's axis measures (evo/map_elites.hpp): a gait descriptor of
/// sim/gait.hpp's GaitDescriptors() by its name there, or the Evaluation's Froude number.
/// NOTE: core cannot see sim, so the names are listed here; tests/evo/map_elites_test.cpp checks
/// that each one is a gait descriptor (or froude), and a new gait descriptor adds a line here.
enum class ArchiveDescriptor {
  kFroude, kDutyFactorLeft, kDutyFactorRight, kFlightFraction, kFlightStrides, kDoubleSupportFraction,
  kStepLength, kStepFrequency, kStrideVariation, kFootSlip, kSlipRatio, kFeetToLeg, kInterLegAmplitude,
  kSwingRatio, kLegCompressionMax, kSpringEnergyShare,
};
constexpr std::array<std::string_view, 16> EnumNames(ArchiveDescriptor) {
  return {"froude",      "duty_factor_left", "duty_factor_right", "flight_fraction",    "flight_strides",
          "double_support_fraction", "step_length", "step_frequency", "stride_variation", "foot_slip",
          "slip_ratio",  "feet_to_leg",      "inter_leg_amplitude", "swing_ratio",      "leg_compression_max",
          "spring_energy_share"};
}

/// True when `e` is one of its enum's named values (a config built in code may hold any integer).
template <typename E>
  requires requires(E e) { EnumNames(e); }
constexpr bool IsNamed(E e) {
  return static_cast<std::size_t>(e) < EnumNames(e).size();
}

/// The file name of an enum value ("walking", "mixed", ...); "?" for an unnamed value.
template <typename E>
  requires requires(E e) { EnumNames(e); }
constexpr std::string_view ToString(E e) {
  return IsNamed(e) ? EnumNames(e)[static_cast<std::size_t>(e)] : std::string_view("?");
}

/// The incline and the contact model.
struct WorldDef {
  double slope_deg = 25.0;             ///< incline angle (unit: degree, range [0, 45], the slope gene's limits;
                                       ///< the paper searched 4 to 30 and found ~25 best)
  double gravity = 9.81;               ///< (unit: m s^-2, range [0.1, 30]: Froude numbers stay finite)
  double friction = 1.0;               ///< Coulomb coefficient for dContactApprox1 (range [0.001, 10])
  double contact_stiffness = 2.0e5;    ///< soft contact spring (unit: N m^-1, range [1000, 100000000])
  double contact_damping = 1.0e3;      ///< soft contact damper (unit: N s m^-1, range [0, 1000000])
  double time_step = 0.001;            ///< fixed physics step (unit: s, range [1e-05, 0.01])
  bool feet = true;                    ///< spherical feet on the lower legs
  bool operator==(const WorldDef&) const = default;
};

/// One body's life on the incline: how long, how it is watched, when it dies.
struct SimulationDef {
  double max_time = 20.0;              ///< the evolution timer (unit: s, range [0.01, 3600])
  double record_fps = 60.0;            ///< trajectory frames per simulated second (unit: s^-1, range [1, 1000])
  double touch_min_time = 0.02;        ///< a foot must bear load this long to count as a touch (unit: s, range [0, 1])
  double touch_force_fraction = 0.05;  ///< load that counts, as a fraction of the body's weight (range [0, 1])
  double lift_clearance = 0.005;       ///< a foot is off only once it is this high (unit: m, range [0, 0.1])
  double pass_margin = 0.01;           ///< one foot passes the other by this much along the slope (unit: m, range [0, 0.5])
  double speed_limit = 50.0;           ///< any body faster than this has exploded (unit: m s^-1, range [0.01, 10000])
  double stall_speed = 0.01;           ///< slower than this everywhere counts as at rest (unit: m s^-1, range [0, 10])
  double stall_time = 2.0;             ///< at rest this long ends the life (unit: s, range [0, 3600]; 0 disables)
  double limit_cycle_tolerance = 0.02; ///< mean return distance that counts as on a limit cycle (range [0, 10])
  bool operator==(const SimulationDef&) const = default;
};

/// Parts of the body that the genome does not carry.
struct BodyDef {
  double arm_length_fraction = 0.8;    ///< arm length as a fraction of the upper leg length (range [0, 1])
  double arm_mass_fraction = 0.5;      ///< arm mass as a fraction of the upper leg mass (range [0, 2])
  double arm_radius_fraction = 1.0;    ///< arm radius as a fraction of the upper leg radius (range [0.01, 2])
  double leg_compression_max = 0.10;   ///< leg spring travel in compression (unit: m, range [0, 0.5])
  double leg_extension_max = 0.01;     ///< leg spring travel past its rest length (unit: m, range [0, 0.1])
  double hip_rest_deg = 0.0;           ///< rest angle of the hip spring between the legs (unit: degree, range [-90, 90])
  // The 2D literature's model options (docs/validation.md). Their defaults keep the 3D body of the
  // paper bit for bit.
  bool planar = false;                 ///< motion in the sagittal plane only: no sideways motion, roll or yaw
  bool point_masses = false;           ///< every part's mass is a point mass, and the leg springs are locked rigid
  double leg_mass_position = 0.5;      ///< point_masses: each leg's mass sits this fraction of the leg length below the hip (b / l) (range [0, 1])
  double point_inertia = 1e-6;         ///< point_masses: each part's inertia about its own centre (unit: kg m^2, range [1e-09, 1])
  bool ignore_scuffing = false;        ///< the swing foot passes through the incline until it has passed the stance foot
  // A bisecting hip spring (Wisse, Schwab and van der Helm 2004): it holds the torso at the legs'
  // mean angle, so that the torso's pitch acts on the legs' common pitch. Off by default.
  double torso_spring_stiffness = 0.0; ///< torque per radian of the torso away from the legs' bisector (unit: N m rad^-1, range [0, 1000])
  double torso_spring_damping = 0.0;   ///< (unit: N m s rad^-1, range [0, 100])
  double torso_height = 0.0;           ///< the torso box's centre above the hip axis, along the torso (unit: m, range [-0.5, 0.5])
  /// Wide feet: each foot a capsule of radius r_foot lying along the hip axis, this far between its
  /// cap centres, so that it rocks fore and aft like the sphere but stands on a line sideways.
  /// Why: a body on sphere feet has no sideways base in single support and flight, and every 3D
  /// runner so far fell over sideways (docs/search.md, "Why no runner in 3D"). 0: sphere feet.
  double foot_width = 0.0;             ///< wide feet: a foot's length along the hip axis between its cap centres (unit: m, range [0, 1]; 0: spheres)
  bool operator==(const BodyDef&) const = default;
};

/// The fitness functions of the paper, chosen by name in files.
struct FitnessDef {
  FitnessFunction function = FitnessFunction::kWalking;  ///< walking | running | cycle | certified_steps | staged
  double epsilon = 0.1;                ///< eq. 1's eps: rewards stability before the first step (range [0, 1000])
  double froude_target = 0.5;          ///< eq. 2's Fr0 (running) (range [0, 100])
  double roll_floor = 1e-3;            ///< avg_roll below this is taken as this (unit: rad, range [1e-09, 1])
  double hip_floor = 1e-3;             ///< avg_hip below this is taken as this (unit: m, range [1e-09, 1])
  double froude_floor = 1e-3;          ///< |Fr - Fr0| below this is taken as this (range [1e-09, 1])
  double cycle_scale = 0.02;           ///< cycle: the return error at which the reward is ln 2 (range [1e-06, 10])
  double certified_scale = 0.02;       ///< certified_steps, staged: the return error at which a step counts half (range [1e-06, 10])
  TargetGait target_gait = TargetGait::kAny;  ///< any | walk | run: whose class steps count (fitness, certification)
  /// staged: the Froude number from which a class step earns its whole reward; below it the reward
  /// falls in proportion (FroudeShare), so a stable shuffle in place is worth less than a stable
  /// walk at this speed. 0: every speed alike (the staged fitness as before the key existed).
  double staged_froude_min = 0.0;      ///< staged: Froude number of the whole reward (range [0, 10]; 0: off)
  /// staged: how steeply the share falls below staged_froude_min, min(1, Fr / F)^k: at k = 2 a
  /// shuffle at a tenth of F earns a hundredth of its steps' reward rather than a tenth.
  double staged_froude_power = 1.0;    ///< staged: the exponent k of the Froude share (range [1, 8]; 1: proportional)
  /// staged: the Froude number above which eq. 1 stops paying for speed: eq. 1 is multiplied by
  /// min(1, sqrt(F / Fr)) (FroudeCeilingShare), so the distance it counts is at most what a body
  /// at Froude F covers in the same life. Why: where the slope and the launch are free, searches
  /// end on skips and hops down steep slopes whose distance wins eq. 1 before any walker has a
  /// cycle (docs/benchmarks.md, "Softer contacts in the paper setting"). 0: off.
  double staged_froude_max = 0.0;      ///< staged: Froude number above which eq. 1 stops paying for speed (range [0, 10]; 0: off)
  /// staged: a body whose staged reward is above 0 lives again at half world.time_step and keeps
  /// the smaller of the two lives' rewards (StagedBonus, sim/evaluation.hpp), so that a cycle of the
  /// step grid, gone at half the step, earns eq. 1 alone. Why: most walkers certified at 1 ms in
  /// Table I's world are such cycles (docs/benchmarks.md, sessions 22 and 23).
  bool staged_half_step = false;       ///< staged: the reward of the worse of two lives, at the step and at half of it
  bool operator==(const FitnessDef&) const = default;
};

/// How the search treats one gene: it evolves within [min, max], or it is fixed at `fixed`.
struct GeneBounds {
  double min = 0.0;                    ///< lower bound of the search (gene's unit; within its physical limits)
  double max = 0.0;                    ///< upper bound of the search (>= min)
  bool evolve = true;
  double fixed = 0.0;                  ///< the value when evolve is false (then min <= fixed <= max)

  /// The same setting: the same range and whether it evolves, and the same fixed value where it is
  /// used. NOTE: `fixed` of an evolving gene is unused and not written to files, so it is not compared.
  bool operator==(const GeneBounds& o) const {
    return min == o.min && max == o.max && evolve == o.evolve && (evolve || fixed == o.fixed);
  }
};

/// MAP-Elites (evo/map_elites.hpp, docs/map_elites.md): a grid over two descriptors, and iso+line
/// variation. The rules that tie fields together (min below max, two different descriptors, at most
/// 1000000 cells) are evo's ValidateForMapElites.
struct MapElitesDef {
  /// The first axis, one of: froude, or a gait descriptor (docs/gaits.md).
  ArchiveDescriptor descriptor_x = ArchiveDescriptor::kDutyFactorLeft;  ///< froude | duty_factor_left | duty_factor_right | flight_fraction | flight_strides | double_support_fraction | step_length | step_frequency | stride_variation | foot_slip | slip_ratio | feet_to_leg | inter_leg_amplitude | swing_ratio | leg_compression_max | spring_energy_share
  double x_min = 0.0;                  ///< lower edge of the first axis (descriptor's unit, range [-1000000000, 1000000000])
  double x_max = 1.0;                  ///< upper edge of the first axis (descriptor's unit, range [-1000000000, 1000000000])
  int x_bins = 20;                     ///< cells along the first axis (range [1, 1000])
  /// The second axis, as the first.
  ArchiveDescriptor descriptor_y = ArchiveDescriptor::kFroude;  ///< froude | duty_factor_left | duty_factor_right | flight_fraction | flight_strides | double_support_fraction | step_length | step_frequency | stride_variation | foot_slip | slip_ratio | feet_to_leg | inter_leg_amplitude | swing_ratio | leg_compression_max | spring_energy_share
  double y_min = 0.0;                  ///< lower edge of the second axis (descriptor's unit, range [-1000000000, 1000000000])
  double y_max = 1.0;                  ///< upper edge of the second axis (descriptor's unit, range [-1000000000, 1000000000])
  int y_bins = 20;                     ///< cells along the second axis (range [1, 1000])
  int initial_batches = 4;             ///< batches drawn at random before variation starts (range [1, 1000000])
  double sigma_iso = 0.01;             ///< iso+line: isotropic spread in normalised gene space (range [0, 1])
  double sigma_line = 0.2;             ///< iso+line: spread along the line between the parents (range [0, 10])
  bool operator==(const MapElitesDef&) const = default;
};

/// The search of Section IV, Table II.
struct EvolutionDef {
  SearchAlgorithm algorithm = SearchAlgorithm::kGa;  ///< ga | cmaes | map_elites | portfolio
  int population = 256;                ///< P (range [4, 100000]; the GA also needs a multiple of 4; CMA-ES ignores it)
  int generations = 100;               ///< G (range [1, 1000000])
  double crossover_rate = 0.7;         ///< p_c, per gene (range [0, 1])
  double mutation_rate = 0.25;         ///< p_m, per gene (range [0, 1])
  double mutation_amount = 0.10;       ///< M: a mutation moves a gene by +-M of its value (range [0, 1])
  MutationScale mutation_scale = MutationScale::kValue;  ///< value | range | mixed
  double target_fitness = 0.0;         ///< stop once reached (range [0, 1e+300]; 0: never)
  int target_steps = 0;                ///< stop once reached (range [0, 1000000]; 0: never)
  /// The evaluation budget: stop after the generation that brings the bodies judged (individual ids
  /// given, survivors and duplicates included, as the paper's 256 x 100) to at least this many. A
  /// generation is never cut short, so a run may pass the budget by less than one generation
  /// (docs/search.md).
  int max_evaluations = 0;             ///< stop once this many bodies were judged (range [0, 1000000000]; 0: never)
  double wall_time_limit = 0.0;        ///< stop after this long (unit: s, range [0, 1000000000]; 0: never)
  std::uint64_t seed = 1;              ///< run seed (range [0, 2^64)); --seed overrides
  // CMA-ES (evo/cmaes.hpp, docs/search.md); the GA ignores these. Distances are in the normalised
  // space, where every evolving gene's range is [0, 1].
  double cmaes_sigma0 = 0.3;           ///< initial step size, a fraction of each gene's range (range [1e-06, 1])
  int cmaes_population = 0;            ///< lambda of the first run (range [0, 100000]; 0: 4 + floor(3 ln n))
  CmaesRestarts cmaes_restarts = CmaesRestarts::kBipop;  ///< none | ipop | bipop
  double cmaes_tol_fun = 1e-12;        ///< a run stops when its recent fitness spans less (range [0, 1e+300])
  double cmaes_tol_x = 1e-12;          ///< a run stops when its steps are below this times sigma0 (range [0, 1])
  int cmaes_max_iter = 0;              ///< a run stops after this many generations (range [0, 1000000]; 0: 100 + 50 (n + 3)^2 / sqrt(lambda))
  /// The portfolio (docs/search.md, "The portfolio: CMA-ES, then the GA"): CMA-ES with the cmaes_
  /// keys until this many bodies were judged (or its restarts are spent), then the GA with the GA's
  /// keys (population, restarts) for the rest of the budget, its generations counted from its start.
  int portfolio_cmaes_bodies = 4096;   ///< bodies CMA-ES judges before the GA takes over (range [1, 1000000000])
  /// Launch refinement (docs/search.md, "Refining the launch"): a body that fell after touching
  /// down with foot A at least twice gets its launch genes (r_ini, p_ini, theta_ini, v_ini, omega_ini,
  /// those that evolve) optimised by BOBYQA (NLopt) to lower the return error of its first strides;
  /// the refined genome replaces it when it scores a higher fitness.
  bool refine_launch = false;          ///< refine the launch of bodies that take a few steps (default off)
  int refine_evaluations = 30;         ///< the optimiser's budget of short simulations per body (range [4, 10000])
  /// Of a batch's qualifying bodies only the refine_top fittest are refined (ties: the earlier in the
  /// population), so that the refinement's cost is a few bodies a generation, not every faller.
  int refine_top = 0;                  ///< bodies refined per batch (range [0, 1000000]; 0: every qualifying body)
  /// GA restarts (docs/search.md, "GA restarts"): when the best fitness of the GA's current
  /// population line has not risen by 1% for this many generations and none of its bodies has lived
  /// to the timer, the next generation is drawn afresh, uniformly within the ranges; the champion
  /// (the run's best ever) is kept by the run, not re-inserted. CMA-ES and MAP-Elites ignore it.
  int restart_stall = 0;               ///< generations without a rise before a GA restart (range [0, 1000000]; 0: never)
  /// With restart_stall, a line with a body alive at the timer is restarted too once this many
  /// generations pass without a 1% rise, unless a body of it took 20 class steps on a life that
  /// repeats at period 1 or 2: a line can hold an irregular walker that lives to the timer on no
  /// cycle and never improves (docs/search.md, "GA restarts").
  int restart_stall_timer = 0;         ///< generations without a rise before restarting a line that reached the timer (range [0, 1000000]; 0: never)
  /// GA islands (docs/search.md, "GA islands"): the population is K independent GAs of P/K bodies
  /// each (slots [k P/K, (k + 1) P/K) are island k), with no migration; with restart_stall each
  /// island is its own line and restarts alone, so a line that creeps towards a walker keeps its
  /// island while the others draw afresh. The GA only; 1 is the paper's single population.
  int islands = 1;                     ///< independent sub-populations of the GA (range [1, 64]; P/K a multiple of 4)
  /// The certified champion (docs/search.md, "The certified champion"): when a stop rule ends the
  /// run, up to this many distinct bodies, the run's best ever and then the last generation's by
  /// fitness, each with at least 20 class steps, are certified by the gait analysis (pdw analyze
  /// without robustness), and the fittest certified one becomes the champion; none certified
  /// leaves the champion the fittest ever.
  int certify_top = 0;                 ///< bodies certified at the end (range [0, 1000]; 0: none, the champion is the fittest)
  /// The hall of walkers (docs/search.md, "The hall of walkers"): with N > 0 the run keeps, from
  /// every generation, the N distinct bodies with at least 20 class steps whose lives come closest
  /// to repeating (the smaller section return error at period 1 or 2, Evaluation::limit_cycle), in
  /// the checkpoint; certify_top's candidates are then the fittest ever, the hall (closest first)
  /// and the last generation's by fitness, and the first certified is the champion.
  int certify_hall = 0;                ///< walkers kept for certification (range [0, 1000]; 0: none, the last generation only)
  /// Stop on a certified gait (docs/search.md, "Stopping on a certified gait"): after each
  /// generation, its new body (not a survivor or duplicate) with at least 20 class steps whose life
  /// repeats at period 1 or 2 within simulation.limit_cycle_tolerance, the closest to repeating, is
  /// certified by the gait analysis; certified, it becomes the champion and the run stops
  /// (stop_reason "certified"). Needs certify_top (the same analysis). One analysis a generation at
  /// most, none in a generation with no such body, and none in one that another stop rule ends
  /// (certify_top's final certification then runs as without the option).
  bool stop_certified = false;         ///< end the run at its first certified gait
  /// Certify at half the step too (docs/search.md, "the certificates at half the time step"): the
  /// stride map carries world.time_step, so an orbit found at it can be the step grid's; with this,
  /// a body is certified (certify_top, stop_certified) only when the analysis at half the step
  /// certifies it as well and the life there keeps to that orbit; that life is judged first, so a
  /// body refused by it costs no Newton search. At up to twice the certification's cost. Needs certify_top.
  bool certify_half_step = false;      ///< certify again at half world.time_step (a gait of the body, not of the grid)
  /// With certify_half_step: certify at half and a quarter of the step too, the half-step
  /// certificate asked again one halving down. Most cycles certified at 1 and 0.5 ms in Table I's
  /// world keep to no cycle at 0.25 ms (docs/benchmarks.md, session 23).
  bool certify_quarter_step = false;   ///< certify again at a quarter of world.time_step (needs certify_half_step)
  MapElitesDef map_elites;             ///< evolution.map_elites.*: the archive and its variation
  bool operator==(const EvolutionDef&) const = default;
};

/// evaluation.noise (docs/search.md, "Noise in evolution"): each body is judged over `samples`
/// lives with independent noise, as Vaughan and Harvey evolved walkers under internal and external
/// noise. Each kind is off at 0; samples 0 is the paper's noiseless evaluation, and then every
/// other key here is unused.
struct NoiseDef {
  int samples = 0;                     ///< K noisy lives per body (range [0, 1000]; 0: no noise)
  NoiseAggregate aggregate = NoiseAggregate::kMean;  ///< mean | min
  /// Build errors: every evolved gene off by a uniform error in +-build_error of its range, clamped
  /// to the range (the draw of pdw analyze's build_errors, sim/noise.hpp).
  double build_error = 0.0;            ///< fraction of each evolved gene's range (range [0, 1])
  /// Pushes: impulses of push_impulse on the torso at random times (a Poisson process of
  /// push_rate), each in a direction drawn uniformly in the incline's plane (along and across it).
  double push_impulse = 0.0;           ///< size of every push (unit: N s, range [0, 100])
  double push_rate = 0.0;              ///< mean pushes per second of life (unit: s^-1, range [0, 100])
  /// Slope variation: the incline drawn afresh at every step (touchdown), normal about world's
  /// slope with this standard deviation (the draw of pdw analyze's slope_noise, sim/noise.hpp).
  double slope_sigma_deg = 0.0;        ///< (unit: degree, range [0, 5])
  bool operator==(const NoiseDef&) const = default;
};

/// How a body is judged, beyond one life in the nominal world.
struct EvaluationDef {
  NoiseDef noise;                      ///< evaluation.noise.*
  bool operator==(const EvaluationDef&) const = default;
};

struct Config {
  std::string source;                  ///< the file it was read from (for messages; empty when built in code)
  std::map<std::string, int> lines;    ///< the line each key was read from ("world.slope_deg" -> 2), for messages
  /// evolution.base_genome: a genome file (JSON, core/genome.hpp), relative to the config's own
  /// folder, whose body is searched with a new launch: ParseConfig fixes every gene but the launch
  /// state and the incline (BaseGenomeFixes) at the file's values; what the config says of those
  /// (r_ini, p_ini, theta_ini, v_ini, omega_ini, slope) holds. The resolved path, for messages; like
  /// `source` it says where the fixed genes came from, not what the config is, so it is neither
  /// compared nor written (the genes section of the resolved config.yaml holds the values).
  std::string base_genome = "";
  WorldDef world;
  SimulationDef simulation;
  BodyDef body;
  FitnessDef fitness;
  EvolutionDef evolution;
  /// evaluation.*: written to a resolved config.yaml only when it is not the default, so the
  /// config files (and their hashes) of runs without noise stay as they were.
  EvaluationDef evaluation;
  std::array<GeneBounds, kGeneCount> genes;  ///< indexed by Gene

  /// The default config: Table I ranges, Table II rates, optional genes fixed (v_ini = 0,
  /// omega_ini = 0, slope = world.slope_deg).
  static Config Defaults();

  /// The same settings. NOTE: `source` and `lines` say where a config came from, not what it is,
  /// so a config and its resolved copy compare equal.
  bool operator==(const Config& o) const {
    return world == o.world && simulation == o.simulation && body == o.body && fitness == o.fitness &&
           evolution == o.evolution && evaluation == o.evaluation && genes == o.genes;
  }
};

/// True for the genes evolution.base_genome fixes: every gene but the launch state (r_ini, p_ini,
/// theta_ini, v_ini, omega_ini) and the incline (slope), the genes Section IV's versatility step
/// evolves with a body frozen.
bool BaseGenomeFixes(Gene gene);

/// Reads and validates a config file. Throws InputError naming the file, line, key and valid range.
/// A directory, a file over kMaxInputFileBytes (core/input_file.hpp), duplicate keys or more than one YAML document are
/// refused.
Config LoadConfig(const std::string& path);

/// Parses YAML text; `source` names it in messages. Runs Validate on the result.
Config ParseConfig(const std::string& yaml_text, const std::string& source);

/// Checks every field against its range (the same field list the parser reads) and the rules that
/// tie fields together (a gene's range within its physical limits, min <= max, a fixed gene's value
/// within its range), for configs built in code as much as for parsed ones. Throws InputError naming
/// the key, the value and what is allowed (and the file and line, for a parsed config). GA-only
/// rules live with the GA (evo/population.hpp: ValidateForGa).
void Validate(const Config& config);

/// Throws InputError "FILE:LINE: KEY: WHAT" for `key` of `config`, with the line it was read from
/// when the config was parsed (the nearest enclosing key's line otherwise).
[[noreturn]] void ThrowConfigError(const Config& config, const std::string& key, const std::string& what);

/// The resolved config (every default filled in) as YAML; ParseConfig(ToYaml(c)) == c. Runs
/// Validate first, so what pdw writes pdw can read.
std::string ToYaml(const Config& config);

}  // namespace pdw
