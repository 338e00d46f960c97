#include <offline/fit_settings.hpp>
#include <offline/synthetic_demonstrations.hpp>
#include <string>

#include <gtest/gtest.h>

namespace birp::offline {
namespace {

// The setting a refusal names and the text of its rule.
template <typename F>
std::string refusal(F&& f) {
  try {
    f();
  } catch (const InvalidSetting& e) {
    EXPECT_EQ(e.setting, "orientation");
    return e.what();
  }
  return "";
}

TEST(FitSettings, OrientationIsOneOfThreeWords) {
  EXPECT_EQ(parse_orientation_setting("auto"), OrientationSetting::Auto);
  EXPECT_EQ(parse_orientation_setting("on"), OrientationSetting::On);
  EXPECT_EQ(parse_orientation_setting("off"), OrientationSetting::Off);
  EXPECT_EQ(refusal([] { (void)parse_orientation_setting("On"); }),
            "orientation must be auto, on or off, not 'On'");
}

// auto learns orientations when the demonstrations carry them, on insists, off never does, and
// a pose model coordinated in control is refused before or after reading, whichever knows first.
TEST(FitSettings, OrientationIsLearnedWhenAskedAndCarried) {
  const DemonstrationSet pour = pouring_demonstrations(2, 1);
  const DemonstrationSet planar = bezier_demonstrations(2);
  const DemonstrationSet spatial = bezier_demonstrations(3);
  constexpr Coordination repr = Coordination::Representation;
  EXPECT_TRUE(learns_orientation(OrientationSetting::Auto, repr, pour));
  EXPECT_TRUE(learns_orientation(OrientationSetting::On, Coordination::None, pour));
  EXPECT_FALSE(learns_orientation(OrientationSetting::Auto, repr, planar));
  EXPECT_FALSE(learns_orientation(OrientationSetting::Auto, repr, spatial));
  EXPECT_FALSE(learns_orientation(OrientationSetting::Off, Coordination::All, pour));
  EXPECT_NE(refusal([&] {
              (void)learns_orientation(OrientationSetting::On, repr, spatial);
            }).find("carry no hand orientations"),
            std::string::npos);
  for (const Coordination control : {Coordination::Control, Coordination::All}) {
    EXPECT_NE(refusal([&] {
                check_orientation_setting(OrientationSetting::On, control);
              }).find("ctrl and all are positional"),
              std::string::npos);
    EXPECT_NO_THROW(check_orientation_setting(OrientationSetting::Auto, control));
    EXPECT_NE(refusal([&] {
                (void)learns_orientation(OrientationSetting::Auto, control, pour);
              }).find("ctrl and all are positional"),
              std::string::npos);
  }
}

}  // namespace
}  // namespace birp::offline
