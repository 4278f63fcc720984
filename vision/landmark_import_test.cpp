#include "vision/landmark_import.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <unistd.h>

#include <gtest/gtest.h>

#include "core/error.h"
#include "vision/landmark_file.h"

namespace fs = std::filesystem;

namespace skjump {
namespace {

class LandmarkImportTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("skjump_import_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string Write(const std::string& name, const std::string& text) {
    const fs::path path = dir_ / name;
    std::ofstream(path) << text;
    return path.string();
  }
  fs::path dir_;
};

TEST_F(LandmarkImportTest, DeepLabCutThreeHeaderRowsWithNameMap) {
  const std::string path = Write("dlc.csv",
                                 "scorer,DLC_resnet50,DLC_resnet50,DLC_resnet50,DLC_resnet50,DLC_resnet50,DLC_resnet50,DLC_resnet50,DLC_resnet50,DLC_resnet50\n"
                                 "bodyparts,RKnee,RKnee,RKnee,hip,hip,hip,nose,nose,nose\n"
                                 "coords,x,y,likelihood,x,y,likelihood,x,y,likelihood\n"
                                 "0,100.5,200.25,0.99,90,150,0.2,1,2,0.9\n"
                                 "1,101.5,201.25,0.95,,,0.01,1,2,0.9\n"
                                 "3,103.5,203.25,1.0,93,153,0.97,1,2,0.9\n");
  const ImportedLandmarks imported = ReadDeepLabCutCsv(path, {{"RKnee", "knee"}});
  const LandmarkSeries& s = imported.series;
  ASSERT_EQ(s.names, (std::vector<std::string>{"hip", "knee"}));
  EXPECT_EQ(s.frames, (std::vector<int>{0, 1, 3}));
  EXPECT_DOUBLE_EQ(s.points[1][0].x(), 100.5);
  EXPECT_DOUBLE_EQ(s.points[1][2].y(), 203.25);
  EXPECT_DOUBLE_EQ(s.quality[1][1], 0.95);
  EXPECT_DOUBLE_EQ(s.quality[0][0], 0.2);
  EXPECT_FALSE(s.points[0][1].allFinite());  // empty cells are missing
  EXPECT_EQ(imported.skipped, (std::vector<std::string>{"nose"}));
}

TEST_F(LandmarkImportTest, DeepLabCutMultiAnimalAndImagePathFrames) {
  const std::string path = Write("ma.csv",
                                 "scorer,s,s,s,s,s,s\n"
                                 "individuals,jumper,jumper,jumper,judge,judge,judge\n"
                                 "bodyparts,ski_tip,ski_tip,ski_tip,ski_tip,ski_tip,ski_tip\n"
                                 "coords,x,y,likelihood,x,y,likelihood\n"
                                 "labeled-data/trial/img0012.png,10,20,0.5,1,1,1\n"
                                 "labeled-data/trial/img0040.png,11,21,0.6,1,1,1\n");
  const auto first = ReadDeepLabCutCsv(path, {});
  EXPECT_EQ(first.series.frames, (std::vector<int>{12, 40}));
  EXPECT_DOUBLE_EQ(first.series.points[0][1].x(), 11);
  const auto judge = ReadDeepLabCutCsv(path, {}, "judge");
  EXPECT_DOUBLE_EQ(judge.series.points[0][1].x(), 1);
}

TEST_F(LandmarkImportTest, BadInputNamesTheProblem) {
  const std::string not_dlc = Write("plain.csv", "frame,x,y\n0,1,2\n");
  EXPECT_THROW(ReadDeepLabCutCsv(not_dlc, {}), InputError);
  const std::string dlc = Write("d.csv", "scorer,a,a,a\nbodyparts,p,p,p\ncoords,x,y,likelihood\n0,1,2,1\n");
  EXPECT_THROW(ReadDeepLabCutCsv(dlc, {}), InputError);                     // nothing maps to a landmark
  EXPECT_THROW(ReadDeepLabCutCsv(dlc, {{"p", "elbow"}}), InputError);      // not a landmark name
  EXPECT_NO_THROW(ReadDeepLabCutCsv(dlc, {{"p", "toe"}}));
  EXPECT_THROW(ParseNameMap({"knee"}), UsageError);
  EXPECT_EQ(ParseNameMap({"a=knee,b=hip", "c=toe"}).size(), 3u);
}

TEST_F(LandmarkImportTest, PointFilesMergeOnTheUnionOfFrames) {
  const std::string knee = Write("knee.csv", "frame,x,y,likelihood\n0,10,20,0.9\n2,12,22,0.8\n");
  const std::string hip = Write("hip.csv", "frame,x,y\n1,5,6\n2,7,8\n");
  const LandmarkSeries s = ReadPointCsvs({{"knee", knee}, {"hip", hip}});
  ASSERT_EQ(s.names, (std::vector<std::string>{"hip", "knee"}));
  EXPECT_EQ(s.frames, (std::vector<int>{0, 1, 2}));
  EXPECT_FALSE(s.points[0][0].allFinite());
  EXPECT_DOUBLE_EQ(s.points[0][2].y(), 8);
  EXPECT_DOUBLE_EQ(s.quality[1][2], 0.8);
  EXPECT_TRUE(std::isnan(s.quality[0][1]));
  EXPECT_THROW(ReadPointCsvs({{"elbow", knee}}), InputError);
}

TEST_F(LandmarkImportTest, LandmarkFileWithMetresReadsBackInBothUnits) {
  LandmarkSeries px = LandmarkSeries::Empty({"hip", "knee"}, {0, 1}, LandmarkUnit::kPixels);
  px.points[0][0] = {100, 200};
  px.points[1][1] = {300, 100};
  px.quality[0][0] = 0.9;
  // 100 px per metre, world origin at pixel (50, 250), Y up.
  Eigen::Matrix3d h;
  h << 100, 0, 50, 0, -100, 250, 0, 0, 1;
  const PlaneCalibration calibration(h, PixelDistortion{}, 640, 480);
  const std::string path = Write("lm.csv", LandmarkFileText(px, &calibration));
  const LandmarkSeries back_px = ReadLandmarkCsv(path, LandmarkUnit::kPixels);
  const LandmarkSeries back_m = ReadLandmarkCsv(path, LandmarkUnit::kMetres);
  EXPECT_DOUBLE_EQ(back_px.points[0][0].x(), 100);
  EXPECT_DOUBLE_EQ(back_px.quality[0][0], 0.9);
  EXPECT_NEAR(back_m.points[0][0].x(), 0.5, 1e-12);
  EXPECT_NEAR(back_m.points[0][0].y(), 0.5, 1e-12);
  EXPECT_NEAR(back_m.points[1][1].x(), 2.5, 1e-12);
  EXPECT_NEAR(back_m.points[1][1].y(), 1.5, 1e-12);
  EXPECT_FALSE(back_m.points[1][0].allFinite());
}

}  // namespace
}  // namespace skjump
