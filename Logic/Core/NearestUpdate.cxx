// SPDX-License-Identifier: AGPL-3.0-or-later
#include "NearestUpdate.h"

#include "NodeLocator.h"
#include "Parallel.h"

#include <algorithm>
#include <climits>
#include <utility>

namespace medialabc {
namespace {
constexpr int kBlock = 32; // points per block
} // namespace

void NearestAssignment::Clear()
{
  sitePosition_.clear();
  site_.clear();
  result_.clear();
}

const std::vector<int>& NearestAssignment::Assign(const std::vector<Vec3>& points, const std::vector<Vec3>& position,
                                                  const std::vector<int>& ids)
{
  if (ids.empty())
  {
    Clear();
    return result_ = std::vector<int>(points.size(), -1);
  }
  const NodeLocator all(position, ids);
  if (site_.size() != points.size())
    result_ = all.Nearest(points);
  else
  {
    // The sites by position (the smaller id where two coincide, as a fresh search would answer).
    std::vector<std::pair<Vec3, int>> now;
    now.reserve(ids.size());
    for (int g : ids)
      now.emplace_back(position[g], g);
    std::sort(now.begin(), now.end());
    now.erase(std::unique(now.begin(), now.end(), [](const auto& a, const auto& b) { return a.first == b.first; }),
              now.end());
    std::vector<int> renamed(sitePosition_.size(), -1); // earlier site -> the site now at its position
    std::vector<char> kept(position.size(), 0);
    for (std::size_t k = 0; k < sitePosition_.size(); ++k)
      if (const auto it = std::lower_bound(now.begin(), now.end(), std::make_pair(sitePosition_[k], INT_MIN));
          it != now.end() && it->first == sitePosition_[k])
        kept[renamed[k] = it->second] = 1;
    std::vector<int> fresh;
    for (int g : ids)
      if (!kept[g])
        fresh.push_back(g);
    const NodeLocator added(position, fresh);
    result_.resize(points.size());
    // In blocks of consecutive points (spatially sorted points make compact blocks): only the new
    // sites within a block's largest current distance of its box can be nearer to any of its points.
    // Many blocks have none near; the others compare them with each point.
    const int blocks = int((points.size() + kBlock - 1) / kBlock);
    ParallelFor(blocks, [&](int b) {
      const int begin = b * kBlock, end = std::min(int(points.size()), begin + kBlock);
      Vec3 lo{}, hi{};
      double reach2 = -1.0; // the largest squared distance to a kept site; < 0: no point keeps one
      for (int i = begin; i < end; ++i)
      {
        const int r = renamed[site_[i]];
        if (r < 0)
        {
          result_[i] = all.Nearest(points[i]);
          continue;
        }
        result_[i] = r;
        const Vec3 d = points[i] - position[r];
        if (reach2 < 0.0)
          lo = hi = points[i];
        for (int a = 0; a < 3; ++a)
          lo[a] = std::min(lo[a], points[i][a]), hi[a] = std::max(hi[a], points[i][a]);
        reach2 = std::max(reach2, Dot(d, d));
      }
      if (reach2 < 0.0)
        return;
      const std::vector<int> near = added.NearBox(lo, hi, reach2);
      if (near.empty())
        return;
      for (int i = begin; i < end; ++i)
      {
        const int r = renamed[site_[i]];
        if (r < 0)
          continue;
        // r was the nearest earlier site, so of those still here: only a new one can be nearer. Comparing
        // each with every new site near the block beats a search of the new sites' tree per point, even
        // for hundreds of them (a θ_max change on the benchmark phantom: 9 against 12 ms).
        const Vec3 d = points[i] - position[r];
        double best2 = Dot(d, d);
        for (int g : near) // (distance², id) order, as NodeLocator
          if (const Vec3 e = points[i] - position[g]; Dot(e, e) < best2 || (Dot(e, e) == best2 && g < result_[i]))
            best2 = Dot(e, e), result_[i] = g;
      }
    });
  }

  std::vector<int> slot(position.size(), -1);
  sitePosition_.clear();
  for (int g : ids)
  {
    slot[g] = int(sitePosition_.size());
    sitePosition_.push_back(position[g]);
  }
  site_.resize(points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
    site_[i] = slot[result_[i]];
  return result_;
}

} // namespace medialabc
