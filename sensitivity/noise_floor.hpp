#pragma once
// The noise floor of a study's indices (docs/design.md section 17): with replicates, each point's
// output is a mean whose standard error SE = s / sqrt(R) comes from the replicate standard
// deviation s. An effect smaller than what that noise alone produces is flagged in the
// report. With SE_rms the root mean square of the points' SE:
//   Morris: an elementary effect of pure noise is EE = (e_b - e_a) / Delta ~ N(0, s_EE^2),
//           s_EE = sqrt(2) SE_rms / Delta. mu_star is the mean of r such |EE| (a factor's r
//           effects lie in r trajectories, on distinct points, so they are independent);
//           |EE| is half-normal, mean s_EE sqrt(2/pi) and variance s_EE^2 (1 - 2/pi), so
//           mu_star of pure noise has mean s_EE sqrt(2/pi) and standard deviation
//           s_EE sqrt((1 - 2/pi) / r). The floor is that mean plus 2 of those deviations:
//             s_EE (sqrt(2/pi) + 2 sqrt((1 - 2/pi) / r)),
//           which noise alone stays below about 97 % of the time. It falls with r towards
//           s_EE sqrt(2/pi), not to 0: a mean of |EE| does not average out. (r = 1: 2.004
//           s_EE, the level of one |EE|; r = 10: 1.18 s_EE.)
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

/// The floor for mu_star over `trajectories` (r >= 1) elementary effects, above.
double MorrisNoiseFloor(double rms_standard_error, double delta, int trajectories);
/// `output_variance`: the variance (ddof 0) of all the design's outputs.
double SobolNoiseFloor(double rms_standard_error, double output_variance);
double OatNoiseFloor(double rms_standard_error);

}  // namespace firetrack::sensitivity
