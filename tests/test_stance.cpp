// validateStance: every error path names the contact (index and frame) and the field.

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <string>

#include "nspg/collision/robot.hpp"
#include "nspg/core/error.hpp"
#include "nspg/robot/robot_catalog.hpp"
#include "nspg/stance/stance.hpp"

namespace nspg {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
const double kNaN = std::nan("");

Stance validStance() {
  Stance s;
  Contact foot;
  foot.frame = "l_sole";
  foot.type = ContactType::Surface;
  foot.position = Eigen::Vector3d(0.0, 0.1, 0.0);
  foot.half_size = Eigen::Vector2d(0.1, 0.05);
  foot.friction = 0.6;
  s.contacts.push_back(foot);
  Contact hand;
  hand.frame = "r_hand";
  hand.type = ContactType::Point;
  hand.position = Eigen::Vector3d(0.5, -0.3, 1.2);
  hand.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitY()));
  hand.friction = 0.4;
  hand.min_normal_force = 5.0;
  hand.max_normal_force = 200.0;
  s.contacts.push_back(hand);
  return s;
}

/// validateStance(s) throws nspg::Error whose message contains every one of `parts`.
void expectError(const Stance& s, std::initializer_list<std::string> parts) {
  try {
    validateStance(s);
    ADD_FAILURE() << "no exception; expected one mentioning '" << *parts.begin() << "'";
  } catch (const Error& e) {
    const std::string msg = e.what();
    for (const std::string& p : parts) EXPECT_NE(msg.find(p), std::string::npos) << msg;
  }
}

/// Breaks contact 1 (the hand) with `edit` and expects an error naming it and `field`.
void expectHandError(const std::function<void(Contact&)>& edit, const std::string& field) {
  Stance s = validStance();
  edit(s.contacts[1]);
  expectError(s, {"contact 1 (frame 'r_hand')", field});
}

TEST(Stance, ValidStancePassesAndCountsItsWrench) {
  const Stance s = validStance();
  EXPECT_NO_THROW(validateStance(s));
  EXPECT_EQ(s.size(), 2);
  EXPECT_EQ(s.wrenchSize(), 6 + 3);
  EXPECT_EQ(Stance{}.wrenchSize(), 0);
  EXPECT_NO_THROW(validateStance(Stance{}));
  EXPECT_STREQ(toString(ContactType::Point), "point");
  EXPECT_STREQ(toString(ContactType::Surface), "surface");
}

TEST(Stance, EmptyFrameName) {
  Stance s = validStance();
  s.contacts[1].frame.clear();
  expectError(s, {"contact 1 (frame '')", "frame name is empty"});
}

TEST(Stance, FrictionMustBePositiveAndFinite) {
  for (double mu : {0.0, -0.3, kNaN, kInf})
    expectHandError([mu](Contact& c) { c.friction = mu; }, "friction");
}

TEST(Stance, OrientationMustBeAUnitQuaternion) {
  expectHandError([](Contact& c) { c.orientation.coeffs() *= 1.001; }, "orientation");
  expectHandError([](Contact& c) { c.orientation.coeffs() << 0, 0, 0, 0; }, "orientation");
  expectHandError([](Contact& c) { c.orientation.coeffs()[0] = kNaN; }, "orientation");
  // Within 1e-6 of unit norm is accepted.
  Stance s = validStance();
  s.contacts[1].orientation.coeffs() *= 1.0 + 5e-7;
  EXPECT_NO_THROW(validateStance(s));
}

TEST(Stance, PositionMustBeFinite) {
  expectHandError([](Contact& c) { c.position.y() = kNaN; }, "position");
  expectHandError([](Contact& c) { c.position.z() = -kInf; }, "position");
}

TEST(Stance, HalfSizes) {
  // Negative or NaN half-sizes are wrong for any contact.
  expectHandError([](Contact& c) { c.half_size.x() = -0.01; }, "half_size");
  expectHandError([](Contact& c) { c.half_size.y() = kNaN; }, "half_size");
  // A surface needs both positive; a point may leave them at zero (as the hand does).
  for (int axis : {0, 1}) {
    Stance s = validStance();
    s.contacts[0].half_size[axis] = 0.0;
    expectError(s, {"contact 0 (frame 'l_sole')", "half_size", "surface"});
  }
}

TEST(Stance, NormalForceBounds) {
  expectHandError([](Contact& c) { c.min_normal_force = -1.0; }, "min_normal_force");
  expectHandError([](Contact& c) { c.min_normal_force = kNaN; }, "min_normal_force");
  expectHandError([](Contact& c) { c.max_normal_force = kNaN; }, "max_normal_force");
  expectHandError([](Contact& c) { c.min_normal_force = 300.0; }, "exceeds max_normal_force");
  // Equal bounds pin the normal force: allowed.
  Stance s = validStance();
  s.contacts[1].min_normal_force = s.contacts[1].max_normal_force;
  EXPECT_NO_THROW(validateStance(s));
}

TEST(Stance, DuplicateFrame) {
  Stance s = validStance();
  s.contacts.push_back(s.contacts[0]);
  s.contacts.back().position.x() += 0.3;
  expectError(s, {"contact 2 (frame 'l_sole')", "already used by contact 0"});
}

TEST(Stance, FirstFaultyContactIsReported) {
  Stance s = validStance();
  s.contacts[0].friction = 0.0;
  s.contacts[1].position.x() = kNaN;
  expectError(s, {"contact 0 (frame 'l_sole')", "friction"});
}

class StanceWithRobot : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { robot_ = std::make_unique<Robot>(robotSource("centauro")); }
  static void TearDownTestSuite() { robot_.reset(); }
  static std::unique_ptr<Robot> robot_;

  /// CENTAURO's four wheel contact frames as point contacts.
  static Stance wheels() {
    Stance s;
    for (int i = 1; i <= 4; ++i) {
      Contact c;
      c.frame = "contact_" + std::to_string(i);
      c.position = Eigen::Vector3d((i <= 2 ? 0.35 : -0.35), (i % 2 ? 0.35 : -0.35), 0.0);
      s.contacts.push_back(c);
    }
    return s;
  }
};
std::unique_ptr<Robot> StanceWithRobot::robot_;

TEST_F(StanceWithRobot, KnownFramesPass) {
  for (const Contact& c : wheels().contacts) ASSERT_TRUE(robot_->hasFrame(c.frame)) << c.frame;
  EXPECT_NO_THROW(validateStance(wheels(), *robot_));
}

TEST_F(StanceWithRobot, UnknownFrameIsNamedWithCloseMatches) {
  Stance s = wheels();
  s.contacts[2].frame = "contact_7";
  ASSERT_FALSE(robot_->hasFrame("contact_7"));
  try {
    validateStance(s, *robot_);
    FAIL() << "no exception";
  } catch (const Error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("contact 2 (frame 'contact_7')"), std::string::npos) << msg;
    EXPECT_NE(msg.find("unknown frame"), std::string::npos) << msg;
    EXPECT_NE(msg.find("contact_1"), std::string::npos) << "a close match is suggested: " << msg;
  }
  // The robot-less checks still apply, and come first for the same contact.
  s.contacts[2].friction = -1.0;
  try {
    validateStance(s, *robot_);
    FAIL() << "no exception";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("friction"), std::string::npos) << e.what();
  }
  // Without a robot the frame is not checked.
  s.contacts[2].friction = 0.5;
  EXPECT_NO_THROW(validateStance(s));
}

TEST(Stance, AContactOnALinkWithoutGeometryIsWarned) {
  // Talos's sole frames have no geometry of their own, but move with leg_*_6_link's.
  Stance talos;
  Contact sole;
  sole.frame = "left_sole_link";
  sole.type = ContactType::Surface;
  sole.half_size = {0.1, 0.05};
  talos.contacts = {sole};
  const Robot talos_model(robotSource("talos"));
  EXPECT_TRUE(stanceWarnings(talos, talos_model).empty());
  // simple_humanoid's legs carry no collision geometry at all.
  const Robot bare(robotSource("simple_humanoid"));
  Stance feet;
  Contact ankle;
  ankle.frame = "l_ankle";
  feet.contacts = {ankle};
  const auto w = stanceWarnings(feet, bare);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_NE(w[0].find("contact 0 (frame 'l_ankle')"), std::string::npos) << w[0];
  EXPECT_NE(w[0].find("no link moving with it has collision geometry"), std::string::npos);
}

}  // namespace
}  // namespace nspg
