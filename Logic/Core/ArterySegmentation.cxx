// SPDX-License-Identifier: AGPL-3.0-or-later
#include "ArterySegmentation.h"

#include "Tetrahedralization.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Orthogonal_k_neighbor_search.h>
#include <CGAL/Search_traits_3.h>
#include <CGAL/Search_traits_adapter.h>
#include <CGAL/property_map.h>

#include <algorithm>
#include <boost/iterator/zip_iterator.hpp>
#include <map>

namespace medialabc {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using PointAndId = boost::tuple<Point, int>;
using Traits = CGAL::Search_traits_adapter<PointAndId, CGAL::Nth_of_tuple_property_map<0, PointAndId>,
                                           CGAL::Search_traits_3<Kernel>>;
using Search = CGAL::Orthogonal_k_neighbor_search<Traits>;
using KdTree = Search::Tree;

} // namespace

std::vector<int> NearestNodes(const std::vector<Vec3>& queries, const std::vector<int>& axisNodes,
                              const std::vector<Vec3>& position)
{
  std::vector<int> result(queries.size(), -1);
  if (axisNodes.empty())
    return result;
  std::vector<PointAndId> items;
  items.reserve(axisNodes.size());
  for (int n : axisNodes)
    items.emplace_back(Point(position[n][0], position[n][1], position[n][2]), n);
  KdTree tree(items.begin(), items.end());
  tree.build();
  for (std::size_t i = 0; i < queries.size(); ++i)
  {
    Search search(tree, Point(queries[i][0], queries[i][1], queries[i][2]), 1);
    result[i] = boost::get<1>(search.begin()->first);
  }
  return result;
}

std::vector<int> AssignTetsToNearestNode(const TetMesh& mesh, const std::vector<int>& axisNodes,
                                         const std::vector<Vec3>& position)
{
  std::vector<Vec3> centres(mesh.tets.size());
  for (std::size_t t = 0; t < mesh.tets.size(); ++t)
    centres[t] = TetCentroid(mesh, int(t));
  return NearestNodes(centres, axisNodes, position);
}

std::vector<int> BoundaryFaceTets(const TetMesh& mesh, const SurfaceMesh& surface)
{
  std::map<std::array<int, 3>, int> owner;
  for (std::size_t t = 0; t < mesh.tets.size(); ++t)
    for (int k = 0; k < 4; ++k)
      if (mesh.neighbors[t][k] < 0)
      {
        std::array<int, 3> f;
        for (int j = 0, m = 0; j < 4; ++j)
          if (j != k)
            f[m++] = mesh.tets[t][j];
        std::sort(f.begin(), f.end());
        owner[f] = int(t);
      }
  std::vector<int> result(surface.triangles.size(), -1);
  for (std::size_t i = 0; i < surface.triangles.size(); ++i)
  {
    std::array<int, 3> f = surface.triangles[i];
    std::sort(f.begin(), f.end());
    if (auto it = owner.find(f); it != owner.end())
      result[i] = it->second;
  }
  return result;
}

} // namespace medialabc
