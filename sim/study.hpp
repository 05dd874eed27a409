#pragma once
// The simulation side of a sensitivity study (docs/design.md section 17): every point (a row of
// parameter values) becomes one job per dynamics variant, scenario and replicate on the
// batch seam; its outputs are the metrics averaged over scenarios and replicates, with the
// replicate standard deviation. The samplers and estimators (sensitivity/) see the
// simulation only through EvaluateRows.

#include <cstddef>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/gains.hpp"
#include "exec/executor.hpp"
#include "sim/airframe.hpp"
#include "sim/job.hpp"
#include "sim/metrics.hpp"
#include "sim/model_kinds.hpp"
#include "sim/run_context.hpp"
#include "sim/scenario.hpp"

namespace firetrack::sim {

/// The metrics a study can ask for: the scalar numbers of metrics.json that do not depend
/// on the machine (not wall_time_s), in metrics.json's names.
const std::vector<std::string>& StudyMetricNames();

/// An output renamed: a study file naming `former` is refused naming `now`, and a checkpoint
/// written under `former` is refused on --resume (its values are in `former`'s unit).
struct RenamedStudyOutput {
  const char* former;
  const char* now;
  const char* why;  // said in both refusals
};
/// max_tilt_rad -> max_tilt_deg (metrics.json's name and unit).
const std::vector<RenamedStudyOutput>& RenamedStudyOutputs();

/// The values an output can take, [lo, hi] (infinite ends: no bound); NaN aside, which a
/// failed run gives.
using StudyOutputDomain = std::pair<double, double>;

/// Whether a metric needs physical energy (energy_remaining_physical, soc-based ones).
bool StudyMetricNeedsPhysical(std::string_view name);

/// The metric `name` of `metrics`; throws std::invalid_argument for a name StudyMetricNames
/// does not list.
double StudyMetric(const RunMetrics& metrics, std::string_view name);

/// A parameter path a study varies: "gains.c5" / "gains.e2" (a gene), "scenario.KEY" or
/// "airframe.KEY" (sim/parameter_paths.hpp, the part after the prefix).
bool IsGainsPath(std::string_view path);
/// The gene index (0..19 in c1..c10, e1..e10 order) of "gains.cN" / "gains.eN", N in 1..10;
/// -1 for any other text.
int GainsPathGene(std::string_view path);

/// How a study flies one variant of its base point.
struct StudyVariant {
  Dynamics dynamics = Dynamics::kKinematic;
  EnergyModel energy = EnergyModel::kIdealised;  // kPhysical needs kRigidBody
  std::string label;                             // suffix of the output names when a study has several ("kinematic")
};

/// What a study runs at every point.
struct StudyBase {
  std::vector<Scenario> scenarios;     // with the study's fleet size and steps applied
  std::vector<Airframe> airframes;     // one per scenario (rigid-body variants fly it)
  core::Gains gains;
  std::vector<StudyVariant> variants;  // >= 1
  int replicates = 1;                  // runs per scenario and point; replicate r > 0 jitters the launch
  std::vector<std::string> parameters; // the paths a row's values set, in column order
  std::vector<std::string> metrics;    // StudyMetricNames entries
};

/// The numbers of one evaluated point: per output (variant-major: variant 0's metrics, then
/// variant 1's) the mean over scenarios and replicates, and the replicate standard deviation
/// (ddof 1, over the R per-replicate scenario means; NaN with one replicate). A run that
/// stopped with a core::RunError makes its outputs NaN.
struct PointOutputs {
  std::vector<double> mean;
  std::vector<double> std;
  int failed_runs = 0;
};

/// Output names of `base`: metric names, with "_" + variant label when there are several
/// variants.
std::vector<std::string> StudyOutputNames(const StudyBase& base);

/// The domain of each output of `base`, in StudyOutputNames' order: [0, 1] for coverages,
/// energies remaining and fractions, [0, inf] for sizes, counts, tilts and powers drawn, any
/// value for unsteady_power_w (a difference).
std::vector<StudyOutputDomain> StudyOutputDomains(const StudyBase& base);

/// Runs per point: variants x scenarios x replicates.
std::size_t StudyJobsPerPoint(const StudyBase& base);

/// Checks that `row` (one value per parameter; NaN keeps the base value) keeps every scenario
/// and airframe of `base` valid (the checks between keys); throws std::invalid_argument
/// naming the check otherwise, so a study can refuse a design before any run.
void CheckStudyRow(const StudyBase& base, const std::vector<double>& row);

/// Runs study rows on an executor. Fire histories of the base scenarios are built once;
/// a row that sets a key the fire depends on (sim::AffectsFireHistory) flies fires built
/// for it, once per distinct set of such values in a call.
class StudyEvaluator {
 public:
  /// Checks the base (scenarios, an airframe per scenario, variants, paths, metrics) and
  /// builds the base fire histories. Throws std::invalid_argument for a base it cannot run.
  explicit StudyEvaluator(StudyBase base);

  std::vector<std::string> OutputNames() const { return StudyOutputNames(base_); }
  std::size_t jobs_per_point() const { return StudyJobsPerPoint(base_); }

  /// Every row's outputs, by index; `progress` sees the runs of this call.
  std::vector<PointOutputs> EvaluateRows(const std::vector<std::vector<double>>& rows, exec::Executor& executor,
                                         const exec::ProgressFunction& progress = {}) const;

  const StudyBase& base() const { return base_; }

 private:
  StudyBase base_;
  RunContext context_;  // the base scenarios and airframes
};

}  // namespace firetrack::sim
