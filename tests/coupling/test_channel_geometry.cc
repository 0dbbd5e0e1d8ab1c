#include <gtest/gtest.h>

#include <cmath>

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

TEST(ChannelGeometry, ContractionIsTheThesisChannel) {
  // docs/physics.md section 3: period 50 um, W = 15 on [0, 5] and [45, 50], taper to 5 over [5, 15],
  // throat 5 over [15, 35], taper back over [35, 45]; walls at y = +-W(x)/2.
  const auto g = coupling::ChannelGeometry::contraction({});
  EXPECT_FALSE(g.is_straight());
  EXPECT_DOUBLE_EQ(g.width(2e-6), 15e-6);
  EXPECT_NEAR(g.width(10e-6), 10e-6, 1e-18);  // half way down the taper
  EXPECT_DOUBLE_EQ(g.width(25e-6), 5e-6);
  EXPECT_NEAR(g.width(40e-6), 10e-6, 1e-18);
  EXPECT_DOUBLE_EQ(g.width(52e-6), 15e-6);  // periodic
  EXPECT_DOUBLE_EQ(g.upper_wall(25e-6), 2.5e-6);
  EXPECT_DOUBLE_EQ(g.lower_wall(0.0), -7.5e-6);
  EXPECT_TRUE(g.contains(25e-6, 2.5e-6));
  EXPECT_FALSE(g.contains(25e-6, 2.6e-6));
  EXPECT_FALSE(g.contains(-1e-6, 0.0));
  EXPECT_THROW(g.straight_channel(0.0, 0.0), std::invalid_argument);
}

TEST(ChannelGeometry, ContractionRefusesImpossibleLengthsNamingThem) {
  auto message = [](coupling::ContractionLengths lengths) {
    try {
      coupling::ChannelGeometry::contraction(lengths);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no exception");
  };
  coupling::ContractionLengths wide_throat;
  wide_throat.throat_width = 20e-6;
  EXPECT_NE(message(wide_throat).find("throat_width"), std::string::npos);
  coupling::ContractionLengths long_taper;
  long_taper.taper_length = 30e-6;
  EXPECT_NE(message(long_taper).find("taper_length"), std::string::npos);
  coupling::ContractionLengths no_period;
  no_period.period = 0.0;
  EXPECT_NE(message(no_period).find("period"), std::string::npos);
  coupling::ContractionLengths negative_end;
  negative_end.wide_length = -1e-6;
  EXPECT_NE(message(negative_end).find("wide_length"), std::string::npos);
}

TEST(ChannelGeometry, LubricationFlowRateIsExactForPlatesAndIntegratesTheTapers) {
  const auto plates = coupling::ChannelGeometry::straight(10e-6, 40e-6);
  EXPECT_NEAR(plates.lubrication_flow_rate(80.0, 1e-6), 80.0 * 1e-15 / 12e-6, 1e-15 * 80.0 * 1e-15 / 12e-6 * 10);
  // The contraction against the midpoint rule of int W^-3 dx on a fine grid.
  const auto g = coupling::ChannelGeometry::contraction({});
  EXPECT_DOUBLE_EQ(g.narrowest_width(), 5e-6);
  const int n = 200000;
  double resistance = 0.0;
  for (int k = 0; k < n; ++k) resistance += std::pow(g.width((k + 0.5) * g.period / n), -3) * g.period / n;
  EXPECT_NEAR(g.lubrication_flow_rate(100.0, 1e-6) / (100.0 * g.period / (12e-6 * resistance)), 1.0, 1e-8);
}

}  // namespace
