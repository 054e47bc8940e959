// SPDX-License-Identifier: AGPL-3.0-or-later
// libFuzzer target: phantom::LoadTruth on arbitrary bytes. Only std::runtime_error may come out.
#include "FuzzSupport.h"
#include "PhantomTruth.h"

#include <stdexcept>

namespace {

/// A minimal valid truth.json: one artery with a root and one child branch.
const char* const kTruth = R"({
  "generator": "medialabc-phantom", "units": "mm", "seed": 1,
  "arteries": [{"name": "LAD", "file": "lad.stl", "ostium": [0, 0, 0], "root_click": [0, 0, -1],
    "branches": [
      {"id": 0, "name": "main", "parent": -1, "parent_point_index": -1,
       "points": [[0, 0, 0], [0, 0, 5], [0, 0, 10]], "radii": [2, 1.8, 1.5]},
      {"id": 1, "name": "side", "parent": 0, "parent_point_index": 1,
       "points": [[0, 0, 5], [3, 0, 6]], "radii": [1, 0.8]}]}],
  "lv": {"file": "lv.stl", "outer_semi_axes": [30, 30, 50], "inner_semi_axes": [20, 20, 40],
         "base_z": 0, "wall_mm": 10}
}
)";

/// The one seed: kTruth.
void MakeCorpus(const std::string& dir)
{
  medialabc::fuzz::WriteFile(dir + "/minimal.json", kTruth, std::strlen(kTruth));
}

} // namespace

extern "C" int LLVMFuzzerInitialize(int* argc, char*** argv)
{
  medialabc::fuzz::HandleMakeCorpus(*argc, *argv, MakeCorpus);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  const std::string path = medialabc::fuzz::Scratch() + "/truth.json";
  medialabc::fuzz::WriteFile(path, data, size);
  try
  {
    medialabc::phantom::LoadTruth(path);
  }
  catch (const std::runtime_error& e)
  {
    medialabc::fuzz::RequireOneLineNaming(e.what(), path);
  }
  return 0;
}
