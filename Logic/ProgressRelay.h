// SPDX-License-Identifier: AGPL-3.0-or-later
// Runs a job on a worker thread while the calling thread hands on the job's progress messages: each
// message is delivered on the calling thread, in the order posted, and its poster waits until it has
// been delivered. So observers (VTK events, Python callbacks, a terminal line) run on the thread that
// started the job even when the job posts from several threads, and a Cancel() made while a message
// is delivered is seen before the job goes on.
#pragma once

#include <functional>

namespace medialabc {

/// Posts a message: artery index (-1: the LV) and stage name. Blocks until it has been delivered.
using PostProgress = std::function<void(int artery, const char* stage)>;
using DeliverProgress = std::function<void(int artery, const char* stage)>;

/// Runs job(post) on a new thread and delivers what it posts here; returns when the job has ended.
/// An exception of the job is rethrown here; so is the first one of `deliver` (preferred: later
/// messages are then acknowledged without being delivered, and the job should be told to stop through
/// its own flag).
void RunRelayingProgress(const std::function<void(const PostProgress& post)>& job, const DeliverProgress& deliver);

} // namespace medialabc
