// SPDX-License-Identifier: AGPL-3.0-or-later
// Stage `junction` (an addition to the paper): branch points at the true take-off of each side
// branch. Where a side branch leaves at an acute angle its lumen stays merged with the parent's
// for several millimetres; the medial axis follows the parent through that merged part and turns
// off at right angles where the lumens part, downstream of the true take-off. This stage continues
// the side branch's own axis, fitted past the parting, back to where it meets the parent's axis,
// moves the branch point there along the parent and re-routes the side branch's first part along
// that continuation.
#pragma once

#include "SurfaceQuery.h"
#include "Types.h"

#include <limits>
#include <vector>

namespace medialabc {

struct JunctionOptions
{
  double parentReachMm = 12.0; // how far up- and downstream of a branch point the parent's axis is followed
  double parentUpReachMm = 16.0; // ... but upstream, where a side branch's take-off is sought: the medial axis's
                                 // branch point of a side branch at 19 degrees lay 14 mm past its take-off
                                 // (past parentReachMm, not through a further branch point)
  double fitRadii = 3.0;       // the side branch's axis is fitted over this many of its radii past the parting
  double minFitMm = 2.0;       // ... and over at least this length
  double sideRadiusReachMm = 10.0; // a side branch's radius: the median over this length of its chain
  double sideReachMm = 25.0;       // how far down a side branch its parting (and the fit) is looked for
  double shortEndMm = 6.0;         // ... passing branch points whose other branches are ends shorter than this
  double continuationWidth = 0.6;  // a moved side branch this wide (x the continuation's median radius) or wider
                                   // has the continuation re-routed too
  double tangentFromRadii = 0.5;   // a side branch's direction is taken again from a quadratic fitted over this
  double tangentToRadii = 6.0;     // many to this many of its radii past the parting: its tangent at the parting
                                   // ... and, where its lobe stands out of the merged lumen (MergedLumenTrace.h),
                                   // from where that trace ends, the route following the lobe's centres
  double straightDegrees = 25.0; // a child labelled a side branch that goes on within this of the parent's direction,
  double turningDegrees = 35.0;  // while the one labelled its continuation turns off by more than this (chords
                                 // 2..8 radii up, 2..6 radii down), and no side branch moved: the turning one is
                                 // sought as a side branch
  double ownWidth = 0.7;            // of two daughters this wide (x the wider) or wider, one whose own axis goes on
  double ownStraightDegrees = 15.0; // within this of the parent's direction above the Y while the other's turns off by
  double ownMarginDegrees = 5.0;    // this much more continues the parent (where the medial branch point lies far down
                                    // a merged lumen, the axis there comes in toward the side branch)
  double detourDip = 0.85;  // parent nodes near the branch point (within detourZone x its radius plus the side
  double detourZone = 1.5;  // branch's) narrower than detourDip x the parent's median radius are a detour into the
                            // side branch's mouth, not the parent's axis: the take-off is not sought on them
  double detourOffRadii = 0.5; // ... and so are those farther than this many of the parent's median radii from
                               // the chord across that zone
  bool lookAhead = true; // a second thread asks the surface ahead, from the last branch point up (the same result)
};

/// One side branch whose start was moved.
struct JunctionMove
{
  int branchPoint = -1; // the node the side branch left from before
  int newBranchPoint = -1; // the parent's axis node it leaves from now
  int parting = -1;     // the side branch's first node whose lumen is apart from the parent's
  Vec3 takeOff{};       // where its fitted axis meets the parent's (mm)
};

struct PlacedJunctions
{
  Tree axis;                    // the tree with the side branches re-attached
  std::vector<Vec3> position;   // node positions (the re-routed nodes on the continuation)
  std::vector<double> radius;   // wall distance per node (re-measured for the re-routed nodes)
  std::vector<JunctionMove> moves;
};

/// For every branch point of `axis` (a node with a parent and two or more children), from the roots down: the child chain
/// whose first nodes are widest continues the parent (among those within 15 % of the widest, the one
/// that goes on most nearly in the parent's direction); but of two daughters within `ownWidth` of each other's
/// width (median radii), one whose own axis (fitted from 2 to 8 of its radii past where it parts from the
/// other) goes on within `ownStraightDegrees` of the parent's direction above the Y's apex (where the two
/// axes come closest) while the other turns off by `ownMarginDegrees` more continues it, and the other is
/// sought on the parent's axis down to the apex and on the straight one's own axis past its parting (not on
/// the medial axis between, which runs along the one turning off through the merged lumen). Each other
/// child chain is a side branch. Where
/// no side branch moved, one goes straight on (`straightDegrees`) and the continuation turns off
/// (`turningDegrees`), or the side branch is a stub reaching a further branch point within `minFitMm` (too
/// short to fit) or before it can be fitted past its parting (still in the parent's lumen) while the
/// continuation is an unbranched end, the widths misled: the continuation is sought as a side branch
/// instead, its parent's axis going down the other one.
/// Its parting is its first node where a ball of the side branch's radius (the median of its nodes'
/// wall distances over `sideRadiusReachMm`) is clear of the parent's inscribed ball; a line fitted (least squares) to its nodes over the next
/// `fitRadii` radii is followed back to its closest approach to the parent's axis, the take-off (the parent's axis
/// without its nodes near the branch point whose balls dip, `detourDip`, or that stand off the chord across
/// them, `detourOffRadii`: at wide angles it detours into the side branch's mouth, up to the medial axis's
/// branch point, which lies on the side branch's own axis).
/// A direction error moves the take-off along the parent by the parting's distance over the angle's
/// sine (millimetres per degree at acute angles): the side branch's line is then its tangent at the
/// parting of a quadratic fitted over `tangentFromRadii`..`tangentToRadii` of its radii past the parting,
/// where that meets the parent's lumen; and where the side branch's own axis can be traced back through
/// the merged lumen (TraceMergedSide), the tangent of the same fit at the trace's end. The
/// side branch then leaves from the parent's node nearest the take-off (where an earlier move re-routed
/// the parent's axis there, the nearest node of the new route upstream of the branch point, when the
/// take-off lies in its ball), and its nodes before the
/// parting are replaced by nodes of the CDT (node n is tet n) on the line from the take-off (straight,
/// then through the traced centres) to the parting, each placed on that line. A move is made only when every new node lies inside the
/// artery and no new link crosses its wall; otherwise the side branch stays as it was. A side branch
/// is followed (for its parting and fit) through branch points whose other branches are ends shorter
/// than `shortEndMm`; what hung from its replaced nodes or its parting hangs from the nearest node of the
/// new route or the parent's axis, or goes if it is an unbranched end whose leaf's ball meets that node's
/// ball (or its link would cross the wall); nodes a removal cut off from the root go too. Where the widest side branch moved
/// there is at least `continuationWidth` times as wide as the continuation (median radii) and has its
/// take-off at least the continuation's radius upstream of the branch point, the
/// continuation's axis ran through the merged lumen too, between the two daughters (it matters most in
/// a near-symmetric Y): it is re-routed the same way from where it parts from the side branch's new
/// route, its take-off sought on the parent upstream of (or at) the side branch's, within its radius of
/// it (where its line runs along the parent's axis, within 15 degrees, and so comes about as close to
/// many of its points, within a tenth of its radius: the one nearest the side branch's take-off); where its
/// line misses the parent there, the widths may have misled (the continuation a side branch leaving near the
/// branch point, the side branch the parent going on): its take-off is then sought down the side branch's
/// new route too, within its radius of the branch point.
/// O(branch points x (parent reach + chain length)) plus a walk through `tets` per new node. With
/// `lookAhead`, on two cores or more, a second thread takes the branch points from the last up, on its own
/// copy of the axis, while `surface` keeps its answers (SurfaceQuery::Memo): the pass from the roots finds
/// kept whatever it asks the same (most of it: a move changes the axis near its own branch point only), and
/// the wall and ray searches, most of the stage's time, are shared out. The result is the same without it.
PlacedJunctions PlaceJunctions(const Tree& axis, const std::vector<Vec3>& position, const std::vector<double>& radius,
                               const SurfaceQuery& surface, const TetMesh& tets, const JunctionOptions& options = {});

/// The side branch's axis near its parting as a line: a quadratic in arc length fitted (least squares)
/// to the chain's nodes from `from` to `to` mm past position[chain[part]], and its point and unit tangent
/// at the parting (arc 0), the tangent pointing back up the chain. False when fewer than six nodes lie
/// there. Used by PlaceJunctions for every side branch.
bool TangentAtParting(const std::vector<int>& chain, std::size_t part, double from, double to,
                      const std::vector<Vec3>& position, Vec3& point, Vec3& back);

/// Closest approach of the ray m + t u (t >= 0) to a polyline: the point of the polyline, the distance, and
/// the path index nearest to that point (index -1: none, fewer than two nodes).
struct Approach
{
  Vec3 point{};
  double distance = std::numeric_limits<double>::infinity();
  int index = -1;
};

/// Closest approach of the ray m + t u (t >= 0, u a unit vector) to the polyline through `path`. Given
/// `prefer`: of the segments the ray runs along (within 15 degrees) and comes within `slack` of the
/// closest approach to, the point nearest `prefer` (a ray along the path comes about as close to many
/// of its points). Else, of the path's local closest approaches within `slack` of the closest that are
/// basins of their own (the distance rises by more than `slack` between) where the ray crosses the path
/// (the path's chord over 1 mm either side more than 15 degrees off the ray), the one farthest back along
/// the ray: downstream of a take-off the parent's medial axis may bend toward the side branch's mouth
/// beyond the zone bridged as a detour, and a side branch's axis traced back passes about as near that
/// bend as it passes the parent's axis at the take-off, farther back (varied seed 287's OM2, 18 degrees:
/// 0.259 mm from the bend 3 mm downstream, 0.285 mm from the axis 0.2 mm from the true take-off). Used by
/// PlaceJunctions for every take-off, with a slack of a tenth of the side branch's radius.
Approach RayToPath(const Vec3& m, const Vec3& u, const std::vector<int>& path, const std::vector<Vec3>& position,
                   const Vec3* prefer = nullptr, double slack = 0.0);

} // namespace medialabc
