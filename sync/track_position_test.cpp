#include "sync/track_position.h"

#include <gtest/gtest.h>

#include "core/error.h"

namespace skjump {
namespace {

TEST(TrackPosition, SpeedsAndPositionBetweenPhotocells) {
  // Given in any order; 2 m in 0.08 s, 4 m in 0.2 s, 6 m in 0.25 s.
  const TrackPosition track({{"pc0", 0, 0.0}, {"pc12", 12, -0.53}, {"pc6", 6, -0.25}, {"pc10", 10, -0.45}}, "test");
  ASSERT_EQ(track.speeds().size(), 3u);
  EXPECT_EQ(track.speeds()[0].name, "v_12_10");
  EXPECT_NEAR(track.speeds()[0].v, 25.0, 1e-12);
  EXPECT_EQ(track.speeds()[1].name, "v_10_6");
  EXPECT_NEAR(track.speeds()[1].v, 20.0, 1e-12);
  EXPECT_EQ(track.speeds()[2].name, "v_6_0");
  EXPECT_NEAR(track.speeds()[2].v, 24.0, 1e-12);
  EXPECT_NEAR(track.S(-0.45), 10, 1e-12);
  EXPECT_NEAR(track.S(-0.35), 8, 1e-12);
  EXPECT_NEAR(track.S(0.05), -1.2, 1e-12);   // past the edge: last speed continued
  EXPECT_NEAR(track.S(-0.57), 13, 1e-12);    // before the first cell: first speed continued
  EXPECT_NEAR(track.Speed(-0.35), 20, 1e-12);
  EXPECT_NEAR(track.Speed(-0.25), 24, 1e-12);  // at a cell: the segment after it
  for (double s : {13.0, 12.0, 11.0, 10.0, 7.3, 6.2, 6.0, 3.0, 0.0, -2.0}) EXPECT_NEAR(track.S(track.TimeAt(s)), s, 1e-12);
}

TEST(TrackPosition, RefusesSwappedOrImplausibleCells) {
  EXPECT_THROW(TrackPosition({{"pc0", 0, -0.3}, {"pc6", 6, 0.0}}, "test"), InputError);   // times backwards
  EXPECT_THROW(TrackPosition({{"pc0", 0, 0.0}, {"pc6", 6, -3.0}}, "test"), InputError);   // 2 m/s
  EXPECT_THROW(TrackPosition({{"pc0", 0, 0.0}}, "test"), InputError);
  EXPECT_THROW(TrackPosition({{"pc0", 0, 0.0}, {"pc0b", 0, -0.2}}, "test"), InputError);  // same place
}

}  // namespace
}  // namespace skjump
