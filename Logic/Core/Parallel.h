// SPDX-License-Identifier: AGPL-3.0-or-later
// A parallel loop over [0, n) on the machine's cores, for independent per-item work on const data.
#pragma once

#include <algorithm>
#include <atomic>
#include <thread>
#include <vector>

namespace medialabc {

/// Calls body(i) for every i in [0, n), one thread per core, each taking the next chunk of items
/// (about 1/32 of a thread's share) as it finishes one: items whose cost varies (a spatially sorted
/// range with the changes in one part) still share the cores evenly. body must only read shared data
/// and write its own item.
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
  const int chunk = std::max(1, n / (threads * 32));
  std::atomic<int> next{0};
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t)
    pool.emplace_back([&] {
      for (int begin; (begin = next.fetch_add(chunk)) < n;)
        for (int i = begin; i < std::min(n, begin + chunk); ++i)
          body(i);
    });
  for (auto& th : pool)
    th.join();
}

} // namespace medialabc
