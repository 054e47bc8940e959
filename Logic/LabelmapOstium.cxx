// SPDX-License-Identifier: AGPL-3.0-or-later
#include "LabelmapOstium.h"

#include <algorithm>
#include <cstddef>

namespace medialabc {

Ostium FindOstium(const Labelmap& map, const LabelmapSegment& artery, const LabelmapSegment& aorta,
                  const std::string& arteryName, const std::string& aortaName)
{
  if (artery.label == aorta.label && artery.layer == aorta.layer)
    throw Error("the aorta's label " + aortaName + " is the artery's label " + arteryName);
  const auto& n = map.dims;
  auto isAorta = [&](int i, int j, int k) {
    return i >= 0 && j >= 0 && k >= 0 && i < n[0] && j < n[1] && k < n[2] && map.At(i, j, k, aorta.layer) == aorta.label;
  };
  // The artery's voxels touching the aorta, as linear indices (i fastest), in increasing order.
  std::vector<std::int64_t> contact;
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i)
      {
        if (map.At(i, j, k, artery.layer) != artery.label)
          continue;
        if ((artery.layer != aorta.layer && isAorta(i, j, k)) || isAorta(i - 1, j, k) || isAorta(i + 1, j, k) ||
            isAorta(i, j - 1, k) || isAorta(i, j + 1, k) || isAorta(i, j, k - 1) || isAorta(i, j, k + 1))
          contact.push_back((std::int64_t(k) * n[1] + j) * n[0] + i);
      }
  if (contact.empty())
    throw Error("label " + arteryName + " does not touch the aorta's label " + aortaName +
                ": give this artery's root point instead");

  // 26-connected pieces of the contact voxels.
  std::vector<int> piece(contact.size(), -1);
  std::vector<std::int64_t> sizes;
  std::vector<std::size_t> stack;
  for (std::size_t seed = 0; seed < contact.size(); ++seed)
  {
    if (piece[seed] >= 0)
      continue;
    const int id = int(sizes.size());
    sizes.push_back(0);
    piece[seed] = id;
    stack.assign(1, seed);
    while (!stack.empty())
    {
      const std::int64_t v = contact[stack.back()];
      stack.pop_back();
      ++sizes[std::size_t(id)];
      const int i = int(v % n[0]), j = int(v / n[0] % n[1]), k = int(v / (std::int64_t(n[0]) * n[1]));
      for (int dk = -1; dk <= 1; ++dk)
        for (int dj = -1; dj <= 1; ++dj)
          for (int di = -1; di <= 1; ++di)
          {
            const int a = i + di, b = j + dj, c = k + dk;
            if (a < 0 || b < 0 || c < 0 || a >= n[0] || b >= n[1] || c >= n[2])
              continue;
            const std::int64_t w = (std::int64_t(c) * n[1] + b) * n[0] + a;
            const auto at = std::lower_bound(contact.begin(), contact.end(), w);
            if (at == contact.end() || *at != w)
              continue;
            const std::size_t q = std::size_t(at - contact.begin());
            if (piece[q] < 0)
              piece[q] = id, stack.push_back(q);
          }
    }
  }
  const int best = int(std::max_element(sizes.begin(), sizes.end()) - sizes.begin());

  Ostium ostium;
  ostium.pieces = int(sizes.size());
  ostium.contactVoxels = sizes[std::size_t(best)];
  double centre[3] = {0, 0, 0};
  for (std::size_t q = 0; q < contact.size(); ++q)
    if (piece[q] == best)
    {
      const std::int64_t v = contact[q];
      centre[0] += double(v % n[0]), centre[1] += double(v / n[0] % n[1]), centre[2] += double(v / (std::int64_t(n[0]) * n[1]));
    }
  for (double& c : centre)
    c /= double(ostium.contactVoxels);
  const auto& m = map.indexToLPS;
  for (int r = 0; r < 3; ++r)
    ostium.point[std::size_t(r)] = m[4 * r] * centre[0] + m[4 * r + 1] * centre[1] + m[4 * r + 2] * centre[2] + m[4 * r + 3];
  if (ostium.pieces > 1)
    ostium.warnings.push_back("label " + arteryName + " touches the aorta in " + std::to_string(ostium.pieces) +
                              " places; rooted at the largest (" + std::to_string(ostium.contactVoxels) + " of " +
                              std::to_string(contact.size()) + " contact voxels)");
  return ostium;
}

} // namespace medialabc
