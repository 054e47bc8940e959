// SPDX-License-Identifier: AGPL-3.0-or-later
#include "Territories.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

namespace medialabc {

TerritoryIndex::TerritoryIndex(AxisForest forest, std::vector<double> nodeVolume, double lvVolume)
  : forest_(std::move(forest)), subtreeVolume_(std::move(nodeVolume)), lvVolume_(lvVolume)
{
  const int n = forest_.NodeCount();
  std::vector<int>& offset = childOffset_;
  std::vector<int>& child = child_;
  offset.assign(n + 1, 0);
  for (int p : forest_.parent)
    if (p >= 0)
      ++offset[p + 1];
  for (int i = 0; i < n; ++i)
    offset[i + 1] += offset[i];
  child.resize(offset[n]);
  std::vector<int> fill(offset.begin(), offset.end() - 1);
  for (int i = 0; i < n; ++i)
    if (forest_.parent[i] >= 0)
      child[fill[forest_.parent[i]]++] = i;

  // Iterative depth-first tour: enter on the way down, leave after the last descendant.
  enter_.assign(n, 0);
  leave_.assign(n, 0);
  std::vector<int> order;
  order.reserve(n);
  std::vector<std::pair<int, int>> stack; // (node, next child index)
  int clock = 0;
  for (int r = 0; r < n; ++r)
  {
    if (forest_.parent[r] >= 0)
      continue;
    stack.push_back({r, offset[r]});
    enter_[r] = clock++;
    order.push_back(r);
    while (!stack.empty())
    {
      auto& [v, next] = stack.back();
      if (next < offset[v + 1])
      {
        const int c = child[next++];
        enter_[c] = clock++;
        order.push_back(c);
        stack.push_back({c, offset[c]});
      }
      else
      {
        leave_[v] = clock;
        stack.pop_back();
      }
    }
  }
  depth_.assign(n, 0.0);
  for (int v : order)
    if (forest_.parent[v] >= 0)
      depth_[v] = depth_[forest_.parent[v]] + Distance(forest_.position[v], forest_.position[forest_.parent[v]]);
  for (auto it = order.rbegin(); it != order.rend(); ++it)
    if (forest_.parent[*it] >= 0)
      subtreeVolume_[forest_.parent[*it]] += subtreeVolume_[*it];

  std::vector<int> ids(n);
  std::iota(ids.begin(), ids.end(), 0);
  locator_ = std::make_unique<NodeLocator>(forest_.position, ids);
}

TerritoryIndex::~TerritoryIndex() = default;

AtRisk TerritoryIndex::Answer(const std::vector<int>& nodes) const
{
  AtRisk a;
  for (int v : nodes)
  {
    const bool covered = std::any_of(nodes.begin(), nodes.end(), [&](int u) { return u != v && Below(u, v); });
    if (!covered && std::find(a.nodes.begin(), a.nodes.end(), v) == a.nodes.end())
      a.nodes.push_back(v);
    if (std::find(a.segments.begin(), a.segments.end(), forest_.segment[v]) == a.segments.end())
      a.segments.push_back(forest_.segment[v]);
  }
  for (int v : a.nodes)
    a.volumeMm3 += subtreeVolume_[v];
  for (int s = 0; s < int(forest_.segmentEnd.size()); ++s)
    for (int v : a.nodes)
      if (Below(v, forest_.segmentEnd[s]))
      {
        a.downstreamSegments.push_back(s);
        break;
      }
  a.fraction = lvVolume_ > 0 ? a.volumeMm3 / lvVolume_ : 0.0;
  return a;
}

AtRisk TerritoryIndex::Query(const Vec3& p, double maxDistance) const
{
  RequireSaneCoordinates(p, "obstruction point");
  const std::vector<int> near = locator_->NearestK(p, 32);
  if (near.empty())
    throw Error("no medial axis to query");
  const int nearest = near[0];
  const double distance = std::max(0.0, Distance(p, forest_.position[nearest]) - forest_.radius[nearest]);
  if (distance > maxDistance)
  {
    std::ostringstream msg;
    msg.precision(3);
    msg << "obstruction point (" << p[0] << ", " << p[1] << ", " << p[2] << ") is " << distance
        << " mm from every artery (more than " << maxDistance << " mm)";
    throw Error(msg.str());
  }
  // Where a link (node to parent) of the near nodes is longer than its node's radius (sparse nodes, as
  // on a re-routed first part where the CDT's tets are taken), the point may lie on it while a node of
  // a sibling branch alongside is nearer than either of its ends: the distance to such a link counts,
  // and the obstruction is at its downstream node.
  int onLink = nearest;
  double linkDistance = Distance(p, forest_.position[nearest]);
  for (int v : near)
    if (const int u = forest_.parent[v]; u >= 0 && Distance(forest_.position[u], forest_.position[v]) > forest_.radius[v])
    {
      const Vec3 &a = forest_.position[u], &b = forest_.position[v], ab = b - a;
      const double t = std::clamp(Dot(p - a, ab) / Dot(ab, ab), 0.0, 1.0);
      if (const double d = Distance(p, a + t * ab); d < linkDistance && t > 0.0)
        linkDistance = d, onLink = v;
    }
  const double tie = linkDistance + 0.5 * forest_.radius[onLink];
  int node = onLink;
  for (int v : near)
    if (Distance(p, forest_.position[v]) <= tie && Below(v, onLink) && depth_[v] < depth_[node])
      node = v;
  // Up from the nearest node to the tie's, a branch point that the point lies past, on the daughter that
  // supplies the most myocardium (some link of its first part passes nearer the point than the branch
  // point itself, and nearer than the other daughters' do), ends the climb: the obstruction is on that
  // daughter (the downstream node of its nearest link), whichever daughter the nearest node was on, and
  // the other daughters are not at risk. Where the point lies beside or before the branch point, or
  // nearest a smaller daughter, the climb goes on through it and every daughter is at risk.
  for (int w = onLink;; w = forest_.parent[w])
  {
    if (const int on = PastBranchPoint(p, w); on >= 0)
    {
      node = on;
      break;
    }
    if (w == node)
      break;
  }
  AtRisk a = Answer({node});
  a.distanceMm = distance;
  a.bifurcation = ReportBifurcationLesion(*this, node, a.volumeMm3);
  return a;
}

int TerritoryIndex::PastBranchPoint(const Vec3& p, int b) const
{
  if (ChildCount(b) < 2)
    return -1;
  // Each daughter's chain from b, as far as the point is from b and one radius more, to its next branch point.
  const double reach = Distance(p, forest_.position[b]) + forest_.radius[b];
  double best = Distance(p, forest_.position[b]);
  int on = -1, onDaughter = -1, main = Child(b, 0);
  for (int k = 0; k < ChildCount(b); ++k)
  {
    const int c = Child(b, k);
    if (subtreeVolume_[c] > subtreeVolume_[main])
      main = c;
    double along = 0.0;
    for (int u = b, v = c;; u = v, v = Child(v, 0))
    {
      const Vec3 &a = forest_.position[u], ab = forest_.position[v] - a;
      const double length2 = Dot(ab, ab);
      const double t = length2 > 0.0 ? std::clamp(Dot(p - a, ab) / length2, 0.0, 1.0) : 1.0;
      if (const double d = Distance(p, a + t * ab); t > 0.0 && d < best)
        best = d, on = v, onDaughter = c;
      along += std::sqrt(length2);
      if (along >= reach || ChildCount(v) != 1)
        break;
    }
  }
  // Only onto the daughter that supplies the most myocardium: near the junction a side branch's first
  // nodes lie along the parent's axis (its merged lumen), so a point on the parent may lie nearest them.
  return onDaughter == main ? on : -1;
}

AtRisk TerritoryIndex::Union(const std::vector<AtRisk>& single) const
{
  std::vector<int> nodes;
  for (const AtRisk& a : single)
    nodes.insert(nodes.end(), a.nodes.begin(), a.nodes.end());
  return Answer(nodes);
}

std::vector<char> TerritoryIndex::AtRiskNodes(const AtRisk& risk) const
{
  std::vector<char> below(enter_.size(), 0);
  for (std::size_t n = 0; n < below.size(); ++n)
    for (int v : risk.nodes)
      if (Below(v, int(n)))
      {
        below[n] = 1;
        break;
      }
  return below;
}

AtRiskSummary TerritoryIndex::QueryAll(const std::vector<Vec3>& points, double maxDistance) const
{
  AtRiskSummary s;
  for (const Vec3& p : points)
    s.single.push_back(Query(p, maxDistance));
  s.all = Union(s.single);
  return s;
}

std::vector<int> TerritoryIndex::MarkAtRisk(const AtRisk& risk, const std::vector<int>& cellNode) const
{
  const std::vector<char> below = AtRiskNodes(risk);
  std::vector<int> marked(cellNode.size(), 0);
  for (std::size_t c = 0; c < cellNode.size(); ++c)
    marked[c] = cellNode[c] >= 0 && below[cellNode[c]] ? 1 : 0;
  return marked;
}

} // namespace medialabc
