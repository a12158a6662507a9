#pragma once
// Every scalar field of a config, once, with its range and unit (STYLE 14). The parser, Validate,
// the writer (core/config.cpp) and the tests that check the docs and build configs at the edges of
// every range all walk this list, so a field cannot be read without being written to a run's
// config.yaml, nor have one range in the parser and another in Validate or the docs.
//
// A visitor has Section(name), EndSection(), Number(key, double&, Range, unit),
// Integer(key, int&, lo, hi), Unsigned64(key, uint64_t&), Bool(key, bool&), Choice(key, E&),
// where E is one of the enums of core/config.hpp (EnumNames gives its values), and Path(key,
// std::string&), a file named relative to the config (its checks are the parser's: it is read there). Sections nest: a
// Section inside a section (evolution.map_elites) ends with its own EndSection, and its keys are
// named by the whole path.

#include <cstdint>

#include "core/config.hpp"
#include "core/genes.hpp"

namespace pdw {

/// A closed interval of allowed values [lo, hi].
struct Range {
  double lo;
  double hi;
  constexpr bool Contains(double x) const { return x >= lo && x <= hi; }  // false for NaN
};

/// A gene's physical limits (gene table) as a range.
constexpr Range GeneLimits(Gene g) { return {Info(g).limit_lo, Info(g).limit_hi}; }

/// Calls the visitor for each scalar field of `c`, section by section, in file order. The genes
/// section (a mapping per gene) is not a scalar field: core/config.cpp reads and writes it.
template <typename Visitor>
void VisitConfigFields(Config& c, Visitor& v) {
  v.Section("world");
  // NOTE: world.slope_deg's range is the slope gene's limits, so a world's incline is always one
  // the slope gene can hold (the gene follows it when it does not evolve).
  v.Number("slope_deg", c.world.slope_deg, GeneLimits(Gene::slope), "degree");
  // NOTE: gravity has a floor well above zero: the Froude number divides by it, and a config with
  // g = 1e-300 made it infinite (JSON null) and its run unreadable.
  v.Number("gravity", c.world.gravity, {0.1, 30.0}, "m s^-2");
  v.Number("friction", c.world.friction, {1e-3, 10.0}, "");
  v.Number("contact_stiffness", c.world.contact_stiffness, {1e3, 1e8}, "N m^-1");
  v.Number("contact_damping", c.world.contact_damping, {0.0, 1e6}, "N s m^-1");
  v.Number("time_step", c.world.time_step, {1e-5, 0.01}, "s");
  v.Bool("feet", c.world.feet);
  v.EndSection();

  v.Section("simulation");
  v.Number("max_time", c.simulation.max_time, {0.01, 3600.0}, "s");
  v.Number("record_fps", c.simulation.record_fps, {1.0, 1000.0}, "s^-1");
  v.Number("touch_min_time", c.simulation.touch_min_time, {0.0, 1.0}, "s");
  v.Number("touch_force_fraction", c.simulation.touch_force_fraction, {0.0, 1.0}, "");
  v.Number("lift_clearance", c.simulation.lift_clearance, {0.0, 0.1}, "m");
  v.Number("pass_margin", c.simulation.pass_margin, {0.0, 0.5}, "m");
  v.Number("speed_limit", c.simulation.speed_limit, {0.01, 1e4}, "m s^-1");
  v.Number("stall_speed", c.simulation.stall_speed, {0.0, 10.0}, "m s^-1");
  v.Number("stall_time", c.simulation.stall_time, {0.0, 3600.0}, "s");
  v.Number("limit_cycle_tolerance", c.simulation.limit_cycle_tolerance, {0.0, 10.0}, "");
  v.EndSection();

  v.Section("body");
  v.Number("arm_length_fraction", c.body.arm_length_fraction, {0.0, 1.0}, "");
  v.Number("arm_mass_fraction", c.body.arm_mass_fraction, {0.0, 2.0}, "");
  v.Number("arm_radius_fraction", c.body.arm_radius_fraction, {0.01, 2.0}, "");
  v.Number("leg_compression_max", c.body.leg_compression_max, {0.0, 0.5}, "m");
  v.Number("leg_extension_max", c.body.leg_extension_max, {0.0, 0.1}, "m");
  v.Number("hip_rest_deg", c.body.hip_rest_deg, {-90.0, 90.0}, "degree");
  v.Bool("planar", c.body.planar);
  v.Bool("point_masses", c.body.point_masses);
  v.Number("leg_mass_position", c.body.leg_mass_position, {0.0, 1.0}, "");
  // NOTE: the floor is not 0: ODE needs a positive-definite inertia for every body.
  v.Number("point_inertia", c.body.point_inertia, {1e-9, 1.0}, "kg m^2");
  v.Bool("ignore_scuffing", c.body.ignore_scuffing);
  v.Number("torso_spring_stiffness", c.body.torso_spring_stiffness, {0.0, 1000.0}, "N m rad^-1");
  v.Number("torso_spring_damping", c.body.torso_spring_damping, {0.0, 100.0}, "N m s rad^-1");
  v.Number("torso_height", c.body.torso_height, {-0.5, 0.5}, "m");
  v.Number("foot_width", c.body.foot_width, {0.0, 1.0}, "m");
  v.EndSection();

  // NOTE: the floors keep eq. 1 and eq. 2 finite: with every floor >= 1e-9 and the distance and
  // lifetime bounded by speed_limit and max_time, the product cannot overflow a double.
  v.Section("fitness");
  v.Choice("function", c.fitness.function);
  v.Number("epsilon", c.fitness.epsilon, {0.0, 1e3}, "");
  v.Number("froude_target", c.fitness.froude_target, {0.0, 100.0}, "");
  v.Number("roll_floor", c.fitness.roll_floor, {1e-9, 1.0}, "rad");
  v.Number("hip_floor", c.fitness.hip_floor, {1e-9, 1.0}, "m");
  v.Number("froude_floor", c.fitness.froude_floor, {1e-9, 1.0}, "");
  v.Number("cycle_scale", c.fitness.cycle_scale, {1e-6, 10.0}, "");
  v.Number("certified_scale", c.fitness.certified_scale, {1e-6, 10.0}, "");
  v.Choice("target_gait", c.fitness.target_gait);
  v.Number("staged_froude_min", c.fitness.staged_froude_min, {0.0, 10.0}, "");
  v.Number("staged_froude_power", c.fitness.staged_froude_power, {1.0, 8.0}, "");
  v.Number("staged_froude_max", c.fitness.staged_froude_max, {0.0, 10.0}, "");
  v.Bool("staged_half_step", c.fitness.staged_half_step);
  v.EndSection();

  v.Section("evolution");
  v.Choice("algorithm", c.evolution.algorithm);
  v.Integer("population", c.evolution.population, 4, 100000);
  v.Integer("generations", c.evolution.generations, 1, 1000000);
  v.Number("crossover_rate", c.evolution.crossover_rate, {0.0, 1.0}, "");
  v.Number("mutation_rate", c.evolution.mutation_rate, {0.0, 1.0}, "");
  v.Number("mutation_amount", c.evolution.mutation_amount, {0.0, 1.0}, "");
  v.Choice("mutation_scale", c.evolution.mutation_scale);
  v.Number("target_fitness", c.evolution.target_fitness, {0.0, 1e300}, "");
  v.Integer("target_steps", c.evolution.target_steps, 0, 1000000);
  v.Integer("max_evaluations", c.evolution.max_evaluations, 0, 1000000000);
  v.Number("wall_time_limit", c.evolution.wall_time_limit, {0.0, 1e9}, "s");
  v.Unsigned64("seed", c.evolution.seed);
  // NOTE: a Path is applied where it is read (ParseConfig fixes the genome file's body genes) and
  // is not written back: the resolved config.yaml holds those genes as fixed values, bit for bit,
  // so a run never depends on the file again (core/config.hpp, Config::base_genome).
  v.Path("base_genome", c.base_genome);
  // NOTE: CMA-ES's keys are flat (cmaes_...) rather than a nested mapping: the field list has one
  // level of sections, and the GA's keys above keep their place in every run's config.yaml.
  v.Number("cmaes_sigma0", c.evolution.cmaes_sigma0, {1e-6, 1.0}, "");
  v.Integer("cmaes_population", c.evolution.cmaes_population, 0, 100000);
  v.Choice("cmaes_restarts", c.evolution.cmaes_restarts);
  v.Number("cmaes_tol_fun", c.evolution.cmaes_tol_fun, {0.0, 1e300}, "");
  v.Number("cmaes_tol_x", c.evolution.cmaes_tol_x, {0.0, 1.0}, "");
  v.Integer("cmaes_max_iter", c.evolution.cmaes_max_iter, 0, 1000000);
  v.Integer("portfolio_cmaes_bodies", c.evolution.portfolio_cmaes_bodies, 1, 1000000000);
  v.Bool("refine_launch", c.evolution.refine_launch);
  v.Integer("refine_evaluations", c.evolution.refine_evaluations, 4, 10000);
  v.Integer("refine_top", c.evolution.refine_top, 0, 1000000);
  v.Integer("restart_stall", c.evolution.restart_stall, 0, 1000000);
  v.Integer("restart_stall_timer", c.evolution.restart_stall_timer, 0, 1000000);
  v.Integer("islands", c.evolution.islands, 1, 64);
  v.Integer("certify_top", c.evolution.certify_top, 0, 1000);
  v.Integer("certify_hall", c.evolution.certify_hall, 0, 1000);
  v.Bool("stop_certified", c.evolution.stop_certified);
  v.Bool("certify_half_step", c.evolution.certify_half_step);
  v.Bool("certify_quarter_step", c.evolution.certify_quarter_step);
  {
    MapElitesDef& m = c.evolution.map_elites;
    // NOTE: an axis's edges take any finite value a descriptor may have; whether min < max is
    // ValidateForMapElites' (evo/map_elites.hpp), since a field alone cannot say.
    constexpr Range kEdge{-1e9, 1e9};
    v.Section("map_elites");
    v.Choice("descriptor_x", m.descriptor_x);
    v.Number("x_min", m.x_min, kEdge, "");
    v.Number("x_max", m.x_max, kEdge, "");
    v.Integer("x_bins", m.x_bins, 1, 1000);
    v.Choice("descriptor_y", m.descriptor_y);
    v.Number("y_min", m.y_min, kEdge, "");
    v.Number("y_max", m.y_max, kEdge, "");
    v.Integer("y_bins", m.y_bins, 1, 1000);
    v.Integer("initial_batches", m.initial_batches, 1, 1000000);
    v.Number("sigma_iso", m.sigma_iso, {0.0, 1.0}, "");
    v.Number("sigma_line", m.sigma_line, {0.0, 10.0}, "");
    v.EndSection();
  }
  v.EndSection();

  // NOTE: after evolution, and written only when it is not the default (core/config.cpp, ToYaml),
  // so a resolved config.yaml without noise is byte for byte as before the section existed.
  v.Section("evaluation");
  {
    NoiseDef& n = c.evaluation.noise;
    v.Section("noise");
    v.Integer("samples", n.samples, 0, 1000);
    v.Choice("aggregate", n.aggregate);
    v.Number("build_error", n.build_error, {0.0, 1.0}, "");
    v.Number("push_impulse", n.push_impulse, {0.0, 100.0}, "N s");
    v.Number("push_rate", n.push_rate, {0.0, 100.0}, "s^-1");
    v.Number("slope_sigma_deg", n.slope_sigma_deg, {0.0, 5.0}, "degree");
    v.EndSection();
  }
  v.EndSection();
}

}  // namespace pdw
