// SPDX-License-Identifier: AGPL-3.0-or-later
// libFuzzer target: ReadLabelmap on every single-file format (the first byte picks the extension:
// .nii, .nii.gz, .nrrd, .seg.nrrd, .mha), then on success, for a small image, the surface of its first
// label (ExtractLabelSurface). Only medialabc::Error may come out, in one line; anything else -- a
// crash, a hang, memory beyond the reader's guard -- is a finding.
#include "FuzzSupport.h"
#include "IO/LabelmapReader.h"
#include "LabelmapSurface.h"
#include "Types.h"

#include <itkImage.h>
#include <itkImageFileWriter.h>
#include <itkMetaDataObject.h>
#include <itkMetaImageIO.h>
#include <itkNiftiImageIO.h>
#include <itkNrrdImageIO.h>
#include <itkVectorImage.h>

#include <vector>

namespace {

const char* const kExtensions[] = {".nii", ".nii.gz", ".nrrd", ".seg.nrrd", ".mha"};
constexpr std::size_t kFormats = sizeof(kExtensions) / sizeof(kExtensions[0]);
constexpr int kSize[3] = {9, 8, 7};

/// Writes `body` to dir/name as a seed, prefixed by the byte that selects format `format`.
void Seed(const std::string& dir, const std::string& name, std::size_t format, const std::string& body)
{
  const std::string bytes = char(format) + body;
  medialabc::fuzz::WriteFile(dir + "/" + name, bytes.data(), bytes.size());
}

/// A 9 x 8 x 7 image: label 1 a box inside, label 2 one voxel; oblique, anisotropic, off the origin.
template <typename Image>
typename Image::Pointer Box()
{
  auto image = Image::New();
  typename Image::RegionType region;
  typename Image::SpacingType spacing;
  typename Image::PointType origin;
  typename Image::DirectionType direction;
  const double c = 0.9, s = std::sqrt(1 - c * c); // turned about the S axis
  const double d[3][3] = {{c, -s, 0}, {s, c, 0}, {0, 0, 1}};
  for (unsigned a = 0; a < 3; ++a)
  {
    region.SetSize(a, kSize[a]);
    spacing[a] = 0.4 + 0.1 * a;
    origin[a] = -10.0 + 3.0 * a;
    for (unsigned b = 0; b < 3; ++b)
      direction[a][b] = d[a][b];
  }
  image->SetRegions(region);
  image->SetSpacing(spacing);
  image->SetOrigin(origin);
  image->SetDirection(direction);
  image->Allocate();
  image->FillBuffer(0);
  auto* p = image->GetBufferPointer();
  for (int k = 2; k < 5; ++k)
    for (int j = 2; j < 6; ++j)
      for (int i = 2; i < 7; ++i)
        p[(k * kSize[1] + j) * kSize[0] + i] = 1;
  p[(5 * kSize[1] + 6) * kSize[0] + 7] = 2;
  return image;
}

/// `image` written by ITK as `ext` (compressed or not) into the scratch folder, read back as bytes.
template <typename Image>
std::string Written(typename Image::Pointer image, itk::ImageIOBase* io, const std::string& ext, bool compress)
{
  const std::string path = medialabc::fuzz::Scratch() + "/seed" + ext;
  auto writer = itk::ImageFileWriter<Image>::New();
  writer->SetFileName(path);
  writer->SetImageIO(io);
  writer->SetUseCompression(compress);
  writer->SetInput(image);
  writer->Update();
  return medialabc::fuzz::ReadFile(path);
}

/// The box in every format and encoding, 8- and 16-bit, and a few headers written by hand.
void MakeCorpus(const std::string& dir)
{
  using Bytes = itk::Image<unsigned char, 3>;
  using Shorts = itk::Image<short, 3>;
  for (int compress = 0; compress < 2; ++compress)
  {
    const std::string suffix = compress ? "-gzip" : "-raw";
    Seed(dir, "box" + suffix + ".nrrd", 2, Written<Bytes>(Box<Bytes>(), itk::NrrdImageIO::New(), ".nrrd", compress));
    Seed(dir, "box16" + suffix + ".nrrd", 2, Written<Shorts>(Box<Shorts>(), itk::NrrdImageIO::New(), ".nrrd", compress));
    Seed(dir, "box" + suffix + ".mha", 4, Written<Bytes>(Box<Bytes>(), itk::MetaImageIO::New(), ".mha", compress));
  }
  Seed(dir, "box.nii", 0, Written<Bytes>(Box<Bytes>(), itk::NiftiImageIO::New(), ".nii", false));
  Seed(dir, "box16.nii", 0, Written<Shorts>(Box<Shorts>(), itk::NiftiImageIO::New(), ".nii", false));
  Seed(dir, "box.nii.gz", 1, Written<Bytes>(Box<Bytes>(), itk::NiftiImageIO::New(), ".nii.gz", true));

  // 3D Slicer's .seg.nrrd: one layer with named segments.
  auto segmentation = Box<Bytes>();
  itk::MetaDataDictionary& dict = segmentation->GetMetaDataDictionary();
  const char* names[] = {"Artery", "Speck"};
  for (int s = 0; s < 2; ++s)
  {
    const std::string key = "Segment" + std::to_string(s) + "_";
    itk::EncapsulateMetaData<std::string>(dict, key + "ID", "Segment_" + std::to_string(s + 1));
    itk::EncapsulateMetaData<std::string>(dict, key + "Name", names[s]);
    itk::EncapsulateMetaData<std::string>(dict, key + "LabelValue", std::to_string(s + 1));
    itk::EncapsulateMetaData<std::string>(dict, key + "Layer", "0");
  }
  Seed(dir, "box.seg.nrrd", 3, Written<Bytes>(segmentation, itk::NrrdImageIO::New(), ".seg.nrrd", true));

  // Text encodings and a RAS space, as hand-written headers give them.
  std::string voxels, text;
  for (int v = 0; v < kSize[0] * kSize[1] * kSize[2]; ++v)
  {
    const int i = v % kSize[0], j = v / kSize[0] % kSize[1], k = v / (kSize[0] * kSize[1]);
    const char label = (i > 1 && i < 7 && j > 1 && j < 6 && k > 1 && k < 5) ? 1 : 0;
    voxels += label;
    text += std::to_string(int(label)) + (i + 1 == kSize[0] ? "\n" : " ");
  }
  Seed(dir, "ras-ascii.nrrd", 2,
       "NRRD0004\ntype: uint8\ndimension: 3\nspace: right-anterior-superior\nsizes: 9 8 7\n"
       "space directions: (0.4,0,0) (0,0.5,0) (0,0,0.6)\nkind: domain domain domain\nencoding: ascii\n"
       "space origin: (1,2,3)\n\n" + text);
  Seed(dir, "lps-raw.nrrd", 2,
       "NRRD0004\ntype: unsigned char\ndimension: 3\nspace: left-posterior-superior\nsizes: 9 8 7\n"
       "space directions: (0.36,0.17,0) (-0.17,0.36,0) (0,0,0.6)\nencoding: raw\nspace origin: (0,0,0)\n\n" + voxels);
  Seed(dir, "transform.mha", 4,
       "ObjectType = Image\nNDims = 3\nBinaryData = True\nBinaryDataByteOrderMSB = False\n"
       "CompressedData = False\nTransformMatrix = 0 1 0 -1 0 0 0 0 1\nOffset = 5 6 7\n"
       "ElementSpacing = 0.4 0.5 0.6\nDimSize = 9 8 7\nElementType = MET_UCHAR\nElementDataFile = LOCAL\n" + voxels);
}

/// Aborts (a libFuzzer finding) unless `message` is one line.
void RequireOneLine(const std::string& message)
{
  if (message.empty() || message.find('\n') != std::string::npos)
  {
    std::cerr << "error message breaks the one-line contract: " << message << "\n";
    std::abort();
  }
}

} // namespace

extern "C" int LLVMFuzzerInitialize(int* argc, char*** argv)
{
  medialabc::fuzz::HandleMakeCorpus(*argc, *argv, MakeCorpus);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  if (size == 0)
    return 0;
  const std::string path = medialabc::fuzz::Scratch() + "/input" + kExtensions[data[0] % kFormats];
  medialabc::fuzz::WriteFile(path, data + 1, size - 1);
  medialabc::Labelmap map;
  try
  {
    map = medialabc::ReadLabelmap(path);
  }
  catch (const medialabc::Error& e)
  {
    medialabc::fuzz::RequireOneLineNaming(e.what(), path);
    return 0;
  }
  // The surface of the first label there is, when the image is small enough to stay fast.
  const double voxels = double(map.dims[0]) * map.dims[1] * map.dims[2] * map.layers;
  if (voxels > 64.0 * 64 * 64)
    return 0;
  medialabc::LabelmapSegment first{0, 0};
  for (int v = 0; v < int(voxels) && first.label == 0; ++v)
    if (const std::int32_t label = map.smallLabels.empty() ? map.labels[std::size_t(v)] : map.smallLabels[std::size_t(v)])
      first = {label, v % map.layers};
  if (first.label == 0)
    return 0;
  try
  {
    medialabc::ExtractLabelSurface(map, first, std::to_string(first.label));
  }
  catch (const medialabc::Error& e)
  {
    RequireOneLine(e.what());
  }
  return 0;
}
