// SPDX-License-Identifier: AGPL-3.0-or-later
// The numbers of a PLY, legacy VTK or ASCII STL file, as text or binary of either byte order.
#pragma once

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>
#include <utility>

namespace medialabc::io {

/// Bytes of a PLY scalar type (int64 and uint64 added for legacy VTK); 0 for a name that is not one.
std::size_t PlyTypeSize(const std::string& t);

bool HostIsLittleEndian();

/// The data of a PLY or legacy VTK file: numbers as ASCII tokens or binary scalars of either byte
/// order, and the keywords between them.
class NumberStream
{
public:
  NumberStream(std::string body, bool binary, bool bigEndian)
    : body_(std::move(body)), binary_(binary), swap_(bigEndian == HostIsLittleEndian())
  {
  }

  /// The next value of scalar `type` (a PLY type name); false at the end of the data or on a malformed token.
  bool Next(const std::string& type, double& value) { return binary_ ? NextBinary(type, value) : NextText(value); }

  /// The next whitespace-separated word; empty at the end of the data.
  std::string Word()
  {
    while (pos_ < body_.size() && std::isspace(static_cast<unsigned char>(body_[pos_])))
      ++pos_;
    const std::size_t start = pos_;
    while (pos_ < body_.size() && !std::isspace(static_cast<unsigned char>(body_[pos_])))
      ++pos_;
    return body_.substr(start, pos_ - start);
  }

  /// The next word, without moving past it.
  std::string PeekWord()
  {
    const std::size_t at = pos_;
    std::string word = Word();
    pos_ = at;
    return word;
  }

  /// In binary data, moves past the end of the current keyword line, where the values start.
  void EndKeywordLine()
  {
    if (!binary_)
      return;
    const std::size_t eol = body_.find('\n', pos_);
    pos_ = eol == std::string::npos ? body_.size() : eol + 1;
  }

  /// Moves past the next empty line (the end of a legacy VTK METADATA block).
  void SkipPastBlankLine()
  {
    const std::size_t blank = body_.find("\n\n", pos_);
    pos_ = blank == std::string::npos ? body_.size() : blank + 2;
  }

  std::size_t Remaining() const { return body_.size() - pos_; }

private:
  bool NextText(double& value)
  {
    const char* start = body_.c_str() + pos_;
    char* end = nullptr;
    value = std::strtod(start, &end);
    pos_ += std::size_t(end - start);
    return end != start;
  }

  bool NextBinary(const std::string& type, double& value)
  {
    const std::size_t n = PlyTypeSize(type);
    if (n == 0 || Remaining() < n)
      return false;
    unsigned char b[8];
    std::memcpy(b, body_.data() + pos_, n);
    pos_ += n;
    if (swap_)
      std::reverse(b, b + n);
    value = Decoded(type, b);
    return true;
  }

  template <class T>
  static double As(const unsigned char* b)
  {
    T v;
    std::memcpy(&v, b, sizeof v);
    return double(v);
  }

  static double Decoded(const std::string& t, const unsigned char* b)
  {
    if (t == "char" || t == "int8")
      return As<std::int8_t>(b);
    if (t == "uchar" || t == "uint8")
      return As<std::uint8_t>(b);
    if (t == "short" || t == "int16")
      return As<std::int16_t>(b);
    if (t == "ushort" || t == "uint16")
      return As<std::uint16_t>(b);
    if (t == "int" || t == "int32")
      return As<std::int32_t>(b);
    if (t == "uint" || t == "uint32")
      return As<std::uint32_t>(b);
    if (t == "int64")
      return As<std::int64_t>(b);
    if (t == "uint64")
      return As<std::uint64_t>(b);
    return t == "double" || t == "float64" ? As<double>(b) : As<float>(b);
  }

  std::string body_;
  bool binary_, swap_;
  std::size_t pos_ = 0;
};

} // namespace medialabc::io
