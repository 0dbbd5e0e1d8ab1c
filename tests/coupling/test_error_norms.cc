#include <gtest/gtest.h>

#include <cmath>

#include "coupling/error_norms.h"

namespace {

TEST(ErrorNorms, AreRootMeanSquareAndMaximumRelativeToTheReference) {
  const auto e = coupling::relative_errors({1.0, 2.0, 3.0, 4.0}, {1.0, 2.5, 3.0, 3.0}, 2.0);
  EXPECT_DOUBLE_EQ(e.l2, std::sqrt((0.25 + 1.0) / 4.0) / 2.0);
  EXPECT_DOUBLE_EQ(e.linf, 0.5);
  EXPECT_THROW(coupling::relative_errors({1.0}, {1.0, 2.0}, 1.0), std::invalid_argument);
  EXPECT_THROW(coupling::relative_errors({1.0}, {1.0}, 0.0), std::invalid_argument);
}

TEST(ErrorNorms, VectorErrorsAreWeightedByVolumeAndTakeTheVectorNorm) {
  // Errors (3, 4) of length 5 with weight 1 and (0, 0) with weight 3: L2 = sqrt(25 / 4) / U.
  const auto e = coupling::relative_vector_errors({4.0, 1.0}, {4.0, 0.0}, {1.0, 1.0}, {0.0, 0.0}, {1.0, 3.0}, 2.0);
  EXPECT_DOUBLE_EQ(e.l2, 2.5 / 2.0);
  EXPECT_DOUBLE_EQ(e.linf, 5.0 / 2.0);
  EXPECT_THROW(coupling::relative_vector_errors({1.0}, {1.0}, {1.0}, {1.0}, {0.0}, 1.0), std::invalid_argument);
  EXPECT_THROW(coupling::relative_vector_errors({1.0}, {1.0}, {1.0}, {1.0, 2.0}, {1.0}, 1.0), std::invalid_argument);
  EXPECT_THROW(coupling::relative_vector_errors({}, {}, {}, {}, {}, 1.0), std::invalid_argument);
}

TEST(ErrorNorms, ObservedOrderOfASecondOrderSequenceIsTwo) {
  EXPECT_DOUBLE_EQ(coupling::observed_order(4e-3, 1e-3, 20, 40), 2.0);
  EXPECT_NEAR(coupling::observed_order(1e-2, 1e-3, 10, 80), std::log(10.0) / std::log(8.0), 1e-15);
}

}  // namespace
