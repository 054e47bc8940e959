// SPDX-License-Identifier: AGPL-3.0-or-later
// A QGuiApplication on Qt's offscreen platform for the commands that draw PNG and PDF files with
// QPainter (report, run --sensitivity): no display is needed. Only with MEDIALABC_REPORT_QT.
#pragma once

namespace medialabc::cli {

/// Creates the application once (it lives until exit, as the fonts it loads); Qt's critical messages
/// go to stderr prefixed by `who`, its notes (XDG_RUNTIME_DIR and the like) are dropped.
void EnsureOffscreenGui(const char* who);

} // namespace medialabc::cli
