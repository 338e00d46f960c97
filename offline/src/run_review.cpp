#include <cmath>
#include <offline/csv_table.hpp>
#include <offline/run_review.hpp>
#include <stdexcept>
#include <vector>

namespace birp::offline {
namespace {

Eigen::Index column(const Table& table, const std::string& name, const std::string& source) {
  for (std::size_t c = 0; c < table.columns.size(); ++c) {
    if (table.columns[c] == name) return static_cast<Eigen::Index>(c);
  }
  throw std::invalid_argument(source + ": no column '" + name + "' (is it birp-runtime's --log?)");
}

// The planned positions at `phase`, linear between the grid's samples.
Eigen::Vector3d planned_at(const Eigen::MatrixXd& planned, double phase) {
  const double at = std::clamp(phase, 0.0, 1.0) * static_cast<double>(planned.cols() - 1);
  const auto k = std::min(static_cast<Eigen::Index>(at), planned.cols() - 2);
  const double w = at - static_cast<double>(k);
  return (1.0 - w) * planned.col(k) + w * planned.col(k + 1);
}

}  // namespace

RunReview review_run(const std::filesystem::path& log, const Eigen::MatrixXd& planned,
                     const SerialChain<double, curi::kArmJoints>& arm, LoggedArm which) {
  if (planned.rows() != 3 || planned.cols() < 2) {
    throw std::invalid_argument("the motion must be 3-D with at least 2 samples");
  }
  std::vector<std::vector<std::string>> text;
  const std::string source = log.string();
  const bool follower = which == LoggedArm::Follower;
  const std::string prefix = follower ? "" : (which == LoggedArm::LeftOfTwo ? "left_" : "right_");
  const Table table =
      follower ? read_csv_table(log, {"status", "arm_phase"}, text)
               : read_csv_table(log, {"status", "left_arm_phase", "right_arm_phase"}, text);
  const Eigen::Index time = column(table, "time_s", source);
  const Eigen::Index phase = column(table, "phase", source);
  const Eigen::Index leader = follower ? column(table, "leader_x", source) : 0;
  const Eigen::Index reference = column(table, prefix + "ref_x", source);
  const Eigen::Index measured = column(table, prefix + "measured_q1", source);
  for (int j = 2; j <= curi::kArmJoints; ++j)
    (void)column(table, prefix + "measured_q" + std::to_string(j), source);

  std::vector<Eigen::Index> commanded;
  for (Eigen::Index r = 0; r < table.values.rows(); ++r) {
    const std::string& status = text[0][static_cast<std::size_t>(r)];
    if (status == "tracking" || status == "finished") commanded.push_back(r);
  }
  if (commanded.empty()) throw std::invalid_argument(source + ": no cycle was commanded");

  RunReview review;
  review.logged_cycles = static_cast<std::size_t>(table.values.rows());
  const auto n = static_cast<Eigen::Index>(commanded.size());
  review.time.resize(n);
  review.phase.resize(n);
  review.executed.resize(3, n);
  review.planned.resize(3, n);
  review.distance.resize(n);
  review.leader.resize(3, follower ? n : 0);
  review.reference.resize(3, n);
  review.tracking_error.resize(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const auto row = table.values.row(commanded[static_cast<std::size_t>(i)]);
    const Vec<double, curi::kArmJoints> q = row.segment<curi::kArmJoints>(measured).transpose();
    RigidTransform<double> tool;
    if (!is_ok(forward_kinematics(arm, q, tool))) {
      throw std::invalid_argument(source + ": measured joints that are not finite");
    }
    review.time[i] = row[time] - table.values(commanded.front(), time);
    review.phase[i] = row[phase];
    review.executed.col(i) = tool.translation;
    review.planned.col(i) = planned_at(planned, row[phase]);
    review.distance[i] = (review.executed.col(i) - review.planned.col(i)).norm();
    if (follower) review.leader.col(i) = row.segment<3>(leader).transpose();
    review.reference.col(i) = row.segment<3>(reference).transpose();
    review.tracking_error[i] = (review.executed.col(i) - review.reference.col(i)).norm();
  }
  return review;
}

HandsReview review_hands(const RunReview& left, const RunReview& right) {
  // Two reviews of one log always agree here; this guards against pairing two runs.
  if (left.executed.cols() != right.executed.cols() || left.time != right.time) {
    throw std::invalid_argument("the two reviews are not of the same run");
  }
  HandsReview hands;
  hands.executed = (left.executed - right.executed).colwise().norm().transpose();
  hands.planned = (left.planned - right.planned).colwise().norm().transpose();
  hands.error = hands.executed - hands.planned;
  return hands;
}

Figure review_figure(const RunReview& review, const Eigen::MatrixXd& planned_leader,
                     const std::string& title) {
  Figure figure;
  figure.title = title;
  figure.columns = 2;
  FigurePanel paths{"both hands: executed, and planned (dashed)", {}, {}, {}};
  paths.curves.push_back({planned_leader, kLeftColor, 1.0, 0.35, true});
  paths.curves.push_back({review.leader, kLeftColor, 1.5, 1.0, false});
  paths.curves.push_back({review.planned, kRightColor, 1.5, 0.6, true});
  paths.curves.push_back({review.executed, kRightColor, 2.0, 1.0, false});
  figure.panels.push_back(std::move(paths));
  // Phase in percent against the distance in mm: both about 0..100 on equal axes.
  Eigen::MatrixXd distance(2, review.distance.size());
  distance.row(0) = 100.0 * review.phase.transpose();
  distance.row(1) = 1000.0 * review.distance.transpose();
  FigurePanel error{"follower to plan, mm, over the phase, %", {}, {}, {}};
  error.curves.push_back({distance, kRightColor, 1.5, 1.0, false});
  figure.panels.push_back(std::move(error));
  figure.legend = {{"leader (planned light, as received solid)", kLeftColor},
                   {"follower (planned dashed, executed solid)", kRightColor}};
  return figure;
}

Figure review_figure(const RunReview& left, const RunReview& right, const HandsReview& hands,
                     const std::string& title) {
  Figure figure;
  figure.title = title;
  figure.columns = 2;
  FigurePanel paths{"both hands: executed, and planned (dashed)", {}, {}, {}};
  for (const auto& [review, color] :
       {std::pair{&left, kLeftColor}, std::pair{&right, kRightColor}}) {
    paths.curves.push_back({review->planned, color, 1.5, 0.6, true});
    paths.curves.push_back({review->executed, color, 2.0, 1.0, false});
  }
  figure.panels.push_back(std::move(paths));
  // Phase in percent against millimetres: both about 0..100 on equal axes.
  const auto over_phase = [&](const Eigen::VectorXd& metres) {
    Eigen::MatrixXd curve(2, metres.size());
    curve.row(0) = 100.0 * left.phase.transpose();
    curve.row(1) = 1000.0 * metres.transpose();
    return curve;
  };
  FigurePanel error{
      "each hand to its plan, and the hands' distance to the plan's (black), mm, "
      "over the phase, %",
      {},
      {},
      {}};
  error.curves.push_back({over_phase(left.distance), kLeftColor, 1.5, 1.0, false});
  error.curves.push_back({over_phase(right.distance), kRightColor, 1.5, 1.0, false});
  error.curves.push_back({over_phase(hands.error.cwiseAbs()), "#000000", 1.5, 1.0, false});
  figure.panels.push_back(std::move(error));
  figure.legend = {{"left hand (planned dashed, executed solid)", kLeftColor},
                   {"right hand", kRightColor}};
  return figure;
}

}  // namespace birp::offline
