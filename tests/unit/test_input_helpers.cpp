// Friendlier input: "did you mean", gears as the HUD writes them, times with the digits that
// matter, and a file-level error without a line number.
#include <gtest/gtest.h>

#include "core/input_error.h"
#include "core/suggest.h"
#include "scenario/scenario.h"

using namespace gs;

TEST(Suggest, ClosestNameWithinATypo) {
  EXPECT_EQ(editDistance("thrtle", "throttle"), 2);
  EXPECT_EQ(editDistance("gaer", "gear"), 1);  // an adjacent swap is one edit
  EXPECT_EQ(closest("vehicle.mas_kg", {"vehicle.mass_kg", "vehicle.front_axle_share"}), "vehicle.mass_kg");
  EXPECT_EQ(closest("dry_clay_lom", {"dry_sand", "dry_clay_loam", "wet_clay_loam"}), "dry_clay_loam");
  EXPECT_EQ(closest("simulate", {"run", "params", "scene", "size"}), "");  // a different word
  EXPECT_EQ(didYouMean("rn", {"run"}), "; did you mean run?");
  EXPECT_EQ(didYouMean("xyz", {"run"}), "");
  // A column or parameter named without its unit: the shortest name that adds one.
  EXPECT_EQ(closest("vehicle_speed", {"vehicle_speed_kmh", "vehicle_speed_kmh_max", "engine_speed_rpm"}), "vehicle_speed_kmh");
  EXPECT_EQ(closest("speed", {"vehicle_speed_kmh"}), "");  // not a prefix: a different word
}

TEST(Gear, NamesAndNumbers) {
  EXPECT_EQ(parseGear("F3", "f", 1, "gear"), 3);
  EXPECT_EQ(parseGear("f6", "f", 1, "gear"), 6);
  EXPECT_EQ(parseGear("N", "f", 1, "gear"), 0);
  EXPECT_EQ(parseGear("R2", "f", 1, "gear"), -2);
  EXPECT_EQ(parseGear("-3", "f", 1, "gear"), -3);
  EXPECT_EQ(parseGear("4", "f", 1, "gear"), 4);
  for (const char* bad : {"F7", "R4", "F0", "3.5", "7", "", "nan", "F", "FF"})
    EXPECT_THROW(parseGear(bad, "f", 1, "gear"), InputError) << bad;
}

TEST(InputErrors, TimesAndFileLevelMessages) {
  EXPECT_EQ(formatTime(2.0), "2");
  EXPECT_EQ(formatTime(0.25), "0.25");
  EXPECT_EQ(formatTime(12.34567), "12.3457");
  EXPECT_EQ(formatTime(-0.00001), "0");
  EXPECT_STREQ(InputError("a.xml", 0, "cannot read file").what(), "a.xml: cannot read file");
  EXPECT_STREQ(InputError("a.xml", 3, "bad").what(), "a.xml:3: bad");
  EXPECT_STREQ(SimulationError(2.0, "NaN").what(), "simulation failed at t=2 s: NaN");
}
