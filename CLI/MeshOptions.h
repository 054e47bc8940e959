// SPDX-License-Identifier: AGPL-3.0-or-later
// What `run` and `check` share about reading a mesh: the --scale option and the notes on stderr.
#pragma once

#include "MeshCheck.h"
#include "Types.h"

#include <string>

namespace medialabc::cli {

Vec3 Scaled(const Vec3& p, const Vec3& scale);

/// Multiplies every coordinate (a mesh in metres needs --scale 1000; one normalised to its image
/// box needs the box size per axis, --scale SX,SY,SZ).
SurfaceMesh Scaled(SurfaceMesh mesh, const Vec3& scale);

/// The value of --scale: S or SX,SY,SZ, all positive; throws UsageError otherwise.
Vec3 ParseScale(const std::string& text);

/// Warnings and repairs of a mesh, one stderr line each (the run still succeeds).
void PrintNotes(const std::string& file, const MeshDiagnostics& d);

} // namespace medialabc::cli
