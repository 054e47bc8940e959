// SPDX-License-Identifier: AGPL-3.0-or-later
#include "OutputFolder.h"

#include "Types.h"

#include <nlohmann/json.hpp>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <set>
#include <sstream>

namespace medialabc {
namespace {

namespace fs = std::filesystem;

/// The absolute path with `.`, `..` and symlinks resolved as far as it exists.
fs::path Resolve(const std::string& path)
{
  std::error_code ec;
  fs::path p = fs::weakly_canonical(fs::absolute(path), ec);
  if (ec)
    p = fs::absolute(path).lexically_normal();
  while (p.filename().empty() && p != p.root_path()) // "a/b/" -> "a/b"
    p = p.parent_path();
  return p;
}

/// `inner` is `outer` or lies inside it (both resolved).
bool Within(const fs::path& inner, const fs::path& outer)
{
  auto i = inner.begin();
  for (auto o = outer.begin(); o != outer.end(); ++i, ++o)
    if (i == inner.end() || *i != *o)
      return false;
  return true;
}

/// A manifest path MedialABC could have written: relative, without "..", not the manifest itself.
bool IsOwnPath(const std::string& p)
{
  const fs::path path(p);
  if (p.empty() || path.is_absolute() || p == kOutputManifest)
    return false;
  for (const fs::path& part : path)
    if (part == ".." || part == "." || part.empty())
      return false;
  return true;
}

struct Manifest
{
  std::string generator;
  std::vector<std::string> files;
};

/// The folder's manifest if it holds a valid one (a hostile one, naming paths outside the folder, is none).
std::optional<Manifest> ReadManifest(const fs::path& dir)
{
  std::error_code ec;
  const fs::path file = dir / kOutputManifest;
  if (!fs::is_regular_file(fs::symlink_status(file, ec)) || fs::file_size(file, ec) > (16u << 20))
    return std::nullopt;
  try
  {
    std::ifstream in(file);
    const nlohmann::json j = nlohmann::json::parse(in);
    Manifest m;
    m.generator = j.at("generator").get<std::string>();
    if (m.generator.rfind("medialabc", 0) != 0)
      return std::nullopt;
    for (const auto& f : j.at("files"))
    {
      m.files.push_back(f.get<std::string>());
      if (!IsOwnPath(m.files.back()))
        return std::nullopt;
    }
    return m;
  }
  catch (const std::exception&)
  {
    return std::nullopt;
  }
}

/// Whether `file` is the JSON answer `medialabc query` writes (its "result", "obstructions", "union").
bool IsQueryAnswer(const fs::path& file)
{
  std::error_code ec;
  if (fs::file_size(file, ec) > (16u << 20) || ec)
    return false;
  try
  {
    std::ifstream in(file);
    const nlohmann::json j = nlohmann::json::parse(in);
    return j.is_object() && j.contains("result") && j.contains("obstructions") && j.contains("union");
  }
  catch (const std::exception&)
  {
    return false;
  }
}

/// What a MedialABC output written before manifests existed holds: a result folder (summary.json by
/// "medialabc ..."), a phantom (truth.json by "medialabc-phantom"), a query folder (query.json beside
/// at_risk.vtu) or a scene (Scene.mrml with the MedialABC parameter node, and its Data/). Only the files
/// MedialABC writes there count as its own.
std::optional<Manifest> LegacyManifest(const fs::path& dir)
{
  std::error_code ec;
  auto has = [&](const char* name) { return fs::is_regular_file(fs::symlink_status(dir / name, ec)); };
  auto generator = [&](const char* name) { // of a JSON file MedialABC wrote, or empty
    try
    {
      if (fs::file_size(dir / name, ec) > (16u << 20))
        return std::string();
      std::ifstream in(dir / name);
      const nlohmann::json j = nlohmann::json::parse(in);
      return j.is_object() && j.contains("generator") && j["generator"].is_string() ? j["generator"].get<std::string>()
                                                                                     : std::string();
    }
    catch (const std::exception&)
    {
      return std::string();
    }
  };
  Manifest m;
  if (has("summary.json") && generator("summary.json").rfind("medialabc", 0) == 0)
  {
    m.generator = "medialabc run (before manifests)";
    for (const char* f : {"centerline.vtp", "arteries.vtp", "lv_territories.vtu", "lv_territories.vtp", "segments.tsv",
                          "segments.schema.tsv", "summary.json"})
      if (has(f))
        m.files.push_back(f);
    return m;
  }
  if (has("truth.json") && generator("truth.json") == "medialabc-phantom")
  {
    m.generator = "medialabc-phantom (before manifests)";
    for (const char* f : {"lca.stl", "rca.stl", "lv.stl", "truth.json", "labelmap.json"})
      if (has(f))
        m.files.push_back(f);
    return m;
  }
  if (has("query.json") && has("at_risk.vtu") && IsQueryAnswer(dir / "query.json"))
    return Manifest{"medialabc query (before manifests)", {"at_risk.vtu", "query.json"}};
  if (has("Scene.mrml") && fs::file_size(dir / "Scene.mrml", ec) <= (64u << 20) &&
      !fs::is_symlink(fs::symlink_status(dir / "Data", ec)))
  {
    std::ifstream in(dir / "Scene.mrml");
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (text.find("ModuleName=\"MedialABC\"") == std::string::npos)
      return std::nullopt;
    m.generator = "medialabc scene (before manifests)";
    m.files.push_back("Scene.mrml");
    for (fs::directory_iterator it(dir / "Data", ec), end; !ec && it != end; it.increment(ec))
      if (it->is_regular_file(ec))
        m.files.push_back("Data/" + it->path().filename().string());
    return m;
  }
  return std::nullopt;
}

void WriteManifest(const fs::path& dir, const std::string& generator, const std::vector<std::string>& files)
{
  const nlohmann::json j = {{"generator", generator}, {"files", files}};
  std::ofstream out(dir / kOutputManifest);
  out << j.dump(1) << '\n';
  out.close();
  if (!out)
    throw Error((dir / kOutputManifest).string() + ": could not be written");
}

/// Every non-folder entry under `dir` (symlinks not followed), relative to it, the manifest excluded.
std::vector<std::string> FilesUnder(const fs::path& dir)
{
  std::vector<std::string> files;
  std::error_code ec;
  for (fs::recursive_directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec))
    if (!it->is_directory(ec) || it->is_symlink(ec))
    {
      const std::string rel = fs::relative(it->path(), dir, ec).generic_string();
      if (rel != kOutputManifest)
        files.push_back(rel);
    }
  if (ec)
    throw Error(dir.string() + ": cannot be listed (" + ec.message() + ")");
  std::sort(files.begin(), files.end());
  return files;
}

enum class Existing
{
  None,      // nothing there
  Empty,     // an empty folder
  OwnOnly,   // a MedialABC output and nothing else
  OwnShared, // a MedialABC output with other files added
  Foreign    // a folder with files of its own and no manifest
};

Existing Classify(const fs::path& target, std::optional<Manifest>* manifest = nullptr)
{
  std::error_code ec;
  if (!fs::exists(fs::symlink_status(target, ec)))
    return Existing::None;
  if (fs::is_empty(target, ec) && !ec)
    return Existing::Empty;
  std::optional<Manifest> m = fs::exists(fs::symlink_status(target / kOutputManifest, ec)) ? ReadManifest(target)
                                                                                         : LegacyManifest(target);
  if (!m)
    return Existing::Foreign;
  const std::set<std::string> own(m->files.begin(), m->files.end());
  bool others = false;
  for (const std::string& f : FilesUnder(target))
    others = others || !own.count(f);
  if (manifest)
    *manifest = std::move(m);
  return others ? Existing::OwnShared : Existing::OwnOnly;
}

bool ProcessRunning(long pid)
{
  return pid > 0 && (kill(pid_t(pid), 0) == 0 || errno == EPERM);
}

/// `name` is `stem` + `tag` + a process id; returns the id or -1.
long LeftoverPid(const std::string& name, const std::string& stem, const std::string& tag)
{
  const std::string prefix = stem + tag;
  if (name.size() <= prefix.size() || name.size() > prefix.size() + 10 || name.compare(0, prefix.size(), prefix) != 0)
    return -1;
  const std::string digits = name.substr(prefix.size());
  if (!std::all_of(digits.begin(), digits.end(), [](unsigned char c) { return std::isdigit(c); }))
    return -1;
  return std::stol(digits);
}

/// A leftover MedialABC wrote: an empty folder or one holding a manifest.
bool IsOwnLeftover(const fs::path& p)
{
  std::error_code ec;
  if (!fs::is_directory(fs::symlink_status(p, ec)))
    return false;
  return (fs::is_empty(p, ec) && !ec) || fs::is_regular_file(fs::symlink_status(p / kOutputManifest, ec));
}

/// Swaps two paths atomically; false where the filesystem cannot (then nothing changed).
bool Exchange(const fs::path& a, const fs::path& b)
{
  return ::renameat2(AT_FDCWD, a.c_str(), AT_FDCWD, b.c_str(), RENAME_EXCHANGE) == 0;
}

/// Whether a folder on the way from `root` to `rel` is a symlink (it could lead outside the folder).
bool ThroughSymlink(const fs::path& root, const fs::path& rel)
{
  std::error_code ec;
  fs::path at = root;
  for (const fs::path& part : rel.parent_path())
    if (fs::is_symlink(fs::symlink_status(at /= part, ec)))
      return true;
  return false;
}

/// Creates the folders of `rel` under `root`, refusing to go through a symlink (which could lead
/// outside the output folder).
void MakeParents(const fs::path& root, const fs::path& rel)
{
  if (ThroughSymlink(root, rel))
    throw Error((root / rel).string() + ": lies behind a symlink, where MedialABC writes into a folder");
  std::error_code ec;
  fs::create_directories((root / rel).parent_path(), ec);
  if (ec)
    throw Error((root / rel).parent_path().string() + ": cannot be created (" + ec.message() + ")");
}

/// Removes `rel`'s now-empty parent folders up to (not including) `root`.
void RemoveEmptyParents(const fs::path& root, fs::path rel)
{
  std::error_code ec;
  for (rel = rel.parent_path(); !rel.empty(); rel = rel.parent_path())
    if (!fs::is_empty(root / rel, ec) || ec || !fs::remove(root / rel, ec))
      return;
}

/// Moves the files of `tmp` into `target`, which holds files that are not MedialABC's: MedialABC's
/// earlier files go first, the manifest comes last, nothing else is touched.
void Merge(const fs::path& tmp, const fs::path& target, const std::optional<Manifest>& old,
           const std::vector<std::string>& files)
{
  std::error_code ec;
  if (old)
  {
    fs::remove(target / kOutputManifest, ec); // a half-merged folder must not look like a result
    const std::set<std::string> fresh(files.begin(), files.end());
    for (const std::string& f : old->files)
      if (!fresh.count(f) && !ThroughSymlink(target, f) && !fs::is_directory(fs::symlink_status(target / f, ec)) &&
          fs::remove(target / f, ec))
        RemoveEmptyParents(target, f);
  }
  for (const std::string& f : files)
  {
    MakeParents(target, f);
    if (fs::is_directory(fs::symlink_status(target / f, ec)))
      throw Error((target / f).string() + ": is a folder, where MedialABC writes a file");
    fs::rename(tmp / f, target / f, ec);
    if (ec)
      throw Error((target / f).string() + ": cannot be written (" + ec.message() + ")");
  }
  fs::rename(tmp / kOutputManifest, target / kOutputManifest, ec);
  if (ec)
    throw Error((target / kOutputManifest).string() + ": cannot be written (" + ec.message() + ")");
}

} // namespace

void RequireOutputFolder(const std::string& dir, const OutputPolicy& policy)
{
  if (dir.empty())
    throw Error("the output folder name is empty");
  const fs::path target = Resolve(dir);
  if (target == target.root_path())
    throw Error(dir + ": the root of the filesystem cannot be an output folder");
  std::error_code ec;
  const fs::file_status status = fs::status(target, ec);
  if (fs::exists(status) && !fs::is_directory(status))
    throw Error(dir + ": exists and is not a folder (a file or a device cannot be an output folder)");
  // Inputs that are files (a mesh given as data carries only a name); the file may be a symlink.
  for (const std::string& input : policy.inputs)
    if (!input.empty() && fs::exists(fs::symlink_status(input, ec)) && (Within(Resolve(input), target) ||
                           Within(Resolve(fs::absolute(input).parent_path().string()) / fs::path(input).filename(), target)))
      throw Error(dir + ": holds the input " + input + " (an input's folder is never an output folder)");
  for (const std::string& other : policy.apart)
    if (!other.empty() && (Within(Resolve(other), target) || Within(target, Resolve(other))))
      throw Error(dir + ": is, holds or lies inside " + other +
                  " (each output folder, and a scene read, must be a folder apart from the others)");
  if (fs::exists(status) && !policy.force && Classify(target) == Existing::Foreign)
    throw Error(dir + ": exists and is not a MedialABC output folder (choose a new folder, or --force to add "
                      "MedialABC's files to it without touching the others)");
}

void CleanUpLeftovers(const std::string& dir)
{
  const fs::path target = Resolve(dir);
  const fs::path parent = target.parent_path();
  const std::string stem = target.filename().string();
  std::error_code ec;
  std::vector<fs::path> partial, old;
  for (fs::directory_iterator it(parent, ec), end; !ec && it != end; it.increment(ec))
  {
    const std::string name = it->path().filename().string();
    const long p = LeftoverPid(name, stem, ".partial-"), o = LeftoverPid(name, stem, ".old-");
    if (p > 0 && (p == long(getpid()) || !ProcessRunning(p)) && IsOwnLeftover(it->path()))
      partial.push_back(it->path());
    if (o > 0 && (o == long(getpid()) || !ProcessRunning(o)) && IsOwnLeftover(it->path()))
      old.push_back(it->path());
  }
  for (const fs::path& p : partial)
    fs::remove_all(p, ec);
  for (const fs::path& o : old)
    if (!fs::exists(fs::symlink_status(target, ec)))
      fs::rename(o, target, ec); // the earlier result, back in place
    else
      fs::remove_all(o, ec);
}

void WriteOutputFolder(const std::string& dir, const std::string& generator,
                       const std::function<void(const std::string&)>& write, const OutputPolicy& policy)
{
  RequireOutputFolder(dir, policy);
  const fs::path target = Resolve(dir);
  std::error_code ec;
  fs::create_directories(target.parent_path(), ec);
  if (ec)
    throw Error(dir + ": cannot create the folder it goes in (" + ec.message() + ")");
  CleanUpLeftovers(dir);
  const std::string pid = std::to_string(getpid());
  const fs::path tmp = target.string() + ".partial-" + pid;
  if (!fs::create_directory(tmp, ec))
    throw Error(dir + ": cannot create the output folder (" + (ec ? ec.message() : tmp.string() + " exists") + ")");
  try
  {
    WriteManifest(tmp, generator + " (partial)", {}); // marks the leftover of a killed run as MedialABC's
    write(tmp.string());
    const std::vector<std::string> files = FilesUnder(tmp);
    WriteManifest(tmp, generator, files);
    std::optional<Manifest> old;
    const Existing existing = Classify(target, &old);
    if (existing == Existing::None)
    {
      fs::rename(tmp, target, ec);
      if (ec)
        throw Error(dir + ": cannot be written (" + ec.message() + ")");
    }
    else if (existing == Existing::Empty || existing == Existing::OwnOnly)
    {
      if (!Exchange(tmp, target))
      {
        const fs::path saved = target.string() + ".old-" + pid;
        fs::rename(target, saved, ec);
        if (!ec)
          fs::rename(tmp, target, ec);
        if (ec)
        {
          std::error_code back;
          fs::rename(saved, target, back);
          throw Error(dir + ": cannot be replaced (" + ec.message() + ")");
        }
        fs::remove_all(saved, ec);
      }
    }
    else if (existing == Existing::OwnShared || policy.force)
    {
      if (!policy.force) // a user's file added to MedialABC's folder is never replaced unasked
        for (const std::string& f : files)
          if (fs::exists(fs::symlink_status(target / f, ec)) &&
              std::find(old->files.begin(), old->files.end(), f) == old->files.end())
            throw Error((target / f).string() + ": a file MedialABC did not write is in the way (--force replaces it)");
      Merge(tmp, target, old, files);
    }
    else // a stranger's files appeared since RequireOutputFolder
      throw Error(dir + ": exists and is not a MedialABC output folder");
    fs::remove_all(tmp, ec);
  }
  catch (...)
  {
    fs::remove_all(tmp, ec);
    throw;
  }
}

} // namespace medialabc
