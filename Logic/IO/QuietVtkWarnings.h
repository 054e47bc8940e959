// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once

namespace medialabc {

/// While alive, VTK's own warning output is off (a reader's messages would be more, less clear lines
/// beside the one error line); the previous setting comes back after.
class QuietVtkWarnings
{
public:
  QuietVtkWarnings();
  ~QuietVtkWarnings();
  QuietVtkWarnings(const QuietVtkWarnings&) = delete;
  QuietVtkWarnings& operator=(const QuietVtkWarnings&) = delete;

private:
  int saved_;
};

} // namespace medialabc
