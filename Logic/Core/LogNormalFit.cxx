// SPDX-License-Identifier: AGPL-3.0-or-later
#include "LogNormalFit.h"

#include "Types.h"

#include <cmath>

namespace medialabc {

LogNormal FitLogNormal(const std::vector<double>& values)
{
  LogNormal fit;
  double sum = 0.0;
  for (double v : values)
    if (v > 0.0)
    {
      sum += std::log(v);
      ++fit.samples;
    }
  if (fit.samples < 2)
    throw Error("too few nodal angles (" + std::to_string(fit.samples) + ") to fit the log-normal distribution");
  fit.mu = sum / fit.samples;
  double ss = 0.0;
  for (double v : values)
    if (v > 0.0)
      ss += (std::log(v) - fit.mu) * (std::log(v) - fit.mu);
  fit.sigma = std::sqrt(ss / fit.samples);
  return fit;
}

double StandardNormalQuantile(double p)
{
  if (!(p > 0.0 && p < 1.0))
    throw Error("percentile must lie strictly between 0 and 100");
  double lo = -40.0, hi = 40.0;
  for (int i = 0; i < 200 && hi - lo > 1e-12; ++i)
  {
    const double mid = 0.5 * (lo + hi);
    (0.5 * std::erfc(-mid / std::sqrt(2.0)) < p ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

double LogNormalPercentile(const LogNormal& fit, double percentile)
{
  return std::exp(fit.mu + fit.sigma * StandardNormalQuantile(percentile / 100.0));
}

double LogNormalDensity(const LogNormal& fit, double x)
{
  if (x <= 0.0 || fit.sigma <= 0.0)
    return 0.0;
  const double z = (std::log(x) - fit.mu) / fit.sigma;
  return std::exp(-0.5 * z * z) / (x * fit.sigma * std::sqrt(2.0 * M_PI));
}

} // namespace medialabc
