// SPDX-License-Identifier: AGPL-3.0-or-later
// Stage `query` (Fig. 20): the myocardium at risk downstream of obstruction points.
// All arteries' medial axes form one forest with global node ids; per-node territory volumes and
// their subtree sums are precomputed, so a query is a nearest-node search plus O(1) per obstruction.
#pragma once

#include "BifurcationLesion.h"
#include "NodeLocator.h"
#include "Types.h"

#include <memory>

namespace medialabc {

/// The medial axes of all arteries as flat arrays over global node ids.
struct AxisForest
{
  std::vector<Vec3> position;
  std::vector<double> radius;
  std::vector<int> parent;     // global id, -1 at a root
  std::vector<int> segment;    // global SegmentId (a junction: the segment it ends)
  std::vector<int> artery;     // 0-based artery
  std::vector<int> localNode;  // NodeId within its artery
  std::vector<int> segmentEnd; // per global segment: its distal node
  int NodeCount() const { return int(position.size()); }
};

struct AtRisk
{
  std::vector<int> nodes;              // the obstructions' nodes (for the union: those not below another)
  std::vector<int> segments;           // each obstruction's own segment
  std::vector<int> downstreamSegments; // segments whose distal end lies at or below an obstruction
  double volumeMm3 = 0.0;
  double fraction = 0.0;               // of the LV volume
  double distanceMm = 0.0;             // from the point to the nearest artery wall (single queries)
  BifurcationLesion bifurcation;       // single queries: the branch points next to it
};

/// Stage `query` over several obstruction points: what every caller reports.
struct AtRiskSummary
{
  std::vector<AtRisk> single; // per point, in the order given
  AtRisk all;                 // their union
};

class TerritoryIndex
{
public:
  /// `nodeVolume[g]`: LV volume assigned to global node g (mm^3); `lvVolume` the LV's total.
  TerritoryIndex(AxisForest forest, std::vector<double> nodeVolume, double lvVolume);
  ~TerritoryIndex();

  /// The obstruction at p: its nearest axis node and everything distal to it; where a link (node to
  /// parent) longer than its node's radius passes nearer than every near node, that link's downstream
  /// node (sparse nodes, as on a re-routed continuation, beside a sibling branch's dense ones). Where
  /// nodes upstream of it on its own path are nearly as near (within half its radius), the most proximal
  /// of them is taken, so moving the point downstream along a branch never puts more at risk; but not up
  /// through a branch point the point lies past on the daughter that supplies the most myocardium (its
  /// first links pass nearest the point, whichever daughter the nearest node is on): only that daughter
  /// is at risk then. A side branch's first nodes lie along the parent's axis near the junction, so a
  /// point nearest them climbs through the branch point as before. Throws Error when p is more than
  /// `maxDistance` mm from every artery wall (distance to the nearest node less its radius).
  AtRisk Query(const Vec3& p, double maxDistance = 5.0) const;
  /// The union of several obstructions' subtrees.
  AtRisk Union(const std::vector<AtRisk>& single) const;
  /// Query of every point, then their Union. Throws as Query does, on the first point too far away.
  AtRiskSummary QueryAll(const std::vector<Vec3>& points, double maxDistance = 5.0) const;
  /// The marking of cells at risk: per cell (LV tet, LV or artery surface triangle) whose territory is
  /// global node `cellNode[c]` (-1: none), 1 when that node is at or below one of `risk`'s nodes, else 0.
  std::vector<int> MarkAtRisk(const AtRisk& risk, const std::vector<int>& cellNode) const;
  /// Whether node n lies in the subtree of node root (root included). O(1).
  bool Below(int root, int n) const { return enter_[root] <= enter_[n] && enter_[n] < leave_[root]; }
  /// Per forest node: 1 when it is one of `risk`'s nodes or lies below one. O(nodes x obstructions), so that
  /// marking cells at risk costs O(1) per cell.
  std::vector<char> AtRiskNodes(const AtRisk& risk) const;

  const AxisForest& Forest() const { return forest_; }
  double SubtreeVolume(int node) const { return subtreeVolume_[node]; }
  int ChildCount(int node) const { return childOffset_[node + 1] - childOffset_[node]; }
  int Child(int node, int k) const { return child_[childOffset_[node] + k]; }
  /// Path length from the node's root along the axis, mm.
  double Depth(int node) const { return depth_[node]; }
  double LVVolume() const { return lvVolume_; }

private:
  AtRisk Answer(const std::vector<int>& nodes) const;
  /// Where node b is a branch point and p lies past it on the daughter that supplies the most myocardium
  /// (a link of that daughter's first part, as far along as p is from b and one radius more, passes
  /// nearer p than b and the other daughters' do), the downstream node of the nearest such link; else -1.
  int PastBranchPoint(const Vec3& p, int b) const;

  AxisForest forest_;
  std::vector<double> subtreeVolume_;
  std::vector<int> childOffset_, child_; // children of node n: child_[childOffset_[n] .. childOffset_[n + 1])
  std::vector<int> enter_, leave_; // Euler-tour interval of each node's subtree
  std::vector<double> depth_;      // path length from the root, mm
  double lvVolume_;
  std::unique_ptr<NodeLocator> locator_;
};

} // namespace medialabc
