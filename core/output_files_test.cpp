#include "core/output_files.h"

#include <fstream>
#include <csignal>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include "core/error.h"

namespace fs = std::filesystem;

namespace skjump {
namespace {

fs::path FreshDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("skjump_output_test_" + name + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string Slurp(const fs::path& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

TEST(OutputFiles, RefusesToOverwriteWithoutForce) {
  const fs::path dir = FreshDir("file");
  WriteFileAtomically(dir / "a.txt", "one", false);
  EXPECT_THROW(WriteFileAtomically(dir / "a.txt", "two", false), InputError);
  EXPECT_EQ(Slurp(dir / "a.txt"), "one");
  WriteFileAtomically(dir / "a.txt", "two", true);
  EXPECT_EQ(Slurp(dir / "a.txt"), "two");
}

TEST(OutputFiles, DirectoryAppearsOnlyOnCommit) {
  const fs::path dir = FreshDir("dir");
  {
    OutputDirectory out(dir / "results", false);
    out.Write("x.csv", "x\n1\n");
    EXPECT_FALSE(fs::exists(dir / "results"));
  }  // destroyed without Commit: as if an error happened
  EXPECT_FALSE(fs::exists(dir / "results"));
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 0);
  {
    OutputDirectory out(dir / "results", false);
    out.Write("x.csv", "x\n1\n");
    out.Commit();
  }
  EXPECT_EQ(Slurp(dir / "results" / "x.csv"), "x\n1\n");
  EXPECT_THROW(OutputDirectory(dir / "results", false), InputError);
  {
    OutputDirectory out(dir / "results", true);
    out.Write("y.csv", "y\n");
  }  // a failed forced run leaves the old results
  EXPECT_TRUE(fs::exists(dir / "results" / "x.csv"));
}

TEST(OutputFiles, AppendKeepsHeaderOnce) {
  const fs::path dir = FreshDir("append");
  AppendCsvAtomically(dir / "p.csv", "a,b", "1,2\n");
  AppendCsvAtomically(dir / "p.csv", "a,b", "3,4\n");
  EXPECT_EQ(Slurp(dir / "p.csv"), "a,b\n1,2\n3,4\n");
  EXPECT_THROW(AppendCsvAtomically(dir / "p.csv", "a,c", "5,6\n"), InputError);
}

TEST(OutputFiles, DirectoryThatGainedFilesDuringTheRunIsNotReplaced) {
  const fs::path dir = FreshDir("appeared");
  OutputDirectory out(dir / "r", false);
  out.Write("x.csv", "x\n");
  fs::create_directories(dir / "r");
  std::ofstream(dir / "r" / "my_notes.txt") << "mine";
  EXPECT_THROW(out.Commit(), InputError);
  EXPECT_EQ(Slurp(dir / "r" / "my_notes.txt"), "mine");
}

TEST(OutputFiles, EmptyFolderCreatedDuringTheRunIsTaken) {
  const fs::path dir = FreshDir("empty");
  OutputDirectory out(dir / "r", false);
  out.Write("x.csv", "x\n");
  fs::create_directories(dir / "r");
  out.Commit();
  EXPECT_EQ(Slurp(dir / "r" / "x.csv"), "x\n");
}

TEST(OutputFiles, FileThatAppearedDuringTheRunIsNotReplaced) {
  const fs::path dir = FreshDir("staged");
  {
    StagedFile video(dir / "d.mp4", false);
    EXPECT_EQ(video.temporary().extension(), ".mp4");
    std::ofstream(video.temporary()) << "new";
    std::ofstream(dir / "d.mp4") << "theirs";
    EXPECT_THROW(video.Commit(), InputError);
  }
  EXPECT_EQ(Slurp(dir / "d.mp4"), "theirs");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);  // no temporary left
}

TEST(OutputFiles, OutputSetIsAllOrNothing) {
  const fs::path dir = FreshDir("set");
  OutputFiles set(false);
  set.Add(dir / "a.csv", "a");
  set.Add(dir / "b.csv", "b");
  std::ofstream(dir / "b.csv") << "theirs";
  EXPECT_THROW(set.Commit(), InputError);
  EXPECT_FALSE(fs::exists(dir / "a.csv"));
  EXPECT_EQ(Slurp(dir / "b.csv"), "theirs");
}

TEST(OutputFiles, SameFileTwiceAndOverlongNamesAreRefused) {
  const fs::path dir = FreshDir("check");
  EXPECT_THROW(CheckOutputs({dir / "same.json", dir / "." / "same.json"}, false), InputError);
  EXPECT_THROW(CheckWritable(dir / std::string(300, 'x'), false), InputError);
  EXPECT_THROW(CheckAppendable(dir / "no" / "such" / "p.csv"), InputError);
}

TEST(OutputFiles, TemporariesOfDeadProcessesAreSwept) {
  const fs::path dir = FreshDir("stale");
  // A process number above the kernel's limit is never alive.
  fs::create_directories(dir / "r.tmp-999999999-1");
  std::ofstream(dir / "r.tmp-999999999-1" / "overlay.mp4") << "half";
  std::ofstream(dir / "d.mp4.tmp-999999999-2.mp4") << "half";
  OutputDirectory out(dir / "r", false);
  EXPECT_FALSE(fs::exists(dir / "r.tmp-999999999-1"));
  WriteFileAtomically(dir / "d.mp4", "video", false);
  EXPECT_FALSE(fs::exists(dir / "d.mp4.tmp-999999999-2.mp4"));
}

TEST(OutputFiles, StagingIsRemovedOnSigterm) {
  const fs::path dir = FreshDir("signal");
  const pid_t child = ::fork();
  if (child == 0) {
    OutputDirectory out(dir / "r", false);
    out.Write("x.csv", "x\n");
    std::ofstream(dir / "ready") << "1";
    ::pause();
    ::_exit(0);
  }
  for (int i = 0; i < 500 && !fs::exists(dir / "ready"); ++i) ::usleep(10000);
  ::kill(child, SIGTERM);
  int status = 0;
  ::waitpid(child, &status, 0);
  EXPECT_TRUE(WIFSIGNALED(status));
  fs::remove(dir / "ready");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 0);
}

}  // namespace
}  // namespace skjump
