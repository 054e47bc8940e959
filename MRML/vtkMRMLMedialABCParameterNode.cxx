// SPDX-License-Identifier: AGPL-3.0-or-later
#include "vtkMRMLMedialABCParameterNode.h"

#include "Types.h"

#include <vtkObjectFactory.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <sstream>

vtkStandardNewMacro(vtkMRMLMedialABCParameterNode);

namespace medialabc {

std::string FormatDouble(double v)
{
  char buffer[64];
  const std::to_chars_result r = std::to_chars(buffer, buffer + sizeof(buffer), v);
  return std::string(buffer, r.ptr);
}

bool ParseDouble(const std::string& text, double& v)
{
  const char* begin = text.data();
  const char* end = text.data() + text.size();
  if (begin != end && *begin == '+')
    ++begin;
  const std::from_chars_result r = std::from_chars(begin, end, v);
  return begin != end && r.ec == std::errc() && r.ptr == end && std::isfinite(v);
}

std::string XMLAttributeEncode(const std::string& text)
{
  std::string out;
  for (char c : text)
    switch (c)
    {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  return out;
}

} // namespace medialabc

namespace {

const char* const kDeltaMinModeNames[] = {"Auto", "Value"};
const char* const kThetaMaxModeNames[] = {"Percentile", "Degrees"};
const char* const kAssignmentNames[] = {"Nearest", "Paper"};

template <std::size_t N>
int FromString(const char* const (&names)[N], const char* name)
{
  for (std::size_t i = 0; name && i < N; ++i)
    if (std::strcmp(names[i], name) == 0)
      return int(i);
  return -1;
}

const char* Bool(bool b) { return b ? "true" : "false"; }

/// Slicer's parameterN attribute separates name and value by the first space, so the name is %-encoded.
std::string EncodeParameterName(const std::string& name)
{
  std::string out;
  for (char c : name)
    out += c == '%' ? "%25" : c == ' ' ? "%20" : std::string(1, c);
  return out;
}

std::string DecodeParameterName(const std::string& name)
{
  std::string out;
  for (std::size_t i = 0; i < name.size(); ++i)
    if (name.compare(i, 3, "%20") == 0)
      out += ' ', i += 2;
    else if (name.compare(i, 3, "%25") == 0)
      out += '%', i += 2;
    else
      out += name[i];
  return out;
}

medialabc::Error BadValue(const std::string& name, const std::string& value, const std::string& expected)
{
  return medialabc::Error("parameter node: " + name + " must be " + expected + ", got '" + value + "'");
}

} // namespace

const char* vtkMRMLMedialABCParameterNode::GetDeltaMinModeAsString(int mode)
{
  return mode >= 0 && mode < DeltaMinMode_Last ? kDeltaMinModeNames[mode] : nullptr;
}
const char* vtkMRMLMedialABCParameterNode::GetThetaMaxModeAsString(int mode)
{
  return mode >= 0 && mode < ThetaMaxMode_Last ? kThetaMaxModeNames[mode] : nullptr;
}
const char* vtkMRMLMedialABCParameterNode::GetAssignmentAsString(int assignment)
{
  return assignment >= 0 && assignment < Assignment_Last ? kAssignmentNames[assignment] : nullptr;
}
int vtkMRMLMedialABCParameterNode::GetDeltaMinModeFromString(const char* name) { return FromString(kDeltaMinModeNames, name); }
int vtkMRMLMedialABCParameterNode::GetThetaMaxModeFromString(const char* name) { return FromString(kThetaMaxModeNames, name); }
int vtkMRMLMedialABCParameterNode::GetAssignmentFromString(const char* name) { return FromString(kAssignmentNames, name); }

void vtkMRMLMedialABCParameterNode::SetID(const std::string& id)
{
  if (id != this->ID)
  {
    this->ID = id;
    this->Modified();
  }
}

void vtkMRMLMedialABCParameterNode::SetName(const std::string& name)
{
  if (name != this->Name)
  {
    this->Name = name;
    this->Modified();
  }
}

void vtkMRMLMedialABCParameterNode::SetNoTerritorySegments(const std::vector<int>& segments)
{
  std::vector<int> sorted = segments;
  std::sort(sorted.begin(), sorted.end());
  sorted.erase(std::unique(sorted.begin(), sorted.end()), sorted.end());
  if (sorted != this->NoTerritorySegments)
  {
    this->NoTerritorySegments = sorted;
    this->Modified();
  }
}

void vtkMRMLMedialABCParameterNode::AddNoTerritorySegment(int segment)
{
  std::vector<int> s = this->NoTerritorySegments;
  s.push_back(segment);
  this->SetNoTerritorySegments(s);
}

void vtkMRMLMedialABCParameterNode::RemoveNoTerritorySegment(int segment)
{
  std::vector<int> s = this->NoTerritorySegments;
  s.erase(std::remove(s.begin(), s.end(), segment), s.end());
  this->SetNoTerritorySegments(s);
}

void vtkMRMLMedialABCParameterNode::SetNthNodeReferenceID(const std::string& role, int n, const std::string& id)
{
  if (role.empty() || n < 0)
    return;
  std::vector<std::string>& ids = this->References[role];
  if (id.empty())
  {
    if (n < int(ids.size()))
      ids.erase(ids.begin() + n);
  }
  else if (n < int(ids.size()))
  {
    if (ids[n] == id)
      return;
    ids[n] = id;
  }
  else
    ids.push_back(id);
  if (ids.empty())
    this->References.erase(role);
  this->Modified();
}

void vtkMRMLMedialABCParameterNode::AddNodeReferenceID(const std::string& role, const std::string& id)
{
  this->SetNthNodeReferenceID(role, this->GetNumberOfNodeReferences(role), id);
}

void vtkMRMLMedialABCParameterNode::RemoveNodeReferenceIDs(const std::string& role)
{
  if (this->References.erase(role) > 0)
    this->Modified();
}

int vtkMRMLMedialABCParameterNode::GetNumberOfNodeReferences(const std::string& role) const
{
  const auto it = this->References.find(role);
  return it == this->References.end() ? 0 : int(it->second.size());
}

std::string vtkMRMLMedialABCParameterNode::GetNthNodeReferenceID(const std::string& role, int n) const
{
  const auto it = this->References.find(role);
  if (it == this->References.end() || n < 0 || n >= int(it->second.size()))
    return {};
  return it->second[n];
}

std::vector<std::string> vtkMRMLMedialABCParameterNode::GetReferenceRoles() const
{
  std::vector<std::string> roles;
  for (const auto& r : this->References)
    roles.push_back(r.first);
  return roles;
}

std::map<std::string, std::string> vtkMRMLMedialABCParameterNode::Parameters() const
{
  using medialabc::FormatDouble;
  std::string segments;
  for (int s : this->NoTerritorySegments)
    segments += (segments.empty() ? "" : " ") + std::to_string(s);
  return {{"DeltaMinMode", GetDeltaMinModeAsString(this->DeltaMinMode)},
          {"DeltaMin", FormatDouble(this->DeltaMin)},
          {"ThetaMaxMode", GetThetaMaxModeAsString(this->ThetaMaxMode)},
          {"ThetaMaxPercentile", FormatDouble(this->ThetaMaxPercentile)},
          {"ThetaMaxDegrees", FormatDouble(this->ThetaMaxDegrees)},
          {"Assignment", GetAssignmentAsString(this->Assignment)},
          {"Prune", Bool(this->Prune)},
          {"Recenter", Bool(this->Recenter)},
          {"Repair", Bool(this->Repair)},
          {"NoTerritorySegments", segments}};
}

void vtkMRMLMedialABCParameterNode::SetParameter(const std::string& name, const std::string& value)
{
  // The ranges `medialabc run` accepts: a scene file is input like any other.
  auto number = [&](double& out, double low, double high, bool lowOpen, bool highOpen, const char* expected) {
    if (!medialabc::ParseDouble(value, out) || out < low || out > high || (lowOpen && out == low) || (highOpen && out == high))
      throw BadValue(name, value, expected);
  };
  auto boolean = [&](bool& out) {
    if (value != "true" && value != "false")
      throw BadValue(name, value, "true or false");
    out = value == "true";
  };
  auto enumeration = [&](int v, const std::string& expected) {
    if (v < 0)
      throw BadValue(name, value, expected);
    return v;
  };
  double d = 0.0;
  bool b = false;
  if (name == "DeltaMinMode")
    this->SetDeltaMinMode(enumeration(GetDeltaMinModeFromString(value.c_str()), "Auto or Value"));
  else if (name == "DeltaMin")
    number(d, 0.0, 1e9, false, false, "a length >= 0 mm"), this->SetDeltaMin(d);
  else if (name == "ThetaMaxMode")
    this->SetThetaMaxMode(enumeration(GetThetaMaxModeFromString(value.c_str()), "Percentile or Degrees"));
  else if (name == "ThetaMaxPercentile")
    number(d, 0.0, 100.0, true, true, "a percentile strictly between 0 and 100"), this->SetThetaMaxPercentile(d);
  else if (name == "ThetaMaxDegrees")
    number(d, 0.0, 180.0, true, false, "an angle in (0, 180] degrees"), this->SetThetaMaxDegrees(d);
  else if (name == "Assignment")
    this->SetAssignment(enumeration(GetAssignmentFromString(value.c_str()), "Nearest or Paper"));
  else if (name == "Prune")
    boolean(b), this->SetPrune(b);
  else if (name == "Recenter")
    boolean(b), this->SetRecenter(b);
  else if (name == "Repair")
    boolean(b), this->SetRepair(b);
  else if (name == "NoTerritorySegments")
  {
    std::vector<int> segments;
    std::istringstream in(value);
    for (std::string item; in >> item;)
    {
      if (!medialabc::ParseDouble(item, d) || d < 0 || d != std::floor(d) || d > 1e9)
        throw BadValue(name, value, "SegmentIds (integers >= 0) separated by spaces");
      segments.push_back(int(d));
    }
    this->SetNoTerritorySegments(segments);
  }
}

void vtkMRMLMedialABCParameterNode::WriteXML(ostream& of, int nIndent)
{
  using medialabc::XMLAttributeEncode;
  const vtkIndent indent(nIndent);
  if (!this->ID.empty())
    of << indent << " id=\"" << XMLAttributeEncode(this->ID) << "\"";
  of << indent << " name=\"" << XMLAttributeEncode(this->Name) << "\"";
  of << indent << " hideFromEditors=\"true\"";
  of << indent << " selectable=\"true\"";
  of << indent << " selected=\"false\"";
  std::string references;
  for (const auto& [role, ids] : this->References)
  {
    references += role + ":";
    for (std::size_t i = 0; i < ids.size(); ++i)
      references += (i ? " " : "") + ids[i];
    references += ";";
  }
  if (!references.empty())
    of << indent << " references=\"" << XMLAttributeEncode(references) << "\"";
  of << indent << " ModuleName=\"" << GetModuleName() << "\"";
  int i = 0;
  for (const auto& [name, value] : this->Parameters())
    of << indent << " parameter" << i++ << "=\"" << XMLAttributeEncode(EncodeParameterName(name) + " " + value) << "\"";
}

void vtkMRMLMedialABCParameterNode::ReadXMLAttributes(const char** atts)
{
  this->References.clear();
  for (; atts && atts[0] && atts[1]; atts += 2)
  {
    const std::string name = atts[0], value = atts[1];
    if (name == "id")
      this->SetID(value);
    else if (name == "name")
      this->SetName(value);
    else if (name.rfind("parameter", 0) == 0)
    {
      const std::size_t space = value.find(' ');
      this->SetParameter(DecodeParameterName(value.substr(0, space)),
                         space == std::string::npos ? std::string() : value.substr(space + 1));
    }
    else if (name == "references")
    {
      // role:id1 id2;role2:id3;
      std::istringstream in(value);
      for (std::string item; std::getline(in, item, ';');)
      {
        const std::size_t colon = item.find(':');
        if (colon == std::string::npos)
          continue;
        std::istringstream ids(item.substr(colon + 1));
        for (std::string id; ids >> id;)
          this->References[item.substr(0, colon)].push_back(id);
      }
    }
  }
  this->Modified();
}

void vtkMRMLMedialABCParameterNode::CopyContent(vtkMRMLMedialABCParameterNode* source)
{
  if (!source || source == this)
    return;
  this->DeltaMinMode = source->DeltaMinMode;
  this->DeltaMin = source->DeltaMin;
  this->ThetaMaxMode = source->ThetaMaxMode;
  this->ThetaMaxPercentile = source->ThetaMaxPercentile;
  this->ThetaMaxDegrees = source->ThetaMaxDegrees;
  this->Assignment = source->Assignment;
  this->Prune = source->Prune;
  this->Recenter = source->Recenter;
  this->Repair = source->Repair;
  this->NoTerritorySegments = source->NoTerritorySegments;
  this->References = source->References;
  this->Modified();
}

void vtkMRMLMedialABCParameterNode::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ID: " << this->ID << "\n" << indent << "Name: " << this->Name << "\n";
  for (const auto& [name, value] : this->Parameters())
    os << indent << name << ": " << value << "\n";
  for (const auto& [role, ids] : this->References)
  {
    os << indent << "Reference " << role << ":";
    for (const std::string& id : ids)
      os << " " << id;
    os << "\n";
  }
}
