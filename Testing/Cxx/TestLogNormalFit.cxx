// SPDX-License-Identifier: AGPL-3.0-or-later
// Appendix B: theta_max from the log-normal fit of nodal angles.
#include "LogNormalFit.h"
#include "Types.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace medialabc;

TEST(LogNormalFit, AppendixBPercentiles)
{
  const LogNormal fit{2.86, 0.78, 100};
  // The paper's figures, from its rounded mu and sigma.
  EXPECT_NEAR(LogNormalPercentile(fit, 90), 47.5, 0.2);
  EXPECT_NEAR(LogNormalPercentile(fit, 95), 63.1, 0.2);
  // The paper's 107.5 deg follows from z_0.99 rounded to 2.33; the exact quantile 2.3263 gives 107.18.
  EXPECT_NEAR(LogNormalPercentile(fit, 99), 107.5, 0.35);
  EXPECT_NEAR(LogNormalPercentile(fit, 99), std::exp(2.86 + 0.78 * 2.326348), 1e-3);
}

TEST(LogNormalFit, StandardNormalQuantiles)
{
  EXPECT_NEAR(StandardNormalQuantile(0.5), 0.0, 1e-9);
  EXPECT_NEAR(StandardNormalQuantile(0.95), 1.644854, 1e-6);
  EXPECT_NEAR(StandardNormalQuantile(0.975), 1.959964, 1e-6);
  EXPECT_NEAR(StandardNormalQuantile(0.01), -2.326348, 1e-6);
  EXPECT_THROW(StandardNormalQuantile(1.0), Error);
  EXPECT_THROW(StandardNormalQuantile(0.0), Error);
}

TEST(LogNormalFit, MaximumLikelihoodRecoversParameters)
{
  std::mt19937 rng(7);
  std::normal_distribution<double> normal(2.86, 0.78);
  std::vector<double> angles;
  for (int i = 0; i < 200000; ++i)
    angles.push_back(std::exp(normal(rng)));
  angles.push_back(0.0); // a perfectly straight node is left out of the fit
  const LogNormal fit = FitLogNormal(angles);
  EXPECT_EQ(fit.samples, 200000);
  EXPECT_NEAR(fit.mu, 2.86, 0.01);
  EXPECT_NEAR(fit.sigma, 0.78, 0.01);
}

TEST(LogNormalFit, TooFewAnglesIsAnError)
{
  EXPECT_THROW(FitLogNormal({0.0, 5.0}), Error);
}
