#include "report/reproduction_report.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "core/param_table.hpp"
#include "config/experiment_schema.hpp"
#include "report/paper_results.hpp"

namespace firetrack::report {

namespace {

std::string Fmt(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}
std::string Pct(double fraction) { return Fmt("%.1f %%", 100.0 * fraction); }
// A percentage with its spread over replicates (sample standard deviation, in points) when
// there is more than one.
std::string PctSd(double fraction, double sd, int replicates) {
  if (replicates < 2) return Pct(fraction);
  return Fmt("%.1f", 100.0 * fraction) + " ± " + Fmt("%.2f %%", 100.0 * sd);
}
std::string Frac(double v) { return Fmt("%.4f", v); }

struct Report {
  const config::ExperimentConfig& e;
  const EvolutionFacts& evo;
  const sim::ReproductionSummary& s;
  const ReproductionTimes& t;
  std::ostringstream md;
};

void Header(Report& r) {
  const config::ExperimentConfig& e = r.e;
  r.md << "# Reproduction of \"Multi Objective UAV Network Deployment for Dynamic Fire Coverage\"\n\n"
       << "Written by `firetrack reproduce` (experiment `" << e.name << "`, NSGA-II seed " << e.optimizer.nsga2.seed
       << ", population " << e.optimizer.nsga2.population << ", " << e.optimizer.generations << " generations, "
       << r.evo.evaluations << " evaluations of " << r.s.train_count << " training scenarios each; " << e.uav_count
       << " UAVs, " << e.steps << " steps of " << e.dt_s << " s; kinematic dynamics, Table I energy).\n\n";
  if (!e.optimizer.initial_gains.empty()) {
    r.md << "Initial population: "
         << static_cast<std::size_t>(e.optimizer.nsga2.population) - config::InitialCount(e.optimizer)
         << " random individuals drawn from the seed, plus the gains";
    for (const std::string& g : e.optimizer.initial_gains) r.md << " `" << g << "`";
    if (!e.optimizer.initial_field_scales.empty()) {
      r.md << ", each also with c1..c8 scaled by";
      for (const double scale : e.optimizer.initial_field_scales) r.md << " " << core::FormatNumber(scale);
    }
    r.md << " (a warm start; the paper does not say how its population began, see docs/optimizer.md).\n\n";
  }
  r.md << "Time: training fires " << Fmt("%.1f", r.t.training_fires_s) << " s, evolution "
       << Fmt("%.1f", r.t.evolution_s) << " s, all fires " << Fmt("%.1f", r.t.all_fires_s) << " s, " << r.t.runs
       << " runs (" << r.t.rigid_body_runs << " of them rigid body) in one batch " << Fmt("%.1f", r.t.runs_s)
       << " s, figures " << Fmt("%.1f", r.t.figures_s) << " s; total " << Fmt("%.1f", r.t.total_s) << " s.\n\n";
  if (r.s.replicates > 1) {
    r.md << "Every kinematic FC and RE below is the mean over " << r.s.replicates
         << " launch-jitter replicates (replicate 0 the unjittered launch, the others each launch position moved "
            "by a Normal(0, 1 m) draw per axis; `--replicates`) with its sample standard deviation in points; the "
            "figures show replicate 0"
         << (r.s.rigid_body ? (r.s.rigid_replicates > 1 ? std::string("; so are the rigid-body ones (") +
                                                             std::to_string(r.s.rigid_replicates) +
                                                             " replicates, `--rigid-body-replicates`)"
                                                       : std::string("; the rigid-body runs fly replicate 0 only "
                                                                     "(`--rigid-body-replicates`)"))
                            : std::string(""))
         << ".\n\n";
  }
  r.md << "## Balanced solution\n\n"
       << "The front of the last generation has " << r.evo.front_size << " members; the balanced one (FC >= 0.99 "
       << "with the highest RE, else the highest FC) has mean training FC " << Frac(r.evo.balanced_coverage)
       << " and RE " << Frac(r.evo.balanced_energy) << " (the paper picked (1, " << kPaper.balanced_energy
       << ")). Its gains are in `balanced.yaml`; the front is below.\n\n"
       << "![front](evolve/front.png)\n\n";
}

// The training or the testing table; `paper` holds the paper's rows when our layout is its.
void ScenarioTable(Report& r, const std::string& title, std::size_t from, std::size_t to,
                   const PaperScenarioResult* paper) {
  r.md << "## " << title << "\n\n"
       << "| scenario | paper FC | paper RE | our FC | our RE | our mean FC | our points covered |\n"
       << "|---|---|---|---|---|---|---|\n";
  for (std::size_t i = from; i < to; ++i) {
    const sim::RunFigures& f = r.s.main.nearest[i];
    r.md << "| " << r.s.scenarios[i] << " | " << (paper ? Pct(paper[i - from].coverage) : "-") << " | "
         << (paper ? Pct(paper[i - from].energy_remaining) : "-") << " | "
         << (f.failure.empty() ? PctSd(f.coverage_final, f.coverage_final_sd, f.replicates) : "failed") << " | "
         << PctSd(f.energy_remaining, f.energy_remaining_sd, f.replicates) << " | "
         << PctSd(f.coverage_mean, f.coverage_mean_sd, f.replicates) << " | "
         << PctSd(f.coverage_points_final, f.coverage_points_final_sd, f.replicates) << " |\n";
  }
  r.md << "\n";
}

void FleetTables(Report& r) {
  const sim::ReproductionSummary& s = r.s;
  const std::size_t n = s.scenarios.size();
  const bool paper_layout = s.train_count == kPaper.train.size() && n == kPaper.train.size() + kPaper.test.size();
  ScenarioTable(r, "Training scenarios, " + std::to_string(s.main.uav_count) + " UAVs", 0, s.train_count,
                paper_layout ? kPaper.train.data() : nullptr);
  ScenarioTable(r, "Testing scenarios, " + std::to_string(s.main.uav_count) + " UAVs", s.train_count, n,
                paper_layout ? kPaper.test.data() : nullptr);
  r.md << "## Reduced fleet, " << s.ablation.uav_count << " UAVs, all scenarios\n\n"
       << "| scenario | our FC | our RE | our mean FC |\n|---|---|---|---|\n";
  for (std::size_t i = 0; i < n; ++i) {
    const sim::RunFigures& f = s.ablation.nearest[i];
    r.md << "| " << s.scenarios[i] << " | " << PctSd(f.coverage_final, f.coverage_final_sd, f.replicates) << " | "
         << PctSd(f.energy_remaining, f.energy_remaining_sd, f.replicates) << " | "
         << PctSd(f.coverage_mean, f.coverage_mean_sd, f.replicates) << " |\n";
  }
  r.md << "| **mean** | **" << PctSd(s.ablation.fc_nearest, s.ablation.fc_nearest_sd, s.replicates)
       << "** (paper: about " << Pct(kPaper.ablation_coverage) << ") | **"
       << PctSd(s.ablation.re_nearest, s.ablation.re_nearest_sd, s.replicates) << "** (paper: "
       << Pct(kPaper.ablation_energy) << ") | |\n\n";
  r.md << "## Boundary target: nearest points (paper) against the centroid of the associated points\n\n"
       << "| scenario | FC nearest, " << s.main.uav_count << " | FC centroid, " << s.main.uav_count << " | FC nearest, "
       << s.ablation.uav_count << " | FC centroid, " << s.ablation.uav_count << " | FC hand-tuned, " << s.main.uav_count
       << " |\n|---|---|---|---|---|---|\n";
  for (std::size_t i = 0; i < n; ++i) {
    const auto fc = [](const sim::RunFigures& f) { return PctSd(f.coverage_final, f.coverage_final_sd, f.replicates); };
    r.md << "| " << s.scenarios[i] << " | " << fc(s.main.nearest[i]) << " | " << fc(s.main.centroid[i]) << " | "
         << fc(s.ablation.nearest[i]) << " | " << fc(s.ablation.centroid[i]) << " | " << fc(s.main.hand_tuned[i])
         << " |\n";
  }
  r.md << "| **mean** | **" << PctSd(s.main.fc_nearest, s.main.fc_nearest_sd, s.replicates) << "** | **"
       << PctSd(s.main.fc_centroid, s.main.fc_centroid_sd, s.replicates) << "** | **"
       << PctSd(s.ablation.fc_nearest, s.ablation.fc_nearest_sd, s.replicates) << "** | **"
       << PctSd(s.ablation.fc_centroid, s.ablation.fc_centroid_sd, s.replicates) << "** | |\n\n";
}

void Discussion(Report& r) {
  const sim::ReproductionSummary& s = r.s;
  const config::ExperimentConfig& e = r.e;
  r.md << "## Discussion of the differences\n\n"
       << "- **Remaining energy cannot match.** With Table I's constants every step costs at least "
       << Fmt("%.2f", s.cheapest_step_j) << " J, so after " << e.steps << " steps no UAV can keep more than "
       << Pct(s.re_bound) << " of its " << Fmt("%.0f", s.initial_energy_j) << " J. Our RE is "
       << Pct(s.main.re_nearest) << " on average with " << s.main.uav_count << " UAVs, at that bound, while the paper "
       << "reports " << Pct(kPaper.MinEnergy()) << " to " << Pct(kPaper.MaxEnergy())
       << ": those figures cannot come from Table I as "
          "printed (a shorter charged time, a per-minute reading of \"J/t\", or another energy model would be needed; "
          "the paper does not say). Table I also makes hovering (138.24 J) dearer than flying level (109.44 J), so a "
          "UAV saves energy by moving; only climbs (164.16 J) are worth avoiding.\n"
       << "- **The energy objective is nearly flat**, so NSGA-II in effect optimises coverage alone: every "
          "individual that flies level all the time scores the same RE, and the front spans only "
       << Fmt("%.4f", r.evo.front_energy_span) << " in RE. The rigid-body section below pays for the same flights "
       << "physically.\n"
       << "- **Coverage.** The paper reports " << Pct(kPaper.train[0].coverage) << " on all its scenarios; ours is "
       << Pct(s.main.fc_nearest) << " on average with " << s.main.uav_count << " UAVs (the tables above). The paper "
       << "does not publish its scenarios' wind directions, speeds, spread rates or ignition patterns, nor its "
          "boundary weighting in detail, so our scenarios (documented in docs/configuration.md) are stand-ins; FC "
          "here is weighted by the accumulated fire influence, which favours the old edges of the fire over its head "
          "(the unweighted share of points covered is given beside it).\n"
       << "- **Reduced fleet.** With " << s.ablation.uav_count << " UAVs the same gains cover "
       << Pct(s.ablation.fc_nearest) << " at the last step (mean over the run " << Pct(s.ablation.coverage_mean_nearest)
       << "), against the paper's about " << Pct(kPaper.ablation_coverage) << "; RE is " << Pct(s.ablation.re_nearest)
       << " against " << Pct(kPaper.ablation_energy) << ", for the reason above.\n"
       << "- **Nearest points against centroid.** Acting on the centroid of a UAV's associated points (a Lloyd "
          "step) instead of its " << s.boundary_points << " nearest points gives " << Pct(s.main.fc_centroid)
       << " against " << Pct(s.main.fc_nearest) << " with " << s.main.uav_count << " UAVs and "
       << Pct(s.ablation.fc_centroid) << " against " << Pct(s.ablation.fc_nearest) << " with " << s.ablation.uav_count
       << " (mean over the run: " << Pct(s.ablation.coverage_mean_centroid) << " against "
       << Pct(s.ablation.coverage_mean_nearest) << "). The gains were evolved for the nearest-point rule.\n"
       << "- **Optimiser.** We use pagmo's NSGA-II with the paper's population, generations, crossover and mutation "
          "rates; the distribution indices (eta_c " << e.optimizer.nsga2.eta_c << ", eta_m " << e.optimizer.nsga2.eta_m
       << ") and the seed are ours, as the paper gives none"
       << (e.optimizer.initial_gains.empty()
               ? std::string(".")
               : std::string("; so is the warm start of the initial population (docs/optimizer.md lists every "
                             "seed tried with and without it, and says what the balanced solution then is)."))
       << "\n\n";
}

void RigidTable(Report& r, const sim::FleetSummary& f) {
  r.md << "### " << f.uav_count << " UAVs\n\n"
       << "| scenario | wind [m/s] | FC kinematic | FC rigid body | RE kinematic, Table I | RE rigid body, Table I "
          "| RE rigid body, physical | power, Table I on the rigid path [W] | power, physical [W] | physical, first "
       << Fmt("%.0f", r.s.first_minute_s) << " s [W] | mean speed [m/s] | tracking error [m/s] | crashed |\n"
       << "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (std::size_t i = 0; i < f.rigid.size(); ++i) {
    const sim::RigidBodyRow& row = f.rigid[i];
    if (!row.failure.empty()) {
      r.md << "| " << r.s.scenarios[i] << " | failed: " << row.failure << " |||||||||||\n";
      continue;
    }
    r.md << "| " << r.s.scenarios[i] << " | " << Fmt("%.1f", row.wind_mps) << " | " << Pct(row.coverage_kinematic)
         << " | " << Pct(row.coverage_rigid) << " | " << Pct(row.energy_kinematic) << " | "
         << Pct(row.energy_rigid_idealised) << " | " << Pct(row.energy_rigid_physical) << " | "
         << Fmt("%.1f", row.power_idealised_w) << " | " << Fmt("%.1f", row.power_physical_w) << " | "
         << Fmt("%.1f", row.power_first_minute_w) << " | " << Fmt("%.2f", row.mean_speed_mps) << " | "
         << Fmt("%.2f", row.tracking_error_mps) << " | " << row.crashed << " |\n";
  }
  r.md << "\n";
}

void PhysicsIntro(Report& r) {
  const sim::ReproductionSummary& s = r.s;
  const sim::CalibrationSettings& c = s.calibration;
  r.md << "## Rigid-body flight: idealised against physical energy\n\n"
       << "The balanced gains flown again under rigid-body dynamics (airframe `" << s.airframe << "`, "
       << s.physics_hz << " Hz physics, the scenario's wind on the UAVs), each flight paid for twice: by the "
       << "batteries (rotor power sampled at " << Fmt("%.0f", s.power_sample_hz)
       << " Hz, docs/design.md section 9) and, on the same path, by Table I's per-step rule. The airframe's calibration "
          "targets are Table I's constants: hover "
       << Fmt("%.2f", c.hover_target_w) << " W, climb at " << Fmt("%.2f", c.climb_rate_mps) << " m/s "
       << Fmt("%.2f", c.climb_target_w) << " W, level flight at " << Fmt("%.0f", c.level_speed_mps) << " m/s "
       << Fmt("%.2f", c.level_target_w) << " W; its steady-flight power model gives " << Fmt("%.2f", s.steady_hover_w)
       << ", " << Fmt("%.2f", s.steady_climb_w) << " and " << Fmt("%.2f", s.steady_level_w)
       << " W. The kinematic columns repeat the tables above. Power is per UAV, averaged over the run; \"first "
       << Fmt("%.0f", s.first_minute_s) << " s\" covers the climb from the launch altitude to the fleet's working "
       << "altitude.\n\n";
}

void PhysicsFindings(Report& r) {
  const sim::ReproductionSummary& s = r.s;
  const sim::RigidBodyFindings& f = s.findings;
  const std::string minute = Fmt("%.0f", s.first_minute_s);
  r.md << "**Where and why they differ** (" << s.main.uav_count << " UAVs, means over the " << f.runs
       << " scenarios):\n\n"
       << "- **Table I on a rigid-body path.** The rule charges " << Fmt("%.2f", s.altitude_step_j)
       << " J for any step whose altitude changed by more than 1 mm. A kinematic UAV holds its altitude exactly, "
          "so on kinematic paths the rule charges " << Fmt("%.1f", f.power_kinematic_idealised_w)
       << " W; a rigid body never holds it to a millimetre, so on the same gains' rigid-body paths nearly every step "
          "counts as a climb and the rule charges " << Fmt("%.1f", f.power_idealised_w)
       << " W, leaving almost nothing: Table I's classification is an artefact of idealised motion.\n"
       << "- **Translational lift makes motion cheaper than hovering.** The batteries pay "
       << Fmt("%.1f", f.power_physical_w) << " W on average, between the level-flight and hover calibration points; "
       << "the UAVs fly at " << Fmt("%.2f", f.speed_mps) << " m/s on average, where steady level flight of this "
       << "airframe costs " << Fmt("%.1f", f.steady_at_speed_w) << " W against " << Fmt("%.1f", s.steady_hover_w)
       << " W hovering. What the batteries pay above the steady value is the manoeuvring below.\n"
       << "- **Wind on the UAVs.** Holding station in wind is forward flight through the air: the windiest scenario ("
       << s.scenarios[f.windiest] << ", " << Fmt("%.1f", s.main.rigid[f.windiest].wind_mps) << " m/s) draws "
       << Fmt("%.1f", s.main.rigid[f.windiest].power_physical_w) << " W per UAV, the calmest ("
       << s.scenarios[f.calmest] << ", " << Fmt("%.1f", s.main.rigid[f.calmest].wind_mps) << " m/s) "
       << Fmt("%.1f", s.main.rigid[f.calmest].power_physical_w) << " W. Table I does not see the wind at all.\n"
       << "- **Climbs.** In the first " << minute << " s the fleet climbs from the launch altitude and spreads out, "
       << "and the batteries pay " << Fmt("%.1f", f.power_first_minute_w) << " W per UAV; Table I's climb step costs "
       << Fmt("%.2f", s.altitude_step_j) << " J whatever the climb rate, while rotor power grows with it (T V_n).\n"
       << "- **Controller activity.** Every acceleration the cascade commands to follow the potential field is thrust "
          "above the weight and is paid for by the batteries; the mean tracking errors in the tables show how busy "
          "the controller is. Table I charges a step the same however it was flown.\n"
       << "- **Coverage.** The rigid bodies lag their setpoints, so they fly other paths than the kinematic points: "
          "final FC differs by at most " << Pct(s.main.max_fc_gap) << " with " << s.main.uav_count << " UAVs and "
       << Pct(s.ablation.max_fc_gap) << " with " << s.ablation.uav_count
       << ", where a thin fleet makes the last step's coverage sensitive to where each UAV happens to be.\n\n";
}

// The balanced gains' chatter, and the main fleet's rigid-body runs in both field modes.
void ChatterSection(Report& r) {
  const sim::FleetSummary& f = r.s.main;
  const sim::RigidMeans& p = f.rigid_means;
  r.md << "## The field's chatter: `paper` against `smooth`\n\n"
       << "The paper's potential field is a relay at its equilibrium (docs/model.md, \"Field modes\"). With the "
          "balanced gains and " << f.uav_count << " UAVs the kinematic runs' horizontal setpoint turns by more than "
          "90 degrees from one step to the next on "
       << Pct(f.reversal_nearest) << " of UAV-steps and is saturated at the speed limit on "
       << Pct(f.saturation_nearest) << ".";
  if (p.runs > 0) {
    r.md << " Flown as rigid bodies the fleet tilts " << Fmt("%.1f", p.tilt_p50_deg) << " / "
         << Fmt("%.1f", p.tilt_p90_deg) << " degrees (p50 / p90 of the step-end tilt) and draws "
         << Fmt("%.1f", p.power_w) << " W per UAV, " << Fmt("%.1f", p.unsteady_power_w)
         << " W of it unsteady: above the airframe's steady-flight power at the flown airspeed ("
         << Fmt("%.1f", p.steady_power_w) << " W).";
  }
  r.md << "\n\n";
  if (f.rigid_smooth.empty()) return;
  const sim::RigidMeans& m = f.rigid_smooth_means;
  r.md << "The same gains with `control.field_mode: smooth` (a continuous association, an implicit step and a "
          "filter; the same terms): reversals " << Pct(m.reversal) << ", saturation " << Pct(m.saturation)
       << ", tilt " << Fmt("%.1f", m.tilt_p50_deg) << " / " << Fmt("%.1f", m.tilt_p90_deg) << " degrees, "
       << Fmt("%.1f", m.power_w) << " W per UAV of which " << Fmt("%.1f", m.unsteady_power_w)
       << " W unsteady, FC " << Pct(m.coverage) << " against " << Pct(p.coverage) << ", physical RE "
       << Pct(m.energy_physical) << " against " << Pct(p.energy_physical) << ", " << m.crashed << " against "
       << p.crashed << " crashed UAVs (means over the scenarios):\n\n"
       << "| scenario | field | reversals | saturated | tilt p50 / p90 [deg] | power / steady / unsteady [W] | FC "
          "rigid body | RE physical | crashed |\n|---|---|---|---|---|---|---|---|---|\n";
  for (std::size_t i = 0; i < f.rigid.size(); ++i) {
    for (const auto& [row, name] : {std::pair{&f.rigid[i], "paper"}, std::pair{&f.rigid_smooth[i], "smooth"}}) {
      r.md << "| " << r.s.scenarios[i] << " | " << name << " | ";
      if (!row->failure.empty()) {
        r.md << "failed: " << row->failure << " |||||||\n";
        continue;
      }
      r.md << Pct(row->reversal) << " | " << Pct(row->saturation) << " | " << Fmt("%.1f", row->tilt_p50_deg) << " / "
           << Fmt("%.1f", row->tilt_p90_deg) << " | " << Fmt("%.1f", row->power_physical_w) << " / "
           << Fmt("%.1f", row->steady_power_w) << " / " << Fmt("%.1f", row->unsteady_power_w) << " | "
           << PctSd(row->coverage_rigid, row->coverage_rigid_sd, row->replicates) << " | "
           << PctSd(row->energy_rigid_physical, row->energy_rigid_physical_sd, row->replicates) << " | "
           << row->crashed << " |\n";
    }
  }
  r.md << "\n";
}

void PhysicsSection(Report& r) {
  PhysicsIntro(r);
  RigidTable(r, r.s.main);
  if (r.s.ablation.uav_count != r.s.main.uav_count) RigidTable(r, r.s.ablation);
  if (r.s.findings.runs > 0) PhysicsFindings(r);
  ChatterSection(r);
}

// The mean over the test scenarios of `field` of `fleet`'s balanced runs (NaN without test scenarios).
double TestMean(const sim::FleetSummary& fleet, const sim::ReproductionSummary& s, double sim::RunFigures::*field) {
  double sum = 0.0;
  for (std::size_t i = s.train_count; i < s.scenarios.size(); ++i) sum += fleet.nearest[i].*field;
  const std::size_t n = s.scenarios.size() - s.train_count;
  return n > 0 ? sum / static_cast<double>(n) : std::nan("");
}

void TransferRowLine(Report& r, const std::string& scenario, const std::string& gains, const char* flight,
                     const sim::RunFigures& kinematic, const sim::RigidBodyRow* rigid) {
  r.md << "| " << scenario << " | " << gains << " | " << flight << " | ";
  const std::string& failure = rigid ? rigid->failure : kinematic.failure;
  if (!failure.empty()) {
    r.md << "failed: " << failure << " |||||||\n";
    return;
  }
  if (rigid) {
    r.md << PctSd(rigid->coverage_rigid, rigid->coverage_rigid_sd, rigid->replicates) << " | - | - | "
         << Pct(rigid->energy_rigid_idealised) << " | "
         << PctSd(rigid->energy_rigid_physical, rigid->energy_rigid_physical_sd, rigid->replicates) << " | "
         << Fmt("%.1f", rigid->power_physical_w) << " | " << Fmt("%.1f", rigid->tilt_p90_deg) << " | " << rigid->crashed
         << " |\n";
    return;
  }
  r.md << PctSd(kinematic.coverage_final, kinematic.coverage_final_sd, kinematic.replicates) << " | "
       << PctSd(kinematic.coverage_mean, kinematic.coverage_mean_sd, kinematic.replicates) << " | "
       << PctSd(kinematic.coverage_points_final, kinematic.coverage_points_final_sd, kinematic.replicates) << " | "
       << PctSd(kinematic.energy_remaining, kinematic.energy_remaining_sd, kinematic.replicates) << " | - | - | - | - |\n";
}

// The transfer fires: how the tuned gains fare on fires they were not tuned for.
void TransferSection(Report& r) {
  const sim::ReproductionSummary& s = r.s;
  if (s.transfer.empty()) return;
  r.md << "## Transfer: the tuned gains on other fires\n\n"
       << "The gains tuned on the experiment's fires, flown at the nearest-point rule on fires they were not "
          "tuned for (the experiment's `transfer_scenarios`): by the " << s.main.uav_count
       << "-UAV fleet the balanced and the hand-tuned gains kinematically and the balanced gains as rigid bodies in "
          "the paper field and the smooth one; by the " << s.ablation.uav_count
       << "-UAV fleet the balanced gains kinematically. A FARSITE-grade fire (`fire.model: farsite`, "
          "docs/landscapes.md) spreads by Rothermel's rates over its landscape's fuels and slopes, its perimeter "
          "grown as Richards' ellipses, so its head runs with the wind and upslope while its back and flanks creep; "
          "where FC is weighted by fireline intensity it is the share of the boundary's intensity a UAV covers "
          "(docs/design.md section 22), and \"points covered\" is the unweighted share of boundary points.\n\n"
       << "| scenario | gains | flight | FC | mean FC | points covered | RE, Table I | RE, physical | power, physical "
          "[W] | tilt p90 [deg] | crashed |\n|---|---|---|---|---|---|---|---|---|---|---|\n";
  const double test_fc = TestMean(s.main, s, &sim::RunFigures::coverage_final);
  const double test_mean_fc = TestMean(s.main, s, &sim::RunFigures::coverage_mean);
  for (const sim::TransferRow& t : s.transfer) {
    const std::string name = t.scenario + (t.farsite ? (t.intensity_weighted ? " (FARSITE-grade, FC by intensity)"
                                                                             : " (FARSITE-grade, FC by cell)")
                                                     : "");
    const std::string uavs = ", " + std::to_string(s.main.uav_count) + " UAVs";
    TransferRowLine(r, name, "balanced" + uavs, "kinematic", t.balanced, nullptr);
    TransferRowLine(r, name, "hand-tuned" + uavs, "kinematic", t.hand_tuned, nullptr);
    if (s.ablation.uav_count != s.main.uav_count) {
      TransferRowLine(r, name, "balanced, " + std::to_string(s.ablation.uav_count) + " UAVs", "kinematic",
                      t.balanced_ablation, nullptr);
    }
    const char* fields[] = {"rigid body, paper field", "rigid body, smooth field"};
    for (std::size_t k = 0; k < t.rigid.size() && k < std::size(fields); ++k) {
      TransferRowLine(r, name, "balanced" + uavs, fields[k], t.balanced, &t.rigid[k]);
    }
  }
  r.md << "\n";
  if (std::isnan(test_fc)) return;
  for (const sim::TransferRow& t : s.transfer) {
    if (!t.balanced.failure.empty()) continue;
    r.md << "- **" << t.scenario << ".** By the last step the fire has burnt " << Fmt("%.0f", t.burnt_area_m2 / 1e4)
         << " ha and its boundary holds " << t.boundary_points << " points. With " << s.main.uav_count
         << " UAVs the balanced gains cover " << Pct(t.balanced.coverage_final)
         << " at the last step and " << Pct(t.balanced.coverage_mean) << " over the run, against "
         << Pct(test_fc) << " and " << Pct(test_mean_fc) << " on the test fires (means); the hand-tuned gains "
         << Pct(t.hand_tuned.coverage_final) << " and " << Pct(t.hand_tuned.coverage_mean) << ".";
    if (s.ablation.uav_count != s.main.uav_count && t.balanced_ablation.failure.empty()) {
      r.md << " With " << s.ablation.uav_count << " UAVs the balanced gains cover "
           << Pct(t.balanced_ablation.coverage_final) << " and " << Pct(t.balanced_ablation.coverage_mean)
           << ", against " << Pct(TestMean(s.ablation, s, &sim::RunFigures::coverage_final)) << " and "
           << Pct(TestMean(s.ablation, s, &sim::RunFigures::coverage_mean)) << " on the test fires.";
    }
    if (!t.rigid.empty() && t.rigid.front().failure.empty()) {
      const sim::RigidBodyRow& p = t.rigid.front();
      r.md << " As rigid bodies in the paper field they cover " << Pct(p.coverage_rigid) << " and keep "
           << Pct(p.energy_rigid_physical) << " of the batteries' energy (" << Fmt("%.1f", p.power_physical_w)
           << " W per UAV, tilt p90 " << Fmt("%.1f", p.tilt_p90_deg) << " degrees, " << p.crashed << " crashed)";
      if (t.rigid.size() > 1 && t.rigid[1].failure.empty()) {
        const sim::RigidBodyRow& m = t.rigid[1];
        r.md << "; in the smooth field " << Pct(m.coverage_rigid) << " and " << Pct(m.energy_rigid_physical) << " ("
             << Fmt("%.1f", m.power_physical_w) << " W, tilt p90 " << Fmt("%.1f", m.tilt_p90_deg) << " degrees, "
             << m.crashed << " crashed)";
      }
      r.md << ".";
    }
    r.md << "\n";
  }
  r.md << "\n";
}

// One scenario's figures.
void ScenarioFigures(Report& r, const std::string& name) {
  const sim::ReproductionSummary& s = r.s;
  r.md << "### " << name << "\n\n";
  for (int uavs : {s.main.uav_count, s.ablation.uav_count}) {
    r.md << "![" << FigureStem(name, uavs) << "](figures/" << FigureStem(name, uavs) << ".png)\n";
    if (s.ablation.uav_count == s.main.uav_count) break;
  }
  if (s.rigid_body) {
    const std::string stem = "energy-" + FigureStem(name, s.main.uav_count);
    r.md << "![" << stem << "](figures/" << stem << ".png)\n";
  }
  if (s.replays) {
    const std::string stem = "replay-" + FigureStem(name, s.main.uav_count);
    r.md << "\nWatch the " << s.main.uav_count << "-UAV run: [" << stem << ".html](figures/" << stem
         << ".html) (open it in a browser; docs/replay.md)\n";
    if (s.rigid_body) {
      const std::string compare = "compare-" + FigureStem(name, s.main.uav_count);
      r.md << "\nCompare it with its rigid-body flights, in the paper field and the smooth one, under one time "
              "cursor (kinematic against rigid body; paper against smooth field): ["
           << compare << ".html](figures/" << compare << ".html)\n";
    }
  }
  r.md << "\n";
}

void FiguresSection(Report& r) {
  const sim::ReproductionSummary& s = r.s;
  r.md << "## Figures\n\n";
  for (const std::string& name : s.scenarios) ScenarioFigures(r, name);
  for (const sim::TransferRow& t : s.transfer) ScenarioFigures(r, t.scenario);
  r.md << "All runs: `evaluation.csv`; the evolution: `evolve/generations.csv`, `evolve/front.csv`, "
          "`evolve/population.csv`"
       << (s.rigid_body ? "; the rigid-body runs: `evaluation-rigid-body.csv`" : "") << ".\n";
}

}  // namespace

std::string FigureStem(const std::string& scenario, int uav_count) {
  return scenario + "-" + std::to_string(uav_count) + "uav";
}

std::string ReproductionMarkdown(const config::ExperimentConfig& experiment, const EvolutionFacts& evolution,
                                 const sim::ReproductionSummary& summary, const ReproductionTimes& times) {
  Report r{experiment, evolution, summary, times, {}};
  Header(r);
  FleetTables(r);
  Discussion(r);
  if (summary.rigid_body) PhysicsSection(r);  // ends with the chatter section
  if (!summary.rigid_body) ChatterSection(r);
  TransferSection(r);
  FiguresSection(r);
  return r.md.str();
}

}  // namespace firetrack::report
