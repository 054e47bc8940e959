// SPDX-License-Identifier: AGPL-3.0-or-later
#include "IO/LabelmapReader.h"
#include "InputLimits.h"

#include "IO/QuietVtkWarnings.h"
#include "Types.h"

#include <itkMetaDataObject.h>
#include <itkMetaImageIO.h>
#include <itkNrrdImageIO.h>

#include <vtkImageData.h>
#include <vtkMatrix4x4.h>
#include <vtkNIFTIImageHeader.h>
#include <vtkNIFTIImageReader.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkDataArray.h>

#include <zlib.h>

#include <sys/mman.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <limits>
#include <sstream>

namespace medialabc {
namespace {

bool EndsWith(std::string s, const std::string& suffix)
{
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

/// The one-line reason a path cannot be read at all, before any reader sees it.
void RequireFile(const std::string& path)
{
  std::error_code ec;
  if (!std::filesystem::exists(path, ec))
    throw Error(path + ": no such file");
  if (std::filesystem::is_directory(path, ec))
    throw Error(path + ": is a folder, not a labelmap file");
  if (!std::filesystem::is_regular_file(path, ec))
    throw Error(path + ": not a regular file");
  if (std::filesystem::file_size(path, ec) == 0)
    throw Error(path + ": is empty");
  if (!std::ifstream(path, std::ios::binary))
    throw Error(path + ": cannot be opened");
}

/// Refuses, from the header alone, an image whose voxels (read as `voxelBytes` each, kept as int32, and
/// one byte of mask for the surface) would not fit in the memory available.
void RequireMemory(const std::string& path, const std::array<int, 3>& dims, int layers, double voxelBytes)
{
  const double voxels = double(dims[0]) * dims[1] * dims[2];
  const double needed = 50e6 + voxels * layers * (voxelBytes + 4.0) + voxels;
  const double available = AvailableMemoryBytes();
  if (needed > 0.9 * available || voxels * layers > double(std::numeric_limits<std::ptrdiff_t>::max() / 8))
  {
    std::ostringstream msg;
    msg.precision(3);
    msg << path << ": too large: " << dims[0] << " x " << dims[1] << " x " << dims[2] << " voxels"
        << (layers > 1 ? " x " + std::to_string(layers) + " layers" : std::string()) << " would need about "
        << needed / 1e9 << " GB, and " << available / 1e9 << " GB are available";
    throw Error(msg.str());
  }
}

void RequireVolume(const std::string& path, const std::array<int, 3>& dims, int dimensions)
{
  if (dimensions < 3 || std::min({dims[0], dims[1], dims[2]}) <= 1)
  {
    std::ostringstream msg;
    msg << path << ": a " << std::min(dimensions, 2) << "-D image (" << dims[0] << " x " << dims[1];
    if (dimensions >= 3)
      msg << " x " << dims[2];
    msg << " voxels); a labelmap must be 3-D";
    throw Error(msg.str());
  }
}

/// Refuses a voxel -> LPS matrix that is not finite, places the image beyond the coordinate limit,
/// has an implausible step or is (nearly) singular.
void RequireGeometry(const std::string& path, const std::array<double, 16>& m, const std::array<int, 3>& dims)
{
  for (double v : m)
    if (!std::isfinite(v))
      throw Error(path + ": the image geometry (origin, spacing or directions) is not finite");
  double norms[3];
  for (int c = 0; c < 3; ++c)
  {
    norms[c] = std::sqrt(m[c] * m[c] + m[4 + c] * m[4 + c] + m[8 + c] * m[8 + c]);
    if (!(norms[c] >= 1e-4 && norms[c] <= 1e3))
    {
      std::ostringstream msg;
      msg << path << ": a voxel step of " << norms[c] << " mm along axis " << c
          << " is not plausible (0.0001 to 1000 mm)";
      throw Error(msg.str());
    }
  }
  const double det = m[0] * (m[5] * m[10] - m[6] * m[9]) - m[1] * (m[4] * m[10] - m[6] * m[8]) +
                     m[2] * (m[4] * m[9] - m[5] * m[8]);
  if (std::abs(det) < 1e-6 * norms[0] * norms[1] * norms[2])
    throw Error(path + ": the image directions are singular (two axes parallel)");
  for (int corner = 0; corner < 8; ++corner)
  {
    const Vec3 ijk{corner & 1 ? dims[0] - 1.0 : 0.0, corner & 2 ? dims[1] - 1.0 : 0.0, corner & 4 ? dims[2] - 1.0 : 0.0};
    const Vec3 p{m[0] * ijk[0] + m[1] * ijk[1] + m[2] * ijk[2] + m[3], m[4] * ijk[0] + m[5] * ijk[1] + m[6] * ijk[2] + m[7],
                 m[8] * ijk[0] + m[9] * ijk[1] + m[10] * ijk[2] + m[11]};
    if (!SaneCoordinates(p))
      throw Error(path + ": the image extends beyond +-100000 mm (origin or spacing not in mm?)");
  }
}

/// `v` holding `n` zeros, on transparent huge pages where the kernel gives them on request (madvise):
/// filling a fresh image page by 4 KiB page costs a page fault each, which on this project's machines
/// took longer than reading and inflating the file.
template <typename T>
void ResizeFresh(std::vector<T>& v, std::size_t n)
{
  std::vector<T>().swap(v);
  v.reserve(n);
#ifdef MADV_HUGEPAGE
  const std::uintptr_t huge = std::uintptr_t(1) << 21;
  const std::uintptr_t begin = (reinterpret_cast<std::uintptr_t>(v.data()) + huge - 1) & ~(huge - 1);
  const std::uintptr_t end = (reinterpret_cast<std::uintptr_t>(v.data()) + n * sizeof(T)) & ~(huge - 1);
  if (end > begin)
    madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE); // advice only: no error to handle
#endif
  v.resize(n);
}

/// The labels as `map.smallLabels` when all are in 0..255, else as `map.labels`; refuses values beyond
/// the 32-bit range.
template <typename T>
void ToLabels(const T* values, std::size_t n, const std::string& path, Labelmap& map)
{
  T lo = n ? values[0] : T(0), hi = lo;
  for (std::size_t v = 0; v < n; ++v)
    lo = std::min(lo, values[v]), hi = std::max(hi, values[v]);
  if constexpr (sizeof(T) >= 4)
    for (const T value : {hi, lo})
      if (value > T(std::numeric_limits<std::int32_t>::max()) ||
          (std::numeric_limits<T>::is_signed && value < T(std::numeric_limits<std::int32_t>::min())))
        throw Error(path + ": label " + std::to_string(value) + " is beyond the 32-bit range");
  if (lo >= T(0) && hi <= T(255))
  {
    map.labels.clear();
    ResizeFresh(map.smallLabels, n);
    std::copy(values, values + n, map.smallLabels.begin());
  }
  else
  {
    map.smallLabels.clear();
    ResizeFresh(map.labels, n);
    std::copy(values, values + n, map.labels.begin());
  }
}

/// Refuses, before the voxels are allocated, a header promising more bytes of voxels than the file can
/// hold (a truncated file or a corrupt size field): raw data needs its bytes, text at least one
/// character a value, hex two a byte, and deflate (gzip) expands at most 1032-fold. `encoding` "" is
/// one with no such bound (bzip2, a detached data file).
void RequireData(const std::string& path, double values, double valueBytes, const std::string& encoding)
{
  std::error_code ec;
  const double fileBytes = double(std::filesystem::file_size(path, ec));
  if (ec || encoding.empty())
    return;
  double most = fileBytes; // raw
  if (encoding == "gzip")
    most = 1032.0 * fileBytes + 65536.0;
  else if (encoding == "text")
    most = fileBytes * valueBytes;
  else if (encoding == "hex")
    most = fileBytes / 2.0;
  if (values * valueBytes > most)
  {
    std::ostringstream msg;
    msg.precision(3);
    msg << path << ": corrupt or truncated: the header promises " << values * valueBytes / 1e6
        << " MB of voxels, more than its " << fileBytes / 1e6 << " MB can hold";
    throw Error(msg.str());
  }
}

/// Whether `path` starts as a gzip stream does.
bool Gzipped(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  unsigned char magic[2] = {0, 0};
  in.read(reinterpret_cast<char*>(magic), 2);
  return in && magic[0] == 0x1f && magic[1] == 0x8b;
}

/// The voxels of a one-file NIfTI of bytes, read with zlib (gzip and plain files alike) straight into
/// `map.smallLabels` at the header's vox_offset, in vtkNIFTIImageReader's slice order (reversed when its
/// qfac is -1): what the reader would give, without a buffer of its own to fault in and copy. False for
/// any other voxel type or a header/image pair (the reader's path then).
bool ReadNiftiBytes(const std::string& path, vtkNIFTIImageHeader* header, bool reversed, Labelmap& map)
{
  const std::string magic = header->GetMagic() ? header->GetMagic() : "";
  if (header->GetDataType() != 2 || header->GetBitPix() != 8 || (magic != "n+1" && magic != "n+2")) // DT_UNSIGNED_CHAR
    return false;
  const std::size_t slice = std::size_t(map.dims[0]) * map.dims[1], voxels = slice * map.dims[2];
  gzFile file = gzopen(path.c_str(), "rb");
  if (!file)
    throw Error(path + ": cannot be opened");
  gzbuffer(file, 1u << 17);
  ResizeFresh(map.smallLabels, voxels);
  const vtkTypeInt64 offset = header->GetVoxOffset();
  bool complete = offset >= 0 && gzseek(file, z_off_t(offset), SEEK_SET) == z_off_t(offset);
  for (std::size_t done = 0; complete && done < voxels;)
  {
    const unsigned chunk = unsigned(std::min<std::size_t>(voxels - done, std::size_t(1) << 30));
    complete = gzread(file, map.smallLabels.data() + done, chunk) == int(chunk);
    done += chunk;
  }
  gzclose(file);
  if (!complete)
    throw Error(path + ": corrupt or truncated image data");
  if (reversed)
    for (int k = 0; k < map.dims[2] / 2; ++k)
      std::swap_ranges(map.smallLabels.begin() + std::ptrdiff_t(k * slice), map.smallLabels.begin() + std::ptrdiff_t((k + 1) * slice),
                       map.smallLabels.begin() + std::ptrdiff_t((map.dims[2] - 1 - k) * slice));
  return true;
}

/// Refuses, before VTK's reader parses it, a file without the magic of a one-file NIfTI-1 or NIfTI-2 header
/// (gzip or not) or with a datatype and bitpix that are not one of NIfTI's scalar types: VTK 9.1 reads any
/// other 348 bytes as an Analyze 7.5 header, and fuzzing found such headers crashing it (a bus error in
/// vtkNIFTIImageReader::RequestInformation).
void RequireNiftiHeader(const std::string& path)
{
  gzFile file = gzopen(path.c_str(), "rb");
  if (!file)
    throw Error(path + ": cannot be opened");
  unsigned char header[540] = {};
  const int read = gzread(file, header, sizeof header);
  gzclose(file);
  const bool nifti1 = read >= 348 && std::memcmp(header + 344, "n+1", 4) == 0;
  const bool nifti2 = read >= 540 && std::memcmp(header + 4, "n+2", 4) == 0;
  if (!nifti1 && !nifti2)
    throw Error(path + ": not a NIfTI file (or a corrupt or truncated one)");
  // sizeof_hdr (348 or 540) tells the byte order.
  std::int32_t size = 0;
  std::memcpy(&size, header, 4);
  const bool swapped = size != (nifti1 ? 348 : 540);
  auto int16At = [&](int at) {
    const unsigned char* b = header + at;
    return std::int16_t(swapped ? (b[0] << 8) | b[1] : (b[1] << 8) | b[0]);
  };
  const int datatype = int16At(nifti1 ? 70 : 12), bitpix = int16At(nifti1 ? 72 : 14);
  const std::map<int, int> bits{{2, 8},    {4, 16},   {8, 32},   {16, 32},   {64, 64},  {256, 8},
                                {512, 16}, {768, 32}, {1024, 64}, {1280, 64}, {1536, 128}};
  const auto expected = bits.find(datatype);
  if (expected == bits.end() || expected->second != bitpix)
    throw Error(path + ": unsupported voxel type (NIfTI datatype " + std::to_string(datatype) + ", " +
                std::to_string(bitpix) + " bits); a labelmap has one integer label per voxel");
}

/// NIfTI with VTK's reader: the transform is sform when its code is set, else qform, else the
/// voxel size alone (Analyze); VTK hands the image over with its slices possibly reversed (qfac)
/// and the matrices adjusted to match, so index -> RAS is matrix * (origin + spacing * index).
Labelmap ReadNifti(const std::string& path)
{
  RequireNiftiHeader(path);
  QuietVtkWarnings quiet;
  vtkNew<vtkNIFTIImageReader> reader;
  if (!reader->CanReadFile(path.c_str()))
    throw Error(path + ": not a NIfTI file (or a corrupt or truncated one)");
  reader->SetFileName(path.c_str());
  reader->UpdateInformation();
  if (reader->GetErrorCode() != 0)
    throw Error(path + ": not a NIfTI file (or a corrupt or truncated one)");
  vtkNIFTIImageHeader* header = reader->GetNIFTIHeader();
  Labelmap map;
  int dimensions = int(header->GetDim(0));
  for (int a = 0; a < 3; ++a)
    map.dims[a] = a < dimensions ? int(header->GetDim(a + 1)) : 1;
  RequireVolume(path, map.dims, dimensions);
  for (int a = 4; a <= std::min(dimensions, 7); ++a)
    if (header->GetDim(a) > 1)
      throw Error(path + ": a " + std::to_string(dimensions) + "-D image (time points or vector voxels); a labelmap has one label per voxel");
  const int type = reader->GetDataScalarType();
  if (type == VTK_FLOAT || type == VTK_DOUBLE)
    throw Error(path + ": a floating-point image, not a labelmap (labels are integers)");
  // NIfTI's integer types; VTK makes others (RGB, complex, unknown codes) vectors, some of absurd length.
  const int niftiTypes[] = {2, 4, 8, 256, 512, 768, 1024, 1280};
  if (std::find(std::begin(niftiTypes), std::end(niftiTypes), int(header->GetDataType())) == std::end(niftiTypes) ||
      reader->GetNumberOfScalarComponents() != 1)
    throw Error(path + ": unsupported voxel type (NIfTI datatype " + std::to_string(header->GetDataType()) +
                "); a labelmap has one integer label per voxel");
  const double slope = header->GetSclSlope(), inter = header->GetSclInter();
  if ((std::isfinite(slope) && slope != 0.0 && slope != 1.0) || (std::isfinite(inter) && slope != 0.0 && inter != 0.0))
    throw Error(path + ": its values are scaled (scl_slope/scl_inter), not labels");

  vtkMatrix4x4* form = nullptr;
  if (header->GetSFormCode() > 0)
    form = reader->GetSFormMatrix();
  else if (header->GetQFormCode() > 0)
    form = reader->GetQFormMatrix();
  else
    map.warnings.push_back(path + ": no sform or qform: the axes are taken as RAS, the origin as 0");
  double spacing[3], origin[3];
  reader->GetDataSpacing(spacing);
  reader->GetDataOrigin(origin);
  // RAS -> LPS negates the first two rows.
  for (int r = 0; r < 3; ++r)
  {
    const double sign = r < 2 ? -1.0 : 1.0;
    for (int c = 0; c < 3; ++c)
    {
      const double f = form ? form->GetElement(r, c) : (r == c ? 1.0 : 0.0);
      map.indexToLPS[4 * r + c] = sign * f * spacing[c];
      map.indexToLPS[4 * r + 3] += sign * f * origin[c];
    }
    map.indexToLPS[4 * r + 3] += sign * (form ? form->GetElement(r, 3) : 0.0);
  }
  map.indexToLPS[15] = 1.0;
  RequireGeometry(path, map.indexToLPS, map.dims);
  RequireMemory(path, map.dims, 1, vtkDataArray::GetDataTypeSize(type));
  RequireData(path, double(map.dims[0]) * map.dims[1] * map.dims[2], vtkDataArray::GetDataTypeSize(type),
              Gzipped(path) ? "gzip" : "raw");
  if (ReadNiftiBytes(path, header, reader->GetQFac() < 0, map))
    return map;

  reader->Update();
  vtkImageData* image = reader->GetOutput();
  vtkDataArray* scalars = image ? image->GetPointData()->GetScalars() : nullptr;
  const std::size_t voxels = std::size_t(map.dims[0]) * map.dims[1] * map.dims[2];
  if (reader->GetErrorCode() != 0 || !scalars || std::size_t(scalars->GetNumberOfTuples()) != voxels)
    throw Error(path + ": corrupt or truncated image data");
  switch (scalars->GetDataType())
  {
    vtkTemplateMacro(ToLabels(static_cast<const VTK_TT*>(scalars->GetVoidPointer(0)), voxels, path, map));
    default:
      throw Error(path + ": unsupported voxel type");
  }
  return map;
}

/// ITK's description of a failure in one line, without the class, its address and the method.
std::string FirstLine(const std::string& text)
{
  std::string line = text.substr(0, text.find('\n'));
  const std::size_t object = line.find("): ");
  if (object != std::string::npos)
    line = line.substr(object + 3);
  for (const std::string method : {"ReadImageInformation: ", "Read: "})
    if (line.rfind(method, 0) == 0)
      line = line.substr(method.size());
  while (!line.empty() && (line.back() == ' ' || line.back() == ':'))
    line.pop_back();
  return line;
}

/// The fields of a NRRD ("key: value") or MetaImage ("Key = value") header, read by hand only for what
/// teem and MetaIO refuse with an unclear message: a 2-D image, a geometry that is not finite.
std::map<std::string, std::string> HeaderFields(const std::string& path, const std::string& separator)
{
  std::ifstream in(path, std::ios::binary);
  std::map<std::string, std::string> fields;
  std::string line;
  for (int n = 0; n < 1000 && std::getline(in, line) && !line.empty(); ++n)
  {
    const std::size_t at = line.find(separator);
    if (at != std::string::npos && line[0] != '#')
      fields[line.substr(0, at)] = line.substr(at + separator.size());
  }
  return fields;
}

/// Every line of the header whose key (before `separator`, trimmed, any case) is `key` must give a number
/// of dimensions from 1 to 16: MetaIO reads NDims numbers for each geometry field, and a huge NDims
/// (anywhere: a later line does not undo an earlier one) hangs it. A MetaImage's ElementDataFile must
/// name one file.
void RequireDimensionFields(const std::string& path, char separator, const std::string& key)
{
  std::ifstream in(path, std::ios::binary);
  std::string line;
  auto trim = [](std::string s) {
    const auto space = [](unsigned char c) { return std::isspace(c) != 0; };
    s.erase(s.begin(), std::find_if_not(s.begin(), s.end(), space));
    s.erase(std::find_if_not(s.rbegin(), s.rend(), space).base(), s.end());
    return s;
  };
  for (int n = 0; n < 1000 && std::getline(in, line); ++n)
  {
    const std::size_t at = line.find(separator);
    if (separator == '=' && !trim(line).empty()) // MetaIO copies keys into fixed buffers: only plain lines
    {
      const std::string key = at == std::string::npos ? std::string() : trim(line.substr(0, at));
      const bool plain = !key.empty() && key.size() <= 64 && line.size() <= 4096 &&
                         std::all_of(key.begin(), key.end(), [](unsigned char c) { return std::isalnum(c) || c == '_'; });
      if (!plain)
        throw Error(path + ": line " + std::to_string(n + 1) + " of the header is not a 'Key = value' line of a MetaImage");
    }
    if (at == std::string::npos || line[0] == '#')
      continue;
    std::string name = trim(line.substr(0, at));
    std::transform(name.begin(), name.end(), name.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    const std::string value = trim(line.substr(at + 1));
    // A MetaImage's data split over a list of files (a '%d' pattern or LIST): MetaIO divided by zero on a
    // malformed pattern (the fuzzer's FPE), and a labelmap is one file.
    if (separator == '=' && name == "elementdatafile" &&
        (value.find('%') != std::string::npos || value == "LIST" || value == "list"))
      throw Error(path + ": the image data is split over several files (ElementDataFile '" + value.substr(0, 24) +
                  "'); a labelmap must be one file or one data file");
    if (separator == '=' && name == "elementdatafile")
      break; // the data follow
    if (name != key)
      continue;
    const bool digits = !value.empty() && value.size() <= 2 &&
                        std::all_of(value.begin(), value.end(), [](unsigned char c) { return std::isdigit(c); });
    if (!digits || std::atoi(value.c_str()) < 1 || std::atoi(value.c_str()) > 16)
      throw Error(path + ": the header's " + trim(line.substr(0, at)).substr(0, 24) + " '" + value.substr(0, 24) +
                  (value.size() > 24 ? "..." : "") + "' is not a number of dimensions; a labelmap must be 3-D");
  }
}

/// Refuses what the header says wrongly for teem and MetaIO (see HeaderFields); returns the data's
/// encoding for RequireData: "raw", "gzip", "text", "hex", or "" (bzip2, a detached data file).
std::string RequireHeader(const std::string& path, bool nrrd)
{
  const auto fields = HeaderFields(path, nrrd ? ": " : " = ");
  const auto dimension = fields.find(nrrd ? "dimension" : "NDims");
  RequireDimensionFields(path, nrrd ? ':' : '=', nrrd ? "dimension" : "ndims");
  if (dimension != fields.end() && std::atoi(dimension->second.c_str()) > 0 && std::atoi(dimension->second.c_str()) < 3)
  {
    const auto sizes = fields.find(nrrd ? "sizes" : "DimSize");
    throw Error(path + ": a " + dimension->second + "-D image (sizes " + (sizes == fields.end() ? "?" : sizes->second) +
                "); a labelmap must be 3-D");
  }
  for (const char* key : {"space directions", "space origin", "spacings", "TransformMatrix", "Rotation", "Orientation",
                          "Offset", "Origin", "Position", "ElementSpacing", "ElementSize"})
  {
    const auto field = fields.find(key);
    if (field == fields.end())
      continue;
    std::string value = field->second;
    std::transform(value.begin(), value.end(), value.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    if (value.find("nan") != std::string::npos || value.find("inf") != std::string::npos)
      throw Error(path + ": the image geometry (" + key + ") is not finite");
  }
  auto field = [&](const char* key) {
    const auto f = fields.find(key);
    std::string value = f == fields.end() ? std::string() : f->second;
    std::transform(value.begin(), value.end(), value.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    while (!value.empty() && std::isspace(static_cast<unsigned char>(value.back())))
      value.pop_back();
    return value;
  };
  if (nrrd)
  {
    if (fields.count("data file") || fields.count("datafile") || EndsWith(path, ".nhdr"))
      return "";
    const std::string encoding = field("encoding");
    if (encoding == "raw")
      return "raw";
    if (encoding == "gzip" || encoding == "gz")
      return "gzip";
    if (encoding == "ascii" || encoding == "text" || encoding == "txt")
      return "text";
    return encoding == "hex" ? "hex" : "";
  }
  if (field("ElementDataFile") != "local")
    return "";
  return field("CompressedData") == "true" ? "gzip" : "raw";
}

std::string MetaData(const itk::MetaDataDictionary& dict, const std::string& key)
{
  std::string value;
  itk::ExposeMetaData<std::string>(dict, key, value);
  return value;
}

/// A .seg.nrrd's segments from the header's SegmentN_Name / _LabelValue / _Layer; Slicer 4's files
/// without label values hold one binary layer per segment.
void ReadSegments(const itk::MetaDataDictionary& dict, Labelmap& map, const std::string& path)
{
  for (int s = 0;; ++s)
  {
    const std::string prefix = "Segment" + std::to_string(s) + "_";
    const std::string name = MetaData(dict, prefix + "Name");
    if (name.empty())
      break;
    LabelmapSegment segment{1, map.layers > 1 ? s : 0};
    for (auto [key, value] : {std::pair{"LabelValue", &segment.label}, std::pair{"Layer", &segment.layer}})
    {
      const std::string text = MetaData(dict, prefix + key);
      if (text.empty())
        continue;
      char* end = nullptr;
      const long v = std::strtol(text.c_str(), &end, 10);
      if (*end != '\0' || v < 0 || v > std::numeric_limits<std::int32_t>::max())
        throw Error(path + ": " + prefix + key + " '" + text + "' is not a label");
      *value = int(v);
    }
    if (segment.layer >= map.layers)
      throw Error(path + ": segment '" + name + "' is in layer " + std::to_string(segment.layer) + " of " +
                  std::to_string(map.layers));
    map.segments[name] = segment;
  }
}

/// While alive, std::cerr prints nothing.
class QuietStderr
{
public:
  QuietStderr() : saved_(std::cerr.rdbuf(nullptr)) {}
  ~QuietStderr() { std::cerr.rdbuf(saved_); }
  QuietStderr(const QuietStderr&) = delete;
  QuietStderr& operator=(const QuietStderr&) = delete;

private:
  std::streambuf* saved_;
};

/// NRRD and MetaImage with ITK, whose geometry is already LPS (ITK turns a NRRD's RAS space into LPS).
Labelmap ReadWithItk(const std::string& path, bool nrrd)
{
  itk::ImageIOBase::Pointer io;
  if (nrrd)
    io = itk::NrrdImageIO::New();
  else
    io = itk::MetaImageIO::New();
  const std::string format = nrrd ? "NRRD" : "MetaImage";
  if (!io->CanReadFile(path.c_str()))
    throw Error(path + ": not a " + format + " file");
  const std::string encoding = RequireHeader(path, nrrd);
  QuietStderr quiet; // MetaIO prints its parse errors to std::cerr
  io->SetFileName(path);
  try
  {
    io->ReadImageInformation();
  }
  catch (const itk::ExceptionObject& e)
  {
    throw Error(path + ": not a valid " + format + " header (" + FirstLine(e.GetDescription()) + ")");
  }
  Labelmap map;
  const int dimensions = int(io->GetNumberOfDimensions());
  for (int a = 0; a < 3; ++a)
    map.dims[a] = a < dimensions ? int(std::min<itk::SizeValueType>(io->GetDimensions(a), std::numeric_limits<int>::max())) : 1;
  RequireVolume(path, map.dims, dimensions);
  if (dimensions > 3)
    throw Error(path + ": a " + std::to_string(dimensions) + "-D image; a labelmap is 3-D");
  map.layers = int(io->GetNumberOfComponents());
  const bool segmentation = EndsWith(path, ".seg.nrrd");
  if (map.layers > 1 && !segmentation)
    throw Error(path + ": " + std::to_string(map.layers) + " values per voxel; a labelmap has one label per voxel");
  const auto component = io->GetComponentType();
  if (component == itk::IOComponentEnum::UNKNOWNCOMPONENTTYPE) // ITK would throw on asking its size
    throw Error(path + ": unknown voxel type");
  if (component == itk::IOComponentEnum::FLOAT || component == itk::IOComponentEnum::DOUBLE)
    throw Error(path + ": a floating-point image, not a labelmap (labels are integers)");
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
      map.indexToLPS[4 * r + c] = io->GetDirection(c)[r] * io->GetSpacing(c);
    map.indexToLPS[4 * r + 3] = io->GetOrigin(r);
  }
  map.indexToLPS[15] = 1.0;
  RequireGeometry(path, map.indexToLPS, map.dims);
  RequireMemory(path, map.dims, map.layers, double(io->GetComponentSize()));
  RequireData(path, double(map.dims[0]) * map.dims[1] * map.dims[2] * map.layers, double(io->GetComponentSize()),
              encoding);
  if (segmentation)
    ReadSegments(io->GetMetaDataDictionary(), map, path);

  const std::size_t values = std::size_t(map.dims[0]) * map.dims[1] * map.dims[2] * map.layers;
  if (std::size_t(io->GetImageSizeInBytes()) != values * io->GetComponentSize())
    throw Error(path + ": unsupported voxel layout");
  itk::ImageIORegion region(3);
  for (int a = 0; a < 3; ++a)
  {
    region.SetIndex(a, 0);
    region.SetSize(a, itk::SizeValueType(map.dims[a]));
  }
  io->SetIORegion(region);
  // Bytes straight into the labels; wider voxels through a buffer.
  std::vector<char> buffer;
  void* target = nullptr;
  if (component == itk::IOComponentEnum::UCHAR)
    ResizeFresh(map.smallLabels, values), target = map.smallLabels.data();
  else
    ResizeFresh(buffer, values * io->GetComponentSize()), target = buffer.data();
  try
  {
    io->Read(target);
  }
  catch (const itk::ExceptionObject& e)
  {
    throw Error(path + ": corrupt or truncated image data (" + FirstLine(e.GetDescription()) + ")");
  }
  const char* data = buffer.data();
  switch (component)
  {
    case itk::IOComponentEnum::UCHAR: break;
    case itk::IOComponentEnum::CHAR: ToLabels(reinterpret_cast<const std::int8_t*>(data), values, path, map); break;
    case itk::IOComponentEnum::USHORT: ToLabels(reinterpret_cast<const std::uint16_t*>(data), values, path, map); break;
    case itk::IOComponentEnum::SHORT: ToLabels(reinterpret_cast<const std::int16_t*>(data), values, path, map); break;
    case itk::IOComponentEnum::UINT: ToLabels(reinterpret_cast<const std::uint32_t*>(data), values, path, map); break;
    case itk::IOComponentEnum::INT: ToLabels(reinterpret_cast<const std::int32_t*>(data), values, path, map); break;
    case itk::IOComponentEnum::ULONG: ToLabels(reinterpret_cast<const unsigned long*>(data), values, path, map); break;
    case itk::IOComponentEnum::LONG: ToLabels(reinterpret_cast<const long*>(data), values, path, map); break;
    case itk::IOComponentEnum::ULONGLONG: ToLabels(reinterpret_cast<const unsigned long long*>(data), values, path, map); break;
    case itk::IOComponentEnum::LONGLONG: ToLabels(reinterpret_cast<const long long*>(data), values, path, map); break;
    default: throw Error(path + ": unsupported voxel type");
  }
  return map;
}

} // namespace

double Labelmap::Spacing(int axis) const
{
  return std::sqrt(indexToLPS[axis] * indexToLPS[axis] + indexToLPS[4 + axis] * indexToLPS[4 + axis] +
                   indexToLPS[8 + axis] * indexToLPS[8 + axis]);
}

Labelmap ReadLabelmap(const std::string& path)
{
  RequireFile(path);
  if (EndsWith(path, ".nii") || EndsWith(path, ".nii.gz"))
    try
    {
      return ReadNifti(path);
    }
    catch (const Error&)
    {
      throw;
    }
    catch (const std::exception& e) // VTK's allocation for a header its checks let through (length_error)
    {
      throw Error(path + ": corrupt or truncated NIfTI file (" + FirstLine(e.what()) + ")");
    }
  const bool nrrd = EndsWith(path, ".nrrd") || EndsWith(path, ".nhdr");
  if (nrrd || EndsWith(path, ".mha") || EndsWith(path, ".mhd"))
    try
    {
      return ReadWithItk(path, nrrd);
    }
    catch (const itk::ExceptionObject& e) // what the checks before each ITK call did not foresee
    {
      throw Error(path + ": not a valid " + (nrrd ? "NRRD" : "MetaImage") + " file (" + FirstLine(e.GetDescription()) + ")");
    }
  throw Error(path + ": not a labelmap file (.nii, .nii.gz, .nrrd, .seg.nrrd, .nhdr, .mha or .mhd)");
}

} // namespace medialabc
