#include "core/data_path.h"

#include <filesystem>
#include <fstream>

#include <unistd.h>

#include <gtest/gtest.h>

namespace fs = std::filesystem;

namespace skjump {
namespace {

class RuntimeFolder : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() / ("skjump_data_path_" + std::to_string(::getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_ / "bin");
    std::ofstream(root_ / "bin" / "skjump") << "";
  }
  void TearDown() override { fs::remove_all(root_); }
  fs::path root_;
};

TEST_F(RuntimeFolder, EnvironmentVariableWins) {
  fs::create_directories(root_ / "share" / "skjump" / "data");
  EXPECT_EQ(LocateRuntimeFolder("/somewhere/else", root_ / "bin" / "skjump", "data", "/compiled"), "/somewhere/else");
}

TEST_F(RuntimeFolder, InstalledLayoutBesideTheExecutable) {
  fs::create_directories(root_ / "share" / "skjump" / "js");
  EXPECT_EQ(LocateRuntimeFolder(nullptr, root_ / "bin" / "skjump", "js", "/compiled"), root_ / "share" / "skjump" / "js");
  EXPECT_EQ(LocateRuntimeFolder("", root_ / "bin" / "skjump", "js", "/compiled"), root_ / "share" / "skjump" / "js");
}

TEST_F(RuntimeFolder, BuildTreeFallsBackToTheCompiledInFolder) {
  EXPECT_EQ(LocateRuntimeFolder(nullptr, root_ / "bin" / "skjump", "data", "/compiled"), "/compiled");
  EXPECT_EQ(LocateRuntimeFolder(nullptr, fs::path(), "data", "/compiled"), "/compiled");
}

TEST(RunningExecutable, IsThisTestProgram) {
  const fs::path exe = RunningExecutable();
  ASSERT_FALSE(exe.empty());
  EXPECT_TRUE(fs::is_regular_file(exe));
  EXPECT_EQ(exe.filename(), "core_tests");
}

}  // namespace
}  // namespace skjump
