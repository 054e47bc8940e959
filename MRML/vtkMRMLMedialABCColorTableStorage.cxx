// SPDX-License-Identifier: AGPL-3.0-or-later
#include "vtkMRMLMedialABCColorTableStorage.h"

#include "vtkMRMLMedialABCStorageText.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace medialabc::mrml {

void WriteColorTableFile(const MRMLColorTable& c, const std::string& path, const std::string& fileName)
{
  std::ostringstream s;
  s << "# Color table file " << fileName << "\n# " << c.NumberOfColors() << " values\n";
  for (const MRMLColorTable::Entry& e : c.entries)
  {
    std::string name = e.name;
    std::replace(name.begin(), name.end(), ' ', '_');
    s << e.index << " " << name << " " << e.rgba[0] << " " << e.rgba[1] << " " << e.rgba[2] << " " << e.rgba[3] << "\n";
  }
  WriteText(path, s.str());
}

MRMLColorTable ReadColorTableFile(const std::string& path)
{
  MRMLColorTable c;
  std::istringstream in(ReadText(path));
  int lineNumber = 0;
  for (std::string line; std::getline(in, line);)
  {
    ++lineNumber;
    if (line.empty() || line[0] == '#')
      continue;
    // Slicer writes the components as 255 * the lookup table's doubles, so they need not be integers.
    std::istringstream fields(line);
    MRMLColorTable::Entry e;
    std::string index, rgba[4];
    double v[5] = {};
    bool ok = bool(fields >> index >> e.name >> rgba[0] >> rgba[1] >> rgba[2] >> rgba[3]) && ParseDouble(index, v[0]) &&
              v[0] == std::floor(v[0]) && v[0] >= 0 && v[0] < 1e6 &&
              (c.entries.empty() || v[0] > c.entries.back().index);
    for (int k = 0; ok && k < 4; ++k)
      ok = ParseDouble(rgba[k], v[k + 1]) && v[k + 1] >= 0 && v[k + 1] <= 255;
    if (!ok)
      throw Error(path + ": line " + std::to_string(lineNumber) +
                  " is not 'index name r g b a' (0-255) with indices increasing from 0");
    e.index = int(v[0]);
    for (int k = 0; k < 4; ++k)
      e.rgba[k] = int(std::lround(v[k + 1]));
    c.entries.push_back(e);
  }
  return c;
}

} // namespace medialabc::mrml
