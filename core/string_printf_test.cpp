#include "core/string_printf.h"

#include <gtest/gtest.h>

namespace skjump {
namespace {

TEST(StringPrintf, FormatsLikeSnprintf) {
  EXPECT_EQ(StringPrintf("%.3g m/s at %d Hz", 2.2534, 2000), "2.25 m/s at 2000 Hz");
  EXPECT_EQ(StringPrintf("no arguments"), "no arguments");
}

TEST(StringPrintf, TextLongerThanAnyFixedBuffer) {
  const std::string long_name(500, 'x');
  EXPECT_EQ(StringPrintf("[%s]", long_name.c_str()), "[" + long_name + "]");
}

}  // namespace
}  // namespace skjump
