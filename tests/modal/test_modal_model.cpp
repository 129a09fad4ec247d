// ModalModel validation.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "quell/base/error.hpp"
#include "quell/modal/modal_model.hpp"

namespace quell {
namespace {

// Oracle: the contract — ascending non-negative frequencies, rows DOFs × modes, unique names.
TEST(ModalModel, ValidatesItsData) {
  const Eigen::Vector3d omega(0.0, 10.0, 20.0);
  const Eigen::MatrixXd rows = Eigen::MatrixXd::Ones(2, 3);
  const ModalModel m(omega, {"tip:uy", "joint1:rz"}, rows);
  EXPECT_EQ(m.rigid_modes(), 1);
  EXPECT_EQ(m.dof_index("joint1:rz"), 1);
  EXPECT_THROW((void)m.row("tip:ux"), InvalidArgument);
  EXPECT_THROW(ModalModel(Eigen::Vector3d(0.0, 20.0, 10.0), {"a", "b"}, rows), InvalidArgument);
  EXPECT_THROW(ModalModel(Eigen::Vector3d(-1.0, 2.0, 3.0), {"a", "b"}, rows), InvalidArgument);
  EXPECT_THROW(ModalModel(omega, {"a", "a"}, rows), InvalidArgument);
  EXPECT_THROW(ModalModel(omega, {"a"}, rows), InvalidArgument);
}

// Oracle: the contract of with_participation / participation / base_motion.
TEST(ModalModel, ParticipationFactorsAndBaseMotion) {
  const ModalModel plain(Eigen::Vector2d(0.0, 10.0), {"tip:uy", "hinge:rz", "tip_disp"},
                         Eigen::MatrixXd::Ones(3, 2));
  const ModalModel m = plain.with_participation("uy", Eigen::RowVector2d(0.5, -0.25));
  EXPECT_FALSE(plain.has_participation("uy"));
  EXPECT_TRUE(m.has_participation("uy"));
  EXPECT_EQ(m.participation("uy"), Eigen::RowVector2d(0.5, -0.25));
  EXPECT_EQ(m.with_participation("uy", Eigen::RowVector2d(1, 2)).participation("uy"),
            Eigen::RowVector2d(1, 2));  // replaced
  EXPECT_THAT([&] { (void)m.participation("ux"); },
              ::testing::ThrowsMessage<InvalidArgument>(
                  ::testing::HasSubstr("no participation factors for base direction 'ux' (the "
                                       "model carries: uy)")));
  EXPECT_THROW((void)m.with_participation("rz", Eigen::RowVector2d(1, 2)), InvalidArgument);
  EXPECT_THROW((void)m.with_participation("ux", Eigen::RowVector3d(1, 2, 3)), InvalidArgument);
  EXPECT_THROW((void)m.with_participation("ux", Eigen::RowVector2d(1, NAN)), InvalidArgument);
  EXPECT_EQ(m.base_motion("uy", "tip:uy"), 1.0);
  EXPECT_EQ(m.base_motion("ux", "tip:uy"), 0.0);
  EXPECT_EQ(m.base_motion("uy", "hinge:rz"), 0.0);
  EXPECT_THAT([&] { (void)m.base_motion("uy", "tip_disp"); },
              ::testing::ThrowsMessage<InvalidArgument>(::testing::HasSubstr("'tip_disp'")));
}

}  // namespace
}  // namespace quell
