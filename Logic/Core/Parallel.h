// SPDX-License-Identifier: AGPL-3.0-or-later
// A parallel loop over [0, n) on the machine's cores, for independent per-item work on const data.
#pragma once

#include <algorithm>
#include <thread>
#include <vector>

namespace medialabc {

/// Calls body(i) for every i in [0, n), split into contiguous blocks, one thread per core.
/// body must only read shared data and write its own item.
template <typename Body>
void ParallelFor(int n, Body&& body)
{
  const int threads = std::max(1, std::min<int>(int(std::thread::hardware_concurrency()), n / 256));
  if (threads <= 1)
  {
    for (int i = 0; i < n; ++i)
      body(i);
    return;
  }
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t)
    pool.emplace_back([&, t] {
      for (int i = n * t / threads; i < n * (t + 1) / threads; ++i)
        body(i);
    });
  for (auto& th : pool)
    th.join();
}

} // namespace medialabc
