// SPDX-License-Identifier: AGPL-3.0-or-later
#include "NearestUpdate.h"

#include "NodeLocator.h"
#include "Parallel.h"

#include <map>

namespace medialabc {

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
    std::map<Vec3, int> now;
    for (int g : ids)
      if (const auto [it, inserted] = now.emplace(position[g], g); !inserted && g < it->second)
        it->second = g;
    std::vector<int> renamed(sitePosition_.size(), -1); // earlier site -> the site now at its position
    std::vector<char> kept(position.size(), 0);
    for (std::size_t k = 0; k < sitePosition_.size(); ++k)
      if (const auto it = now.find(sitePosition_[k]); it != now.end())
        kept[renamed[k] = it->second] = 1;
    std::vector<int> fresh;
    for (int g : ids)
      if (!kept[g])
        fresh.push_back(g);
    const NodeLocator added(position, fresh);
    result_.resize(points.size());
    ParallelFor(int(points.size()), [&](int i) {
      const int r = renamed[site_[i]];
      if (r < 0)
        result_[i] = all.Nearest(points[i]);
      else // r was the nearest earlier site, so of those still here: only a new one can be nearer
      {
        const Vec3 d = points[i] - position[r];
        result_[i] = added.NearerThan(points[i], r, Dot(d, d));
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
