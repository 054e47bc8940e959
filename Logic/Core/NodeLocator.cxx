// SPDX-License-Identifier: AGPL-3.0-or-later
#include "NodeLocator.h"

#include "Parallel.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Orthogonal_k_neighbor_search.h>
#include <CGAL/Search_traits_3.h>
#include <CGAL/Search_traits_adapter.h>
#include <CGAL/property_map.h>

namespace medialabc {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using PointAndId = boost::tuple<Point, int>;
using Traits = CGAL::Search_traits_adapter<PointAndId, CGAL::Nth_of_tuple_property_map<0, PointAndId>,
                                           CGAL::Search_traits_3<Kernel>>;
using Search = CGAL::Orthogonal_k_neighbor_search<Traits>;

} // namespace

struct NodeLocator::Impl
{
  std::unique_ptr<Search::Tree> tree;
};

NodeLocator::NodeLocator(const std::vector<Vec3>& position, const std::vector<int>& ids) : impl_(std::make_unique<Impl>())
{
  std::vector<PointAndId> items;
  items.reserve(ids.size());
  for (int n : ids)
    items.emplace_back(Point(position[n][0], position[n][1], position[n][2]), n);
  impl_->tree = std::make_unique<Search::Tree>(items.begin(), items.end());
  impl_->tree->build();
}

NodeLocator::~NodeLocator() = default;

int NodeLocator::Nearest(const Vec3& q) const
{
  if (impl_->tree->empty())
    return -1;
  Search search(*impl_->tree, Point(q[0], q[1], q[2]), 1);
  return boost::get<1>(search.begin()->first);
}

std::vector<int> NodeLocator::NearestK(const Vec3& q, int k) const
{
  std::vector<int> result;
  if (impl_->tree->empty())
    return result;
  Search search(*impl_->tree, Point(q[0], q[1], q[2]), unsigned(k));
  for (auto it = search.begin(); it != search.end(); ++it)
    result.push_back(boost::get<1>(it->first));
  return result;
}

std::vector<int> NodeLocator::Nearest(const std::vector<Vec3>& queries) const
{
  std::vector<int> result(queries.size());
  // Searches only read the built tree: safe in parallel.
  ParallelFor(int(queries.size()), [&](int i) { result[i] = Nearest(queries[i]); });
  return result;
}

} // namespace medialabc
