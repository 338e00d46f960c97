#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <offline/synthetic_demonstrations.hpp>
#include <random>
#include <stdexcept>

namespace birp::offline {

namespace {

// method.md section 9: control points per demonstration, per arm.
using Control2 = std::array<std::array<double, 2>, 5>;
using Control3 = std::array<std::array<double, 3>, 5>;
constexpr std::array<Control2, 3> kLeft2{{{{{0, 0}, {-1, 8}, {4, 3}, {2, 1}, {4, 3}}},
                                          {{{0, -2}, {-1, 7}, {3, 2.5}, {2, 1.6}, {4, 3}}},
                                          {{{0, -1}, {-1, 8}, {4, 5.2}, {2, 1.1}, {4, 3.5}}}}};
constexpr std::array<Control2, 3> kRight2{{{{{8, 8}, {7, 1}, {4, 3}, {6, 8}, {4, 3}}},
                                           {{{8, 7}, {7, 1}, {3, 3}, {6, 6}, {4, 3}}},
                                           {{{8, 8}, {7, 1}, {4, 5}, {6, 8}, {4, 3.5}}}}};
constexpr std::array<Control3, 3> kLeft3{
    {{{{0, 0, 0}, {-1, 8, 1}, {4, 3, 2}, {2, 1, 2.5}, {3.5, 3, 4}}},
     {{{0, -2, 0}, {-1, 7, 2}, {3, 2.5, 2.5}, {2, 1.6, 3}, {3.5, 3, 5}}},
     {{{0, -1, 0}, {-1, 8, 2}, {4, 5.2, 2.5}, {2, 1.1, 2.5}, {3.5, 3.5, 4}}}}};
constexpr std::array<Control3, 3> kRight3{
    {{{{8, 8, 10}, {7, 1, 9}, {4, 3, 7}, {6, 8, 6.5}, {3.5, 3, 4}}},
     {{{8, 7, 10}, {7, 1, 9}, {3, 3, 7.5}, {6, 6, 6.5}, {3.5, 3, 5}}},
     {{{8, 8, 9}, {7, 1, 8}, {4, 5, 7.5}, {6, 8, 6}, {3.5, 3.5, 4}}}}};

template <std::size_t D>
Eigen::MatrixXd control_matrix(const std::array<std::array<double, D>, 5>& points) {
  Eigen::MatrixXd m(static_cast<Eigen::Index>(D), 5);
  for (std::size_t i = 0; i < 5; ++i) {
    for (std::size_t a = 0; a < D; ++a)
      m(static_cast<Eigen::Index>(a), static_cast<Eigen::Index>(i)) = points[i][a];
  }
  return m;
}

double min_jerk(double u) {
  u = std::clamp(u, 0.0, 1.0);
  return u * u * u * (10 - 15 * u + 6 * u * u);
}

// 0 before a, 1 after b, min-jerk in between.
double ramp(double s, double a, double b) {
  return min_jerk((s - a) / (b - a));
}

std::vector<double> sample_times(double duration, double rate) {
  const auto n = static_cast<std::size_t>(std::lround(duration * rate)) + 1;
  std::vector<double> time(n);
  for (std::size_t i = 0; i < n; ++i)
    time[i] = static_cast<double>(i) / rate;
  return time;
}

struct Random {
  std::mt19937_64 engine;
  double operator()(double half_width) {
    return std::uniform_real_distribution<double>(-half_width, half_width)(engine);
  }
  Eigen::Vector3d vector(double hx, double hy, double hz) {
    return {(*this)(hx), (*this)(hy), (*this)(hz)};
  }
};

Eigen::Quaterniond yaw(double angle) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()));
}

// A track with room for n samples of 3-D poses.
BodyTrack pose_track(std::size_t n) {
  BodyTrack track;
  track.position.resize(3, static_cast<Eigen::Index>(n));
  track.orientation.reserve(n);
  return track;
}

void check_count(int count) {
  if (count < 1 || count > 1000)
    throw std::invalid_argument("demonstration count out of [1, 1000]");
}

}  // namespace

Eigen::MatrixXd bezier_curve(const Eigen::MatrixXd& control_points, int samples) {
  const Eigen::Index degree = control_points.cols() - 1;
  Eigen::MatrixXd out = Eigen::MatrixXd::Zero(control_points.rows(), samples);
  for (int i = 0; i < samples; ++i) {
    const double s = static_cast<double>(i) / (samples - 1);
    double binomial = 1.0;
    for (Eigen::Index k = 0; k <= degree; ++k) {
      const double basis = binomial * std::pow(s, static_cast<double>(k)) *
                           std::pow(1 - s, static_cast<double>(degree - k));
      out.col(i) += basis * control_points.col(k);
      binomial = binomial * static_cast<double>(degree - k) / static_cast<double>(k + 1);
    }
  }
  return out;
}

DemonstrationSet bezier_demonstrations(int dimension) {
  if (dimension != 2 && dimension != 3) throw std::invalid_argument("bezier: dimension 2 or 3");
  DemonstrationSet set;
  set.dimension = dimension;
  for (std::size_t i = 0; i < 3; ++i) {
    Demonstration demo;
    demo.id = static_cast<int>(i);
    for (int t = 0; t < kBezierSamples; ++t)
      demo.time.push_back(kBezierDuration * t / (kBezierSamples - 1));
    const Eigen::MatrixXd left =
        dimension == 2 ? control_matrix(kLeft2[i]) : control_matrix(kLeft3[i]);
    const Eigen::MatrixXd right =
        dimension == 2 ? control_matrix(kRight2[i]) : control_matrix(kRight3[i]);
    demo.arm[0].position = bezier_curve(left, kBezierSamples);
    demo.arm[1].position = bezier_curve(right, kBezierSamples);
    set.demos.push_back(std::move(demo));
  }
  validate(set);
  return set;
}

DemonstrationSet pouring_demonstrations(int count, std::uint64_t seed) {
  check_count(count);
  Random random{std::mt19937_64(seed)};
  DemonstrationSet set;
  set.dimension = 3;
  set.has_orientation = true;
  set.object_names = {"cup"};
  const Eigen::Vector3d pour_offset(0.0, -0.13, 0.17);  // bottle relative to the cup hand
  const Eigen::Vector3d cup_in_hand(0.0, 0.0, -0.05);
  for (int i = 0; i < count; ++i) {
    const Eigen::Vector3d left_start =
        Eigen::Vector3d(0.65, 0.22, 0.95) + random.vector(0.04, 0.04, 0.04);
    const Eigen::Vector3d left_end =
        Eigen::Vector3d(0.82, 0.05, 1.02) + random.vector(0.05, 0.08, 0.04);
    const Eigen::Vector3d right_start =
        Eigen::Vector3d(0.65, -0.25, 1.00) + random.vector(0.04, 0.04, 0.04);
    const double cup_yaw = random(0.3);
    const double pour_angle = 1.6 + random(0.2);
    const std::vector<double> time = sample_times(3.0 * (1 + random(0.1)), 100.0);
    Demonstration demo;
    demo.id = i;
    demo.time = time;
    demo.arm = {pose_track(time.size()), pose_track(time.size())};
    demo.objects = {pose_track(time.size())};
    for (std::size_t t = 0; t < time.size(); ++t) {
      const double s = time[t] / time.back();
      const auto c = static_cast<Eigen::Index>(t);
      const Eigen::Vector3d lift(0, 0, 0.08 * std::sin(std::numbers::pi * s));
      const Eigen::Vector3d left = left_start + min_jerk(s) * (left_end - left_start) + lift;
      const double follow = ramp(s, 0.0, 0.75);
      const Eigen::Vector3d own = right_start + Eigen::Vector3d(0.05 * s, 0, 0) + lift;
      demo.arm[0].position.col(c) = left;
      demo.arm[1].position.col(c) = (1 - follow) * own + follow * (left + pour_offset);
      demo.objects[0].position.col(c) = left + cup_in_hand;
      demo.arm[0].orientation.push_back(yaw(cup_yaw));
      demo.objects[0].orientation.push_back(yaw(cup_yaw));
      demo.arm[1].orientation.push_back(Eigen::Quaterniond(
          Eigen::AngleAxisd(-pour_angle * ramp(s, 0.75, 1.0), Eigen::Vector3d::UnitX())));
    }
    set.demos.push_back(std::move(demo));
  }
  validate(set);
  return set;
}

DemonstrationSet box_carrying_demonstrations(int count, std::uint64_t seed) {
  check_count(count);
  Random random{std::mt19937_64(seed)};
  DemonstrationSet set;
  set.dimension = 3;
  set.has_orientation = true;
  set.object_names = {"box"};
  constexpr double kHalfWidth = 0.15;
  constexpr double kGrasp = 0.4;   // phase at which the hands hold the box
  constexpr double kPlaced = 0.8;  // phase at which the box is at its destination
  for (int i = 0; i < count; ++i) {
    const Eigen::Vector3d box_start =
        Eigen::Vector3d(0.75, 0.0, 0.95) + random.vector(0.04, 0.05, 0.02);
    const Eigen::Vector3d box_end =
        Eigen::Vector3d(0.78, 0.0, 1.12) + random.vector(0.05, 0.12, 0.04);
    const double yaw_start = random(0.2);
    const double yaw_end = yaw_start + random(0.1);
    const std::array<Eigen::Vector3d, 2> hand_start{
        Eigen::Vector3d(0.62, 0.25, 1.05) + random.vector(0.03, 0.03, 0.03),
        Eigen::Vector3d(0.62, -0.25, 1.05) + random.vector(0.03, 0.03, 0.03)};
    const std::vector<double> time = sample_times(4.0 * (1 + random(0.1)), 100.0);
    Demonstration demo;
    demo.id = i;
    demo.time = time;
    demo.arm = {pose_track(time.size()), pose_track(time.size())};
    demo.objects = {pose_track(time.size())};
    for (std::size_t t = 0; t < time.size(); ++t) {
      const double s = time[t] / time.back();
      const auto c = static_cast<Eigen::Index>(t);
      const double carried = ramp(s, kGrasp, kPlaced);
      const Eigen::Quaterniond box_q = yaw(yaw_start + carried * (yaw_end - yaw_start));
      const Eigen::Vector3d box =
          box_start + carried * (box_end - box_start) +
          Eigen::Vector3d(0, 0, 0.05 * std::sin(std::numbers::pi * carried));
      demo.objects[0].position.col(c) = box;
      demo.objects[0].orientation.push_back(box_q);
      for (std::size_t h = 0; h < 2; ++h) {
        const double side = h == 0 ? 1.0 : -1.0;  // the left hand holds the box's +y side
        const Eigen::Vector3d outward = box_q * Eigen::Vector3d(0, side, 0);
        const Eigen::Vector3d grasp = box + kHalfWidth * outward;
        Eigen::Vector3d hand;
        if (s < kGrasp) {
          // Reach a point 6 cm outside the grasp by 0.3, then close in.
          const Eigen::Vector3d pre = grasp + 0.06 * outward;
          hand = hand_start[h] + ramp(s, 0.0, 0.3) * (pre - hand_start[h]) +
                 ramp(s, 0.3, kGrasp) * (grasp - pre);
        } else {
          hand = grasp + ramp(s, kPlaced, 1.0) * (0.08 * outward + Eigen::Vector3d(0, 0, 0.03));
        }
        demo.arm[h].position.col(c) = hand;
        demo.arm[h].orientation.push_back(
            Eigen::Quaterniond::Identity().slerp(ramp(s, 0.0, kGrasp), box_q));
      }
    }
    set.demos.push_back(std::move(demo));
  }
  validate(set);
  return set;
}

bool is_fixed_synthetic_set(const std::string& kind) {
  return kind == "bezier2d" || kind == "bezier3d";
}

DemonstrationSet synthetic_demonstrations(const std::string& kind, int count, std::uint64_t seed) {
  if (is_fixed_synthetic_set(kind)) return bezier_demonstrations(kind == "bezier2d" ? 2 : 3);
  if (kind == "pouring") return pouring_demonstrations(count, seed);
  if (kind == "box") return box_carrying_demonstrations(count, seed);
  throw std::invalid_argument("unknown kind '" + kind + "' (bezier2d, bezier3d, pouring, box)");
}

}  // namespace birp::offline
