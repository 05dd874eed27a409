#pragma once
// The noise floor of a study's indices (docs/design.md section 17): with replicates, each point's
// output is a mean whose standard error SE = s / sqrt(R) comes from the replicate standard
// deviation s. An effect smaller than what that noise alone produces is flagged in the
// report. With SE_rms the root mean square of the points' SE:
//   Morris: an elementary effect of pure noise is N(0, 2 SE^2) / Delta, so mu_star below
//           2 sqrt(2) SE_rms / Delta (the 95 % level of |EE|) is noise;
//   Sobol:  independent noise of variance SE^2 adds SE^2 / V to every ST, so ST below
//           2 mean(SE^2) / V is noise (V: the variance of the outputs);
//   OAT:    the difference of two noisy points is N(0, 2 SE^2), so a range below
//           2 sqrt(2) SE_rms is noise.
// Without replicates (R = 1) the floor is unknown: NaN, and nothing is flagged.

#include <span>

namespace firetrack::sensitivity {

/// Root mean square of the standard errors s_i / sqrt(replicates) of the finite s_i; NaN
/// when there are none or replicates < 2.
double RmsStandardError(std::span<const double> replicate_std, int replicates);

double MorrisNoiseFloor(double rms_standard_error, double delta);
/// `output_variance`: the variance (ddof 0) of all the design's outputs.
double SobolNoiseFloor(double rms_standard_error, double output_variance);
double OatNoiseFloor(double rms_standard_error);

}  // namespace firetrack::sensitivity
