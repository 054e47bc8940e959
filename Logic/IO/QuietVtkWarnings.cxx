// SPDX-License-Identifier: AGPL-3.0-or-later
#include "IO/QuietVtkWarnings.h"

#include <vtkObject.h>

namespace medialabc {

QuietVtkWarnings::QuietVtkWarnings() : saved_(vtkObject::GetGlobalWarningDisplay())
{
  vtkObject::GlobalWarningDisplayOff();
}

QuietVtkWarnings::~QuietVtkWarnings() { vtkObject::SetGlobalWarningDisplay(saved_); }

} // namespace medialabc
