// SPDX-License-Identifier: AGPL-3.0-or-later
// `medialabc report --result DIR [--obstruction X,Y,Z ...] --out REPORTDIR`: the AHA 17-segment
// report of a saved result (Report/: aha17.tsv + schema, bullseye.png, report.pdf), drawn on Qt's
// "offscreen" platform (no display needed); the 3D view with VTK, whose X11 render window needs an
// X display: without one the page says so, and stderr too.
#include "Commands.h"

#include "AhaSegments.h"
#include "Arguments.h"
#include "MedialABCIO.h"
#include "OutputFolder.h"

#include <iostream>
#include <optional>
#include <string>
#include <vector>

#ifdef MEDIALABC_REPORT_QT
#include "OffscreenGui.h"
#include "ReportData.h"
#include "ReportPages.h"
#include "ReportView3D.h"
#endif

using namespace medialabc;

namespace medialabc::cli {

int Report(const std::vector<std::string>& args)
{
  std::string result, out;
  std::vector<Vec3> points;
  AhaLandmarks landmarks;
  bool ras = false;
  bool force = false;
  for (std::size_t i = 0; i < args.size(); ++i)
  {
    const std::string& a = args[i];
    auto value = [&]() -> const std::string& {
      if (i + 1 >= args.size())
        throw UsageError(a + " needs a value");
      return args[++i];
    };
    if (a == "--result")
      result = value();
    else if (a == "--obstruction")
      points.push_back(ParsePoint(value(), a));
    else if (ParseLandmarkOption(a, value, landmarks))
      continue;
    else if (a == "--out")
      out = value();
    else if (a == "--ras")
      ras = true;
    else if (a == "--force")
      force = true;
    else
      throw UsageError("unknown option '" + a + "'");
  }
  if (result.empty())
    throw UsageError("report needs --result DIR");
  if (out.empty())
    throw UsageError("report needs --out REPORTDIR");
  if (ras) // results are LPS
  {
    for (Vec3& p : points)
      p = FlipRasLps(p);
    landmarks = landmarks.Map(FlipRasLps);
  }
#ifndef MEDIALABC_REPORT_QT
  throw Error("report: this medialabc was built without Qt 5 (QtGui), which draws bullseye.png and report.pdf");
#else
  const OutputPolicy policy{force, {result + "/summary.json"}, {}};
  RequireOutputFolder(out, policy);
  const ReportData d = GatherReport(result, points, landmarks);

  EnsureOffscreenGui("medialabc report");
  std::string noView;
  const QImage view = RenderReportView(d, noView, 1120, 1040);
  if (view.isNull())
    std::cerr << "medialabc report: the 3D view is left out of report.pdf: " << noView
              << " (run under xvfb-run -a for it)" << std::endl;
  WriteOutputFolder(
    out, "medialabc report", [&](const std::string& dir) { WriteReportFiles(d, view, noView, dir); }, policy);
  return 0;
#endif
}

} // namespace medialabc::cli
