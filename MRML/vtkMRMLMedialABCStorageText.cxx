// SPDX-License-Identifier: AGPL-3.0-or-later
#include "vtkMRMLMedialABCStorageText.h"

#include "Types.h"

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;

namespace medialabc::mrml {

void WriteText(const std::string& path, const std::string& text)
{
  std::ofstream out(path, std::ios::binary);
  out << text;
  out.close();
  if (!out)
    throw Error(path + ": could not be written");
}

std::string ReadText(const std::string& path)
{
  std::error_code ec;
  if (!fs::exists(path, ec))
    throw Error(path + ": no such file (referenced by the scene)");
  if (!fs::is_regular_file(path, ec))
    throw Error(path + ": is not a regular file (a folder, FIFO or device; referenced by the scene)");
  if (fs::file_size(path, ec) > (std::uintmax_t(64) << 20))
    throw Error(path + ": larger than 64 MB, more than a scene's text file holds (a corrupt or hostile file?)");
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw Error(path + ": cannot be opened for reading (referenced by the scene)");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

} // namespace medialabc::mrml
