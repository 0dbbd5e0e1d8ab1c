#include <gtest/gtest.h>

#include "coupling/channel_geometry.h"

namespace {

TEST(ChannelGeometry, StraightChannelIsTheThesisPlates) {
  const auto g = coupling::ChannelGeometry::straight(1e-3, 0.5e-3);
  EXPECT_TRUE(g.is_straight());
  EXPECT_DOUBLE_EQ(g.width(0.3e-3), 1e-3);
  EXPECT_DOUBLE_EQ(g.lower_wall(0.1e-3), 0.0);
  EXPECT_DOUBLE_EQ(g.upper_wall(0.7e-3), 1e-3);  // periodic in x
  const auto c = g.straight_channel(0.0, 2.5e-5);
  EXPECT_DOUBLE_EQ(c.period, 0.5e-3);
  EXPECT_DOUBLE_EQ(c.upper_wall_velocity, 2.5e-5);
}

TEST(ChannelGeometry, RefusesNonPositiveLengthsNamingThem) {
  try {
    coupling::ChannelGeometry::straight(-1e-3, 0.5e-3);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("channel_width"), std::string::npos);
  }
  EXPECT_THROW(coupling::ChannelGeometry::straight(1e-3, 0.0), std::invalid_argument);
}

}  // namespace
