// SPDX-License-Identifier: AGPL-3.0-or-later
// Output folders never cost a user a file: what may be an output, how it is replaced, leftovers.
#include "OutputFolder.h"
#include "Types.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

using namespace medialabc;
namespace fs = std::filesystem;

namespace {

const std::string kDeadPid = "999999999"; // above Linux's pid_max: no such process

std::string Slurp(const fs::path& p)
{
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void Put(const fs::path& p, const std::string& text)
{
  fs::create_directories(p.parent_path());
  std::ofstream(p) << text;
}

/// A fresh folder per test under the build tree's temporary space.
struct OutputFolderTest : ::testing::Test
{
  fs::path root;
  void SetUp() override
  {
    root = fs::temp_directory_path() /
           ("medialabc-output-" + std::to_string(getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(root);
    fs::create_directories(root);
  }
  void TearDown() override { fs::remove_all(root); }
  /// Writes a.txt (and, when `withB`, sub/b.txt) as a run would.
  static std::function<void(const std::string&)> Writer(const std::string& text, bool withB = true)
  {
    return [=](const std::string& dir) {
      Put(fs::path(dir) / "a.txt", text);
      if (withB)
        Put(fs::path(dir) / "sub" / "b.txt", text);
    };
  }
  bool NoLeftovers() const
  {
    for (const auto& e : fs::directory_iterator(root))
      if (e.path().filename().string().find(".partial-") != std::string::npos ||
          e.path().filename().string().find(".old-") != std::string::npos)
        return false;
    return true;
  }
};

} // namespace

TEST_F(OutputFolderTest, NewFolderHoldsTheFilesAndTheManifest)
{
  WriteOutputFolder((root / "out").string(), "medialabc test", Writer("1"));
  EXPECT_EQ(Slurp(root / "out" / "a.txt"), "1");
  EXPECT_EQ(Slurp(root / "out" / "sub" / "b.txt"), "1");
  const std::string manifest = Slurp(root / "out" / kOutputManifest);
  EXPECT_NE(manifest.find("\"medialabc test\""), std::string::npos);
  EXPECT_NE(manifest.find("\"sub/b.txt\""), std::string::npos);
  EXPECT_TRUE(NoLeftovers());
}

TEST_F(OutputFolderTest, AFailedWriteLeavesTheEarlierResultAndNothingElse)
{
  WriteOutputFolder((root / "out").string(), "medialabc test", Writer("1"));
  EXPECT_THROW(WriteOutputFolder((root / "out").string(), "medialabc test",
                                 [](const std::string& dir) {
                                   Put(fs::path(dir) / "a.txt", "half");
                                   throw Error("the run failed");
                                 }),
               Error);
  EXPECT_EQ(Slurp(root / "out" / "a.txt"), "1");
  EXPECT_TRUE(NoLeftovers());
  EXPECT_THROW(WriteOutputFolder((root / "fresh").string(), "medialabc test",
                                 [](const std::string&) { throw Error("the run failed"); }),
               Error);
  EXPECT_FALSE(fs::exists(root / "fresh"));
  EXPECT_TRUE(NoLeftovers());
}

TEST_F(OutputFolderTest, OwnFolderIsReplacedWholeAndItsStaleFilesGo)
{
  WriteOutputFolder((root / "out").string(), "medialabc test", Writer("1"));
  WriteOutputFolder((root / "out").string(), "medialabc test", Writer("2", false));
  EXPECT_EQ(Slurp(root / "out" / "a.txt"), "2");
  EXPECT_FALSE(fs::exists(root / "out" / "sub"));
  EXPECT_TRUE(NoLeftovers());
}

TEST_F(OutputFolderTest, AStrangersFolderIsRefusedAndWithForceKeepsItsFiles)
{
  Put(root / "theirs" / "notes.txt", "keep");
  Put(root / "theirs" / "sub" / "mine.txt", "keep too");
  EXPECT_THROW(WriteOutputFolder((root / "theirs").string(), "medialabc test", Writer("1")), Error);
  EXPECT_FALSE(fs::exists(root / "theirs" / "a.txt"));
  OutputPolicy force;
  force.force = true;
  WriteOutputFolder((root / "theirs").string(), "medialabc test", Writer("1"), force);
  EXPECT_EQ(Slurp(root / "theirs" / "a.txt"), "1");
  EXPECT_EQ(Slurp(root / "theirs" / "notes.txt"), "keep");
  EXPECT_EQ(Slurp(root / "theirs" / "sub" / "mine.txt"), "keep too");
  // Now MedialABC's: the next write needs no force, replaces only MedialABC's files, drops its stale ones.
  WriteOutputFolder((root / "theirs").string(), "medialabc test", Writer("2", false));
  EXPECT_EQ(Slurp(root / "theirs" / "a.txt"), "2");
  EXPECT_FALSE(fs::exists(root / "theirs" / "sub" / "b.txt"));
  EXPECT_EQ(Slurp(root / "theirs" / "sub" / "mine.txt"), "keep too");
  EXPECT_EQ(Slurp(root / "theirs" / "notes.txt"), "keep");
  EXPECT_TRUE(NoLeftovers());
}

TEST_F(OutputFolderTest, AUsersFileInMedialABCsFolderIsNotReplacedUnasked)
{
  // The user put a.txt into a MedialABC folder whose earlier run did not write it; this run does.
  WriteOutputFolder((root / "out").string(), "medialabc test", [](const std::string& dir) {
    Put(fs::path(dir) / "sub" / "b.txt", "1");
  });
  Put(root / "out" / "a.txt", "the user's");
  EXPECT_THROW(WriteOutputFolder((root / "out").string(), "medialabc test", Writer("2")), Error);
  EXPECT_EQ(Slurp(root / "out" / "a.txt"), "the user's");
  EXPECT_EQ(Slurp(root / "out" / "sub" / "b.txt"), "1");
  EXPECT_TRUE(fs::exists(root / "out" / kOutputManifest)); // still MedialABC's earlier result
  EXPECT_TRUE(NoLeftovers());
  OutputPolicy force;
  force.force = true;
  WriteOutputFolder((root / "out").string(), "medialabc test", Writer("2"), force);
  EXPECT_EQ(Slurp(root / "out" / "a.txt"), "2");
}

TEST_F(OutputFolderTest, AnEmptyFolderIsTaken)
{
  fs::create_directories(root / "empty");
  WriteOutputFolder((root / "empty").string(), "medialabc test", Writer("1"));
  EXPECT_EQ(Slurp(root / "empty" / "a.txt"), "1");
}

TEST_F(OutputFolderTest, AHostileManifestMakesNoFolderMedialABCs)
{
  Put(root / "victim.txt", "keep");
  Put(root / "out" / "x.txt", "keep");
  Put(root / "out" / kOutputManifest, R"j({"generator": "medialabc run", "files": ["../victim.txt", "x.txt"]})j");
  EXPECT_THROW(RequireOutputFolder((root / "out").string(), {}), Error);
  OutputPolicy force;
  force.force = true;
  WriteOutputFolder((root / "out").string(), "medialabc test", Writer("1"), force);
  EXPECT_EQ(Slurp(root / "victim.txt"), "keep");
  EXPECT_EQ(Slurp(root / "out" / "x.txt"), "keep");
}

TEST_F(OutputFolderTest, FilesDevicesInputsAndOverlapsAreNeverOutputs)
{
  Put(root / "file", "keep");
  EXPECT_THROW(RequireOutputFolder((root / "file").string(), {true, {}, {}}), Error);
  EXPECT_THROW(RequireOutputFolder("/dev/null", {true, {}, {}}), Error);
  EXPECT_THROW(RequireOutputFolder("/", {true, {}, {}}), Error);
  EXPECT_THROW(RequireOutputFolder("", {true, {}, {}}), Error);
  Put(root / "in" / "deep" / "lca.stl", "mesh");
  for (const fs::path& out : {root / "in", root / "in" / "deep", root})
    EXPECT_THROW(RequireOutputFolder(out.string(), {true, {(root / "in" / "deep" / "lca.stl").string()}, {}}), Error)
      << out;
  EXPECT_NO_THROW(RequireOutputFolder((root / "in" / "result").string(), {false, {(root / "in" / "deep" / "lca.stl").string()}, {}}));
  // A mesh given as data has a name, not a file: it protects nothing.
  EXPECT_NO_THROW(RequireOutputFolder((root / "fresh").string(), {false, {(root / "fresh" / "LCA").string()}, {}}));
  // the same, inside and around another output; `..` and `.` do not hide it
  const std::string scene = (root / "scene").string();
  for (const fs::path& out : {root / "scene", root / "scene" / "out", root, root / "in" / ".." / "scene" / "."})
    EXPECT_THROW(RequireOutputFolder(out.string(), {true, {}, {scene}}), Error) << out;
  EXPECT_NO_THROW(RequireOutputFolder((root / "scene2").string(), {false, {}, {scene}}));
  EXPECT_EQ(Slurp(root / "file"), "keep");
}

TEST_F(OutputFolderTest, NothingIsWrittenThroughASymlinkOutOfTheFolder)
{
  fs::create_directories(root / "elsewhere");
  fs::create_directories(root / "theirs");
  fs::create_directory_symlink(root / "elsewhere", root / "theirs" / "sub");
  OutputPolicy force;
  force.force = true;
  EXPECT_THROW(WriteOutputFolder((root / "theirs").string(), "medialabc test", Writer("1"), force), Error);
  EXPECT_TRUE(fs::is_empty(root / "elsewhere"));
  EXPECT_TRUE(NoLeftovers());
}

TEST_F(OutputFolderTest, LeftoversOfDeadRunsAreCleanedUpAndAMissingResultComesBack)
{
  // A run killed between its two renames: out is gone, out.old-PID holds the earlier result.
  Put(root / ("out.old-" + kDeadPid) / "a.txt", "earlier");
  Put(root / ("out.old-" + kDeadPid) / kOutputManifest, R"j({"generator": "medialabc test", "files": ["a.txt"]})j");
  Put(root / ("out.partial-" + kDeadPid) / kOutputManifest, R"j({"generator": "medialabc test (partial)", "files": []})j");
  const std::string live = "out.partial-" + std::to_string(getppid());
  Put(root / live / kOutputManifest, R"j({"generator": "medialabc test (partial)", "files": []})j");
  Put(root / "out.partial-999999998" / "data.txt", "a user's"); // no manifest: not MedialABC's
  Put(root / "out.partial-x" / kOutputManifest, "{}");         // no process id
  CleanUpLeftovers((root / "out").string());
  EXPECT_EQ(Slurp(root / "out" / "a.txt"), "earlier");
  EXPECT_FALSE(fs::exists(root / ("out.old-" + kDeadPid)));
  EXPECT_FALSE(fs::exists(root / ("out.partial-" + kDeadPid)));
  EXPECT_TRUE(fs::exists(root / live));
  EXPECT_EQ(Slurp(root / "out.partial-999999998" / "data.txt"), "a user's");
  EXPECT_TRUE(fs::exists(root / "out.partial-x"));
  // With the result in place, a dead run's .old- copy simply goes.
  Put(root / ("out.old-" + kDeadPid) / kOutputManifest, R"j({"generator": "medialabc test", "files": []})j");
  CleanUpLeftovers((root / "out").string());
  EXPECT_FALSE(fs::exists(root / ("out.old-" + kDeadPid)));
  EXPECT_EQ(Slurp(root / "out" / "a.txt"), "earlier");
}

TEST_F(OutputFolderTest, ResultsWrittenBeforeManifestsAreMedialABCs)
{
  // A result folder of an earlier version (summary.json by medialabc, no manifest) with a user's file.
  Put(root / "old" / "summary.json", R"j({"arteries": [], "generator": "medialabc run"})j");
  Put(root / "old" / "lv_territories.vtu", "old");
  Put(root / "old" / "notes.txt", "keep");
  WriteOutputFolder((root / "old").string(), "medialabc test", Writer("1"));
  EXPECT_FALSE(fs::exists(root / "old" / "lv_territories.vtu")); // MedialABC's, not written again
  EXPECT_FALSE(fs::exists(root / "old" / "summary.json"));
  EXPECT_EQ(Slurp(root / "old" / "notes.txt"), "keep");
  EXPECT_EQ(Slurp(root / "old" / "a.txt"), "1");
  // A scene of an earlier version: Scene.mrml with the MedialABC parameter node, and its Data/.
  Put(root / "scene" / "Scene.mrml", "<MRML><ScriptedModule ModuleName=\"MedialABC\"/></MRML>");
  Put(root / "scene" / "Data" / "lca.vtp", "old");
  WriteOutputFolder((root / "scene").string(), "medialabc test", Writer("1"));
  EXPECT_FALSE(fs::exists(root / "scene" / "Scene.mrml"));
  EXPECT_EQ(Slurp(root / "scene" / "a.txt"), "1");
  // A phantom of an earlier medialabc-phantom: truth.json by it beside its meshes.
  Put(root / "phantom" / "truth.json", R"j({"generator": "medialabc-phantom", "arteries": []})j");
  Put(root / "phantom" / "lca.stl", "old");
  Put(root / "phantom" / "notes.txt", "keep");
  WriteOutputFolder((root / "phantom").string(), "medialabc test", Writer("1"));
  EXPECT_FALSE(fs::exists(root / "phantom" / "lca.stl"));
  EXPECT_EQ(Slurp(root / "phantom" / "notes.txt"), "keep");
  // A summary.json by someone else is no such folder.
  Put(root / "theirs" / "summary.json", R"j({"generator": "their tool"})j");
  EXPECT_THROW(RequireOutputFolder((root / "theirs").string(), {}), Error);
}

TEST_F(OutputFolderTest, StaleFilesAreNotRemovedThroughASymlink)
{
  // MedialABC's folder, its Data/ since replaced by a user's symlink to elsewhere, and a user's file
  // beside: nothing behind the symlink may go, though the manifest names Data/old.vtp.
  Put(root / "elsewhere" / "old.vtp", "keep");
  Put(root / "out" / "notes.txt", "keep");
  Put(root / "out" / kOutputManifest, R"j({"generator": "medialabc test", "files": ["Data/old.vtp"]})j");
  fs::create_directory_symlink(root / "elsewhere", root / "out" / "Data");
  WriteOutputFolder((root / "out").string(), "medialabc test", Writer("1", false));
  EXPECT_EQ(Slurp(root / "elsewhere" / "old.vtp"), "keep");
  EXPECT_EQ(Slurp(root / "out" / "a.txt"), "1");
}
