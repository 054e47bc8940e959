// SPDX-License-Identifier: AGPL-3.0-or-later
#include "ProgressRelay.h"

#include <condition_variable>
#include <deque>
#include <exception>
#include <mutex>
#include <string>
#include <thread>

namespace medialabc {

void RunRelayingProgress(const std::function<void(const PostProgress& post)>& job, const DeliverProgress& deliver)
{
  struct Message
  {
    int artery;
    std::string stage;
  };
  std::mutex mutex;
  std::condition_variable changed;
  std::deque<Message> queue;
  long long posted = 0, delivered = 0;
  bool done = false;
  std::exception_ptr jobError, deliverError;

  const PostProgress post = [&](int artery, const char* stage) {
    std::unique_lock<std::mutex> lock(mutex);
    queue.push_back({artery, stage ? stage : ""});
    const long long ticket = ++posted;
    changed.notify_all();
    changed.wait(lock, [&] { return delivered >= ticket; });
  };
  std::thread worker([&] {
    try
    {
      job(post);
    }
    catch (...)
    {
      jobError = std::current_exception();
    }
    std::lock_guard<std::mutex> lock(mutex);
    done = true;
    changed.notify_all();
  });

  for (;;)
  {
    std::unique_lock<std::mutex> lock(mutex);
    changed.wait(lock, [&] { return done || !queue.empty(); });
    if (queue.empty())
      break; // the job has ended and every message was handed on
    const Message message = std::move(queue.front());
    queue.pop_front();
    lock.unlock();
    if (!deliverError)
    {
      try
      {
        deliver(message.artery, message.stage.c_str());
      }
      catch (...)
      {
        deliverError = std::current_exception();
      }
    }
    lock.lock();
    ++delivered;
    changed.notify_all();
  }
  worker.join();
  if (deliverError)
    std::rethrow_exception(deliverError);
  if (jobError)
    std::rethrow_exception(jobError);
}

} // namespace medialabc
