// SPDX-License-Identifier: AGPL-3.0-or-later
// The boundary of the VTK-facing classes (wrapped for Python, called from Qt slots): no exception
// crosses it; a failure becomes a return value and its one-line message.
#pragma once

#include <exception>
#include <string>

namespace medialabc {

/// Runs `work`: true, or false with the thrown exception's line in `message`.
template <typename F>
bool Guarded(std::string& message, F&& work)
{
  try
  {
    work();
    message.clear();
    return true;
  }
  catch (const std::exception& e)
  {
    message = e.what();
  }
  catch (...)
  {
    message = "internal error (unknown exception)";
  }
  return false;
}

/// Runs `work` and returns its value; a thrown exception becomes `fallback` and its line in `message`.
template <typename T, typename F>
T Protected(std::string& message, T fallback, F&& work)
{
  try
  {
    return work();
  }
  catch (const std::exception& e)
  {
    message = e.what();
  }
  catch (...)
  {
    message = "internal error (unknown exception)";
  }
  return fallback;
}

} // namespace medialabc
