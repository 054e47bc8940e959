// SPDX-License-Identifier: AGPL-3.0-or-later
// `medialabc run | query | report | check | mesh`: the batch command line of docs/DESIGN.md. Exit status 0 only on success;
// every failure is one line on stderr.
#include "Arguments.h"
#include "Commands.h"
#include "ProcessAllocator.h"

#include <iostream>
#include <string>
#include <vector>

using namespace medialabc;

namespace {

const char* kUsage =
  "usage:\n"
  "  medialabc run --artery A.stl --root X,Y,Z [--root ...] [--artery B.stl --root ...] [--lv LV.stl] --out DIR\n"
  "                [--delta-min auto|MM] [--theta-max-percentile P | --theta-max DEG] [--no-prune] [--no-recenter]\n"
  "                [--assignment nearest|paper] [--no-territory SEGMENT_ID ...] [--repair] [--scale S|SX,SY,SZ] [--ras]\n"
  "                [--no-junction] [--lv-tets delaunay|cdt] [--obstruction X,Y,Z ...] [--sensitivity]\n"
  "                [--scene SCENEDIR] [--force] [--quiet] [--apex X,Y,Z] [--base X,Y,Z] [--rv-insertion X,Y,Z]\n"
  "                (--out or --scene or both)\n"
  "      --lv-tets: the LV's tets are the cells of the Delaunay triangulation of its vertices that lie\n"
  "      inside it (delaunay, the default), or TetGen's constrained Delaunay tetrahedralization (cdt).\n"
  "      --apex, --base and --rv-insertion (given like --obstruction) replace the AHA frame's landmarks found\n"
  "      from the LV and the LAD: lv_territories.vtu's AHASegment, and summary.json's lv.aha_landmarks_lps.\n"
  "      --sensitivity (with --out, --lv and --obstruction) re-runs the later stages at delta_min x 0.5, 0.71,\n"
  "      1, 1.41, 2 and the theta_max percentiles 90, 92.5, 95, 97.5, 99 and writes the myocardium at risk\n"
  "      behind each obstruction at each setting to sensitivity.tsv (+ .schema.tsv; the run's own first).\n"
  "  medialabc run --labelmap SEG --artery-label N|NAME --root X,Y,Z [--root ...] [--artery-label M --root ...]\n"
  "                [--lv-label K] [--aorta-label A] --out DIR [the options above but --scale, --ras and --from-scene]\n"
  "      the artery and LV meshes made from labels of one labelmap as `mesh` makes them (a file read once),\n"
  "      roots and obstructions in LPS mm; --artery FILE arteries may be added. summary.json's\n"
  "      input_labelmaps records how each mesh was made (label, value, voxel size, smoothing, faces).\n"
  "      With --aorta-label, an --artery-label without --root is rooted at its ostium: the centre of its\n"
  "      voxels touching the aorta's (printed, and in input_labelmaps as automatic_root).\n"
  "  medialabc run --from-scene SCENEDIR [--delta-min ...] [--theta-max-percentile P | --theta-max DEG]\n"
  "                [--assignment ...] [--no-territory ID ...] [--no-prune] [--no-recenter] [--repair] [--lv-tets ...]\n"
  "                [--obstruction X,Y,Z ...] [--ras] [--scene NEWDIR] [--out DIR] [--force] [--quiet]\n"
  "      --scene writes a 3D Slicer scene folder (SCENEDIR/Scene.mrml + Data/: the input models, roots,\n"
  "      obstructions, parameters and every result). --from-scene re-opens one: its input models, roots,\n"
  "      parameters and obstructions, the options given replacing the scene's (--obstruction replaces the\n"
  "      list), and recomputes everything from the stored input models (the CDTs too). An --obstruction\n"
  "      point is given like the first artery's --root (its file's frame, the input units); with\n"
  "      --from-scene in the scene's LPS, or RAS with --ras. The scene then holds the myocardium at risk.\n"
  "      An output folder that exists must be empty or one MedialABC wrote (it is then replaced); --force\n"
  "      writes MedialABC's files into any other folder and leaves its other files alone. A file, a device,\n"
  "      an input's folder or the scene read is never an output, and --out and --scene must be apart.\n"
  "      On a terminal, the stage in progress and the elapsed time are shown on stderr; --quiet hides them\n"
  "      (nothing is shown when stderr is not a terminal).\n"
  "  medialabc query --result DIR --obstruction X,Y,Z [--obstruction ...] [--out QDIR] [--ras] [--force]\n"
  "  medialabc report --result DIR [--obstruction X,Y,Z ...] [--apex X,Y,Z] [--base X,Y,Z] [--rv-insertion X,Y,Z]\n"
  "                   [--ras] --out REPORTDIR [--force]\n"
  "      the AHA 17-segment report of a result with an LV: aha17.tsv + aha17.schema.tsv (per segment its volume,\n"
  "      the share of each artery and main branch, the share at risk), bullseye.png and a one-page report.pdf.\n"
  "      --apex, --base (the base plane's centre) and --rv-insertion (the anterior RV insertion) replace what is\n"
  "      found from the LV and the LAD; points in LPS mm (RAS with --ras). The 3D view needs an X display.\n"
  "  medialabc check MESH [--repair] [--scale S|SX,SY,SZ]\n"
  "  medialabc mesh --labelmap SEG --label N|NAME --out MESH.vtp|.stl [--smoothing K] [--edge-length MM] [--force]\n"
  "      the surface of one label of a labelmap (.nii, .nii.gz, .nrrd, .seg.nrrd, .mha, .mhd; NAME picks a\n"
  "      .seg.nrrd segment by its name): closed, outward, the largest piece, in LPS mm; K windowed-sinc\n"
  "      smoothing iterations (default 10, 0 = the voxel staircase). An existing MESH needs --force.\n"
  "  medialabc --version\n";

} // namespace

int main(int argc, char** argv)
{
  medialabc::ConfigureProcessAllocator();
  std::vector<std::string> args(argv + 1, argv + argc);
  try
  {
    if (args.empty() || args[0] == "--help" || args[0] == "-h")
    {
      std::cout << kUsage;
      return args.empty() ? 2 : 0;
    }
    if (args[0] == "--version" && args.size() == 1)
    {
      std::cout << "medialabc " MEDIALABC_VERSION << std::endl;
      return 0;
    }
    const std::string command = args[0];
    args.erase(args.begin());
    const bool known = command == "run" || command == "check" || command == "query" || command == "report" || command == "mesh";
    if (known && args.size() == 1 && (args[0] == "--help" || args[0] == "-h"))
    {
      std::cout << kUsage;
      return 0;
    }
    if (command == "run")
      return cli::Run(args);
    if (command == "check")
      return cli::Check(args);
    if (command == "query")
      return cli::Query(args);
    if (command == "report")
      return cli::Report(args);
    if (command == "mesh")
      return cli::Mesh(args);
    throw UsageError("unknown command '" + command + "'");
  }
  catch (const UsageError& e)
  {
    std::cerr << "medialabc: " << e.what() << "\n" << kUsage;
    return 2;
  }
  catch (const std::exception& e)
  {
    std::cerr << "medialabc: " << e.what() << std::endl;
    return 1;
  }
}
