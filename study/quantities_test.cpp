#include "study/quantities.h"

#include <gtest/gtest.h>

#include "core/quantities.h"

namespace skjump::study {
namespace {

// Every stored quantity has its name, unit, definition and precision in core/quantities.h.
TEST(StudyQuantities, EveryStoredKeyIsDescribedForTheReports) {
  for (const auto& list : {std::vector<std::string_view>(kPostureQuantities.begin(), kPostureQuantities.end()),
                           std::vector<std::string_view>(kByDistanceExtras.begin(), kByDistanceExtras.end()),
                           std::vector<std::string_view>(kForceMetrics.begin(), kForceMetrics.end())})
    for (std::string_view key : list) EXPECT_NE(FindQuantity(key), nullptr) << key;
}

}  // namespace
}  // namespace skjump::study
