// The paper's claims (method.md section 9) as measured by `birp paper`, with the defaults of
// `birp fit`. Every bound is a ratio against `none`, with the measured values in the comments;
// the bounds leave 25-50 % headroom over them (so that moving a default within the plateau of
// the sweep in docs/method-notes.md does not trip them) and stay far below 1, where a method
// that did not coordinate would sit.
#include <algorithm>
#include <map>
#include <offline/paper_experiments.hpp>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace birp::offline {
namespace {

double worse_meet_error(const ExperimentResult& r) {
  return std::max(r.metrics.meet_error_left, r.metrics.meet_error_right);
}

std::map<Coordination, ExperimentResult> run_all(const std::string& experiment,
                                                 const PaperSettings& settings) {
  std::map<Coordination, ExperimentResult> out;
  for (const Coordination method : paper_methods(experiment)) {
    ExperimentResult r;
    EXPECT_EQ(run_experiment(settings, experiment, method, r), Status::Ok);
    out[method] = r;
  }
  return out;
}

// Measured (2-D / 3-D): none's final gap 1.83 / 3.27, its worse arm 2.04 / 4.09 from the meeting
// point, relative_rms 1.02 / 4.80. Ratios to none: final gap repr 0.10 / 0.14, ctrl 0.064 /
// 0.049, all 0.068 / 0.050; relative_rms repr 0.27 / 0.14, ctrl 0.19 / 0.053, all 0.19 / 0.051;
// worse meet error repr 0.41 / 0.44, ctrl 0.40 / 0.46, all 0.39 / 0.42. The meeting point is not
// reached exactly by any method because it lies outside the demonstrated variation (every
// demonstration has the same x displacement, so the start frames pull x back; see
// docs/method-notes.md and the in-distribution test below).
TEST(PaperClaims, CoordinationMeetsAndKeepsTheRelativeMotionFarBetterThanNone) {
  for (const std::string experiment : {"bezier2d", "bezier3d"}) {
    const auto r = run_all(experiment, default_paper_settings());
    const ExperimentResult& none = r.at(Coordination::None);
    EXPECT_GT(none.metrics.final_gap, 1.0) << experiment << ": none should visibly not meet";
    for (const Coordination method :
         {Coordination::Representation, Coordination::Control, Coordination::All}) {
      const ExperimentResult& m = r.at(method);
      const std::string what = experiment + " " + to_string(method);
      EXPECT_LT(m.metrics.final_gap / none.metrics.final_gap, 0.2) << what;
      EXPECT_LT(m.metrics.relative_rms / none.metrics.relative_rms, 0.35) << what;
      EXPECT_LT(worse_meet_error(m) / worse_meet_error(none), 0.55) << what;
      EXPECT_TRUE(m.converged) << what;
    }
  }
}

// Measured: with the relative frame the follower ends 0.038 (2-D) / 0.80 (3-D) from the leader,
// without it 1.50 / 4.16 (ratios 0.025 / 0.19); relative_rms ratios 0.22 / 0.18.
TEST(PaperClaims, TheFollowerMeetsItsLeaderOnlyWithTheRelativeFrame) {
  for (const std::string experiment : {"leader_follower_2d", "leader_follower_3d"}) {
    const auto r = run_all(experiment, default_paper_settings());
    const ExperimentResult& none = r.at(Coordination::None);
    const ExperimentResult& repr = r.at(Coordination::Representation);
    EXPECT_GT(none.metrics.final_gap, 1.0) << experiment << ": without it, visibly not";
    EXPECT_LT(repr.metrics.final_gap / none.metrics.final_gap, 0.25) << experiment;
    EXPECT_LT(repr.metrics.relative_rms / none.metrics.relative_rms, 0.3) << experiment;
    // The leader is the same motion in both: generated from its own start and end frames.
    EXPECT_EQ(repr.metrics.meet_error_left, none.metrics.meet_error_left);
  }
}

// Within the demonstrated variation (a meeting point whose x the demonstrations share and whose
// other coordinates they vary), every method reaches it. Measured in 2-D: worse arm 0.13 from
// (4, 4.5) for none and ctrl; the bound is 2 % of the 8-unit workspace.
TEST(PaperClaims, EveryMethodReachesAMeetingPointTheDemonstrationsCover) {
  PaperSettings settings = default_paper_settings();
  settings.situation.meet = Eigen::Vector2d(4.0, 4.5);
  for (const auto& [method, r] : run_all("bezier2d", settings)) {
    EXPECT_LT(worse_meet_error(r), 0.16) << to_string(method);
  }
}

TEST(PaperClaims, WritesTheDocumentedJsonAndOneFigurePerExperiment) {
  PaperOutput out;
  ASSERT_EQ(run_paper_experiments(default_paper_settings(), {}, out), Status::Ok);
  EXPECT_EQ(out.results.size(), 12U);
  EXPECT_EQ(out.figures.size(), 4U);
  EXPECT_EQ(out.models.size(), 12U);
  const nlohmann::json j = nlohmann::json::parse(paper_json(out.results));
  ASSERT_EQ(j.at("experiments").size(), 12U);
  const nlohmann::json& first = j.at("experiments")[0];
  EXPECT_EQ(first.at("name"), "bezier2d");
  EXPECT_EQ(first.at("meet"), nlohmann::json::array({5.0, 5.0}));
  EXPECT_EQ(first.at("method"), "none");
  for (const char* field : {"final_gap", "meet_error_left", "meet_error_right", "relative_rms"})
    EXPECT_TRUE(first.at(field).is_number()) << field;
  std::vector<std::string> names;
  for (const auto& e : j.at("experiments"))
    names.push_back(e.at("name").get<std::string>() + " " + e.at("method").get<std::string>());
  EXPECT_NE(std::find(names.begin(), names.end(), "leader_follower_3d repr"), names.end());
  EXPECT_NE(std::find(names.begin(), names.end(), "bezier3d all"), names.end());
  EXPECT_NE(paper_table(out.results).find("vs none"), std::string::npos);
}

}  // namespace
}  // namespace birp::offline
