// The held-out situations of `birp meet` and the summaries it prints (docs/method-notes.md,
// "The meeting point").
#include <algorithm>
#include <offline/meeting_grid.hpp>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace birp::offline {
namespace {

TEST(MeetingGrid, SituationsAreHeldOutFromThePapersOwn) {
  for (const auto& [dimension, count, papers] :
       {std::tuple{2, 27, Eigen::VectorXd(Eigen::Vector2d(5, 5))},
        std::tuple{3, 21, Eigen::VectorXd(Eigen::Vector3d(5, 8, 5))}}) {
    const std::vector<Situation> situations = held_out_situations(dimension);
    ASSERT_EQ(situations.size(), static_cast<std::size_t>(count)) << dimension;
    int shifted = 0;
    for (const Situation& s : situations) {
      ASSERT_EQ(s.meet.size(), dimension);
      EXPECT_GT((s.meet - papers).norm(), 0.5) << s.meet.transpose();
      for (const Eigen::VectorXd& shift : s.start_shift) {
        ASSERT_EQ(shift.size(), dimension);
        if (shift.norm() > 0) ++shifted;
      }
    }
    EXPECT_EQ(shifted, 2 * count / 3) << dimension;  // one arm moved in two of three
  }
}

// Each summary is the mean and worst of the runs `run_experiment` makes for its situations (a fit
// each, where the grid fits once per experiment and method), and counts a situation as further
// than none only when a hand is.
TEST(MeetingGrid, SummariesAreTheRunsOfEachSituation) {
  std::vector<GridSummary> rows;
  ASSERT_EQ(run_meeting_grid(default_paper_settings(), {}, rows), Status::Ok);
  ASSERT_EQ(rows.size(), 12U);
  const std::vector<Situation> situations = held_out_situations(2);
  const auto run_in = [](const Situation& situation, Coordination method, ExperimentResult& r) {
    PaperSettings settings = default_paper_settings();
    settings.situation = situation;
    return run_experiment(settings, "bezier2d", method, r);
  };
  std::vector<ExperimentResult> alone(situations.size());
  for (std::size_t i = 0; i < situations.size(); ++i)
    ASSERT_EQ(run_in(situations[i], Coordination::None, alone[i]), Status::Ok);
  for (const Coordination method : {Coordination::None, Coordination::All}) {
    const auto row = std::find_if(rows.begin(), rows.end(), [&](const GridSummary& r) {
      return r.experiment == "bezier2d" && r.method == method;
    });
    ASSERT_NE(row, rows.end());
    double gap = 0.0;
    double worst = 0.0;
    int further = 0;
    for (std::size_t i = 0; i < situations.size(); ++i) {
      ExperimentResult r;
      ASSERT_EQ(run_in(situations[i], method, r), Status::Ok);
      const ExperimentResult& none = alone[i];
      gap += r.metrics.final_gap;
      worst = std::max({worst, r.metrics.meet_error_left, r.metrics.meet_error_right});
      if (r.metrics.meet_error_left > none.metrics.meet_error_left + 5e-4 ||
          r.metrics.meet_error_right > none.metrics.meet_error_right + 5e-4) {
        ++further;
      }
    }
    EXPECT_EQ(row->situations, 27);
    EXPECT_NEAR(row->mean.final_gap, gap / 27.0, 1e-12) << to_string(method);
    EXPECT_EQ(row->worst_meet_error, worst) << to_string(method);
    EXPECT_EQ(row->further_than_none, further) << to_string(method);
    ASSERT_EQ(row->runs.size(), situations.size());
    for (std::size_t i = 0; i < situations.size(); ++i) {
      EXPECT_EQ(row->runs[i].situation.meet, situations[i].meet) << i;
      const std::vector<double>& measured = row->runs[i].result.meet;
      EXPECT_EQ(Eigen::Map<const Eigen::VectorXd>(measured.data(), 2), situations[i].meet) << i;
    }
  }
  const nlohmann::json j = nlohmann::json::parse(meeting_grid_json(rows));
  EXPECT_EQ(j.at("grid")[3].at("method"), "all");
  EXPECT_EQ(j.at("grid")[3].at("further_than_none"), rows[3].further_than_none);
  const nlohmann::json& last_run = j.at("grid")[3].at("runs")[26];
  EXPECT_EQ(last_run.at("meet"),
            nlohmann::json::array({situations[26].meet[0], situations[26].meet[1]}));
  EXPECT_EQ(last_run.at("start_shift")[1], nlohmann::json::array({-0.5, -0.5}));
  EXPECT_EQ(last_run.at("meet_error_right"), rows[3].runs[26].result.metrics.meet_error_right);
  EXPECT_NE(meeting_grid_table(rows).find("bezier3d             ctrl"), std::string::npos);
  // The figure's lines end where the runs' hands did: at their measured distance from the point.
  const Figure figure = meeting_grid_figure(rows, "bezier2d");
  ASSERT_EQ(figure.panels.size(), 4U);
  const FigurePanel& all = figure.panels[3];
  ASSERT_EQ(all.curves.size(), 2U * 27U);
  const Eigen::MatrixXd& right_line = all.curves[2 * 26 + 1].points;
  EXPECT_NEAR((right_line.col(1) - right_line.col(0)).norm(),
              rows[3].runs[26].result.metrics.meet_error_right, 1e-12);
}

}  // namespace
}  // namespace birp::offline
