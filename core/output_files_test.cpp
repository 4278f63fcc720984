#include "core/output_files.h"

#include <fstream>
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

}  // namespace
}  // namespace skjump
