#include "core/quantities.h"

#include <cmath>
#include <set>

#include <gtest/gtest.h>

namespace skjump {
namespace {

TEST(Quantities, LabelsNameTheQuantityItsSymbolAndUnit) {
  EXPECT_EQ(QuantityLabel("epsilon"), "hip angle (trunk to leg) ε (deg)");
  EXPECT_EQ(QuantityLabel("knee"), "knee joint angle (deg)");
  EXPECT_EQ(QuantityLabel("F2_F1"), "force ratio straight to curve Fmax2/Fmax1");
  EXPECT_EQ(QuantityShortLabel("Vx"), "Vx (m/s)");
  EXPECT_EQ(QuantityLabel("no_such_key"), "no_such_key");
}

TEST(Quantities, RoundsAsACoachReadsThem) {
  EXPECT_EQ(FormatQuantity("height", 1.75), "1.75");
  EXPECT_EQ(FormatQuantity("epsilon", 126.04), "126.0");
  EXPECT_EQ(FormatQuantity("Vx", 23.5449), "23.54");
  EXPECT_EQ(FormatQuantity("Fmax2", 21.876), "21.88");
  EXPECT_EQ(FormatQuantity("CGy", 0.7214), "721");        // positions in mm
  EXPECT_EQ(FormatQuantity("DCGy", -0.6449), "-645");
  EXPECT_EQ(FormatQuantity("alpha", -0.04), "0.0");       // no "-0.0"
  EXPECT_EQ(FormatQuantity("Vx", NAN), "–");
  EXPECT_EQ(FormatQuantityWithUnit("Fmax1", 16.4), "16.40 N/kg");
  EXPECT_EQ(FormatQuantityWithUnit("F2_F1", 1.335), "1.33");  // a ratio has no unit
  EXPECT_DOUBLE_EQ(ShownValue("DCG", 0.25), 250.0);
}

TEST(Quantities, EveryEntryIsCompleteAndKeysAreUnique) {
  std::set<std::string_view> keys;
  for (const Quantity& q : AllQuantities()) {
    EXPECT_TRUE(keys.insert(q.key).second) << q.key;
    EXPECT_FALSE(q.name.empty()) << q.key;
    EXPECT_FALSE(q.definition.empty()) << q.key;
    EXPECT_GT(q.scale, 0) << q.key;
    EXPECT_GE(q.decimals, 0) << q.key;
    // Angles 0.1 deg, velocities 0.01 m/s, forces 0.01 N/kg, positions whole mm.
    const int expected = q.unit == "deg" ? 1 : q.unit == "m/s" || q.unit == "N/kg" ? 2 : q.unit == "mm" && q.scale == 1000 ? 0 : q.decimals;
    EXPECT_EQ(q.decimals, expected) << q.key;
  }
}

}  // namespace
}  // namespace skjump
