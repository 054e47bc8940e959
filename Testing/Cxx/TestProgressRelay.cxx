// SPDX-License-Identifier: AGPL-3.0-or-later
// ProgressRelay: a job's progress messages, posted from any of its threads, are delivered on the calling
// thread in the order posted, each before its poster goes on; errors of the job and of the delivery
// come back to the caller.
#include "ProgressRelay.h"
#include "Types.h"

#include <gtest/gtest.h>

#include <atomic>
#include <string>
#include <thread>
#include <vector>

using namespace medialabc;

TEST(ProgressRelay, DeliversOnTheCallingThreadBeforeThePosterGoesOn)
{
  const std::thread::id caller = std::this_thread::get_id();
  std::atomic<int> delivered{0};
  std::vector<std::string> heard;
  bool otherThread = false, posterRanAhead = false;
  RunRelayingProgress(
    [&](const PostProgress& post) {
      EXPECT_NE(std::this_thread::get_id(), caller); // the job runs on a worker
      auto poster = [&](int artery) {
        for (int i = 0; i < 50; ++i)
        {
          const int before = delivered.load();
          post(artery, std::to_string(i).c_str());
          posterRanAhead = posterRanAhead || delivered.load() <= before; // its message was not delivered yet
        }
      };
      std::thread second(poster, -1); // as the LV's stages post from a thread of their own
      poster(0);
      second.join();
    },
    [&](int artery, const char* stage) {
      otherThread = otherThread || std::this_thread::get_id() != caller;
      heard.push_back(std::to_string(artery) + ":" + stage);
      ++delivered;
    });
  EXPECT_FALSE(otherThread);
  EXPECT_FALSE(posterRanAhead);
  ASSERT_EQ(heard.size(), 100u);
  // Each poster's messages arrive in its own order.
  for (const std::string artery : {"0:", "-1:"})
  {
    int next = 0;
    for (const std::string& h : heard)
      if (h.rfind(artery, 0) == 0)
      {
        EXPECT_EQ(h, artery + std::to_string(next++));
      }
    EXPECT_EQ(next, 50);
  }
}

TEST(ProgressRelay, TheJobsErrorReachesTheCaller)
{
  int heard = 0;
  EXPECT_THROW(RunRelayingProgress(
                 [](const PostProgress& post) {
                   post(0, "check");
                   throw Error("lca.stl: not closed");
                 },
                 [&](int, const char*) { ++heard; }),
               Error);
  EXPECT_EQ(heard, 1);
}

TEST(ProgressRelay, AFailingDeliveryIsRethrownAndTheJobIsNotLeftWaiting)
{
  int posts = 0, delivered = 0;
  try
  {
    RunRelayingProgress(
      [&](const PostProgress& post) {
        for (int i = 0; i < 5; ++i, ++posts)
          post(0, "stage");
        throw Error("the job's own error"); // the delivery's comes first
      },
      [&](int, const char*) {
        ++delivered;
        throw std::runtime_error("observer failed");
      });
    FAIL() << "no exception";
  }
  catch (const Error&)
  {
    FAIL() << "the job's error hid the delivery's";
  }
  catch (const std::runtime_error& e)
  {
    EXPECT_STREQ(e.what(), "observer failed");
  }
  EXPECT_EQ(posts, 5);     // every post returned
  EXPECT_EQ(delivered, 1); // later messages are acknowledged, not delivered
}
