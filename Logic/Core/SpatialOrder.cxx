// SPDX-License-Identifier: AGPL-3.0-or-later
#include "SpatialOrder.h"

#include "Tetrahedralization.h"

#include <algorithm>
#include <cstdint>

namespace medialabc {
namespace {

/// The 10 low bits of v spread to every third bit.
std::uint32_t Spread(std::uint32_t v)
{
  v &= 0x3ff;
  v = (v | (v << 16)) & 0x030000ff;
  v = (v | (v << 8)) & 0x0300f00f;
  v = (v | (v << 4)) & 0x030c30c3;
  v = (v | (v << 2)) & 0x09249249;
  return v;
}

} // namespace

void SortTetsSpatially(TetMesh& mesh)
{
  const int n = int(mesh.tets.size());
  if (n < 2 || mesh.points.empty())
    return;
  Vec3 lo = mesh.points[0], hi = lo;
  for (const Vec3& p : mesh.points)
    for (int a = 0; a < 3; ++a)
      lo[a] = std::min(lo[a], p[a]), hi[a] = std::max(hi[a], p[a]);
  const double extent = std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2], 1e-300});
  std::vector<std::uint32_t> code(n);
  for (int t = 0; t < n; ++t)
  {
    const Vec3 c = TetCentroid(mesh, t);
    std::uint32_t cell[3];
    for (int a = 0; a < 3; ++a)
      cell[a] = std::uint32_t(std::clamp((c[a] - lo[a]) / extent * 1024.0, 0.0, 1023.0));
    code[t] = Spread(cell[0]) | (Spread(cell[1]) << 1) | (Spread(cell[2]) << 2);
  }
  // Stable LSD radix sort of the tet ids by their 30-bit codes, 15 bits per pass.
  std::vector<int> order(n), buffer(n);
  for (int t = 0; t < n; ++t)
    order[t] = t;
  for (int shift = 0; shift < 30; shift += 15)
  {
    std::vector<int> count((1 << 15) + 1, 0);
    for (int t : order)
      ++count[((code[t] >> shift) & 0x7fff) + 1];
    for (std::size_t b = 1; b < count.size(); ++b)
      count[b] += count[b - 1];
    for (int t : order)
      buffer[count[(code[t] >> shift) & 0x7fff]++] = t;
    order.swap(buffer);
  }
  std::vector<int> rank(n);
  for (int k = 0; k < n; ++k)
    rank[order[k]] = k;
  std::vector<std::array<int, 4>> tets(n), neighbors(n);
  for (int k = 0; k < n; ++k)
  {
    tets[k] = mesh.tets[order[k]];
    for (int j = 0; j < 4; ++j)
    {
      const int nb = mesh.neighbors[order[k]][j];
      neighbors[k][j] = nb < 0 ? nb : rank[nb];
    }
  }
  mesh.tets.swap(tets);
  mesh.neighbors.swap(neighbors);
}

} // namespace medialabc
