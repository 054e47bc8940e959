// SPDX-License-Identifier: AGPL-3.0-or-later
// Appendix B: the log-normal maximum-likelihood fit of nodal angles and its percentiles.
#pragma once

#include <vector>

namespace medialabc {

struct LogNormal
{
  double mu = 0.0;    // mean of ln(angle in degrees)
  double sigma = 0.0; // MLE standard deviation of ln(angle) (divides by n, not n-1)
  int samples = 0;
};

/// MLE over the strictly positive values (ln 0 is undefined; a perfectly straight node says nothing
/// about bumps). Throws Error when fewer than two positive values remain.
LogNormal FitLogNormal(const std::vector<double>& values);

/// Inverse of the standard normal CDF, by bisection on erfc to 1e-12. 0 < p < 1.
double StandardNormalQuantile(double p);

/// The value below which `percentile` % of the fitted distribution lies: exp(mu + sigma z_p).
double LogNormalPercentile(const LogNormal& fit, double percentile);

/// Density of the fitted distribution at x > 0 (for the Fig. B1 curve).
double LogNormalDensity(const LogNormal& fit, double x);

} // namespace medialabc
