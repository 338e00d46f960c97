#include <algorithm>
#include <cctype>
#include <cmath>
#include <offline/motive_import.hpp>
#include <offline/text_fields.hpp>
#include <stdexcept>

namespace birp::offline {

namespace {

using Samples = Eigen::Matrix<double, 7, Eigen::Dynamic>;

Eigen::Quaterniond quaternion(const Samples& s, Eigen::Index t) {
  return Eigen::Quaterniond(s(3, t), s(0, t), s(1, t), s(2, t)).normalized();
}

// Fills occlusions no longer than max_gap in place; refuses longer ones and unbounded ones.
void fill_gaps(Samples& s, const MotiveTake& take, const std::string& body, double max_gap) {
  const Eigen::Index n = s.cols();
  const auto frame = [&](Eigen::Index t) {
    return std::to_string(take.frame[static_cast<std::size_t>(t)]);
  };
  Eigen::Index t = 0;
  while (t < n) {
    if (!s.col(t).hasNaN()) {
      ++t;
      continue;
    }
    Eigen::Index end = t;
    while (end < n && s.col(end).hasNaN())
      ++end;
    if (t == 0 || end == n) {
      throw std::invalid_argument(take.source + ": " + body + " is occluded in frames " + frame(t) +
                                  "-" + frame(end - 1) + ", up to the " +
                                  (t == 0 ? "first" : "last") +
                                  " frame: nothing to interpolate from (exclude them with "
                                  "--segments)");
    }
    const double before = take.time[static_cast<std::size_t>(t - 1)];
    const double after = take.time[static_cast<std::size_t>(end)];
    const double missing = after - before - 1.0 / take.frame_rate;
    if (missing > max_gap + 1e-9) {
      throw std::invalid_argument(take.source + ": " + body + " is occluded in frames " + frame(t) +
                                  "-" + frame(end - 1) + " (" +
                                  format_number(std::round(missing * 1e3) / 1e3) +
                                  " s, longer than --max-gap " + format_number(max_gap) + " s)");
    }
    Eigen::Quaterniond q0 = quaternion(s, t - 1);
    Eigen::Quaterniond q1 = quaternion(s, end);
    for (Eigen::Index i = t; i < end; ++i) {
      const double a = (take.time[static_cast<std::size_t>(i)] - before) / (after - before);
      const Eigen::Quaterniond q = q0.slerp(a, q1);
      s.col(i).head<4>() << q.x(), q.y(), q.z(), q.w();
      s.col(i).tail<3>() = (1 - a) * s.col(t - 1).tail<3>() + a * s.col(end).tail<3>();
    }
    t = end;
  }
}

BodyTrack to_robot(const Samples& s, const MotiveTake& take, const RobotMapping& mapping) {
  BodyTrack track;
  track.position.resize(3, s.cols());
  for (Eigen::Index t = 0; t < s.cols(); ++t) {
    track.position.col(t) = mapping.position(take.metres_per_unit * s.col(t).tail<3>());
    Eigen::Quaterniond q = mapping.orientation(quaternion(s, t));
    if (!track.orientation.empty() && q.coeffs().dot(track.orientation.back().coeffs()) < 0) {
      q.coeffs() = -q.coeffs();  // the same rotation, continuous with the previous sample
    }
    track.orientation.push_back(q);
  }
  return track;
}

}  // namespace

MotiveObject parse_motive_object(const std::string& spec) {
  const std::size_t eq = spec.find('=');
  if (eq == std::string::npos) return {spec, object_name_for(spec)};
  return {spec.substr(0, eq), spec.substr(eq + 1)};
}

std::vector<std::string> motive_bodies(const MotiveImportOptions& options) {
  std::vector<std::string> bodies{options.left, options.right};
  for (const MotiveObject& o : options.objects)
    bodies.push_back(o.body);
  return bodies;
}

SegmentedTake segment_take(const DemonstrationSet& take, const std::string& segments,
                           const RestRule& rule) {
  SegmentedTake out;
  if (segments == "auto") {
    out.ranges = find_motion_segments(take.demos.front(), rule);
    if (out.ranges.empty())
      throw std::runtime_error("no motion found between rests: nothing to import");
  } else {
    out.ranges = parse_time_ranges(segments);
  }
  out.set = split_demonstrations(take, out.ranges);
  return out;
}

std::string object_name_for(const std::string& body) {
  std::string name;
  for (const char c : body) {
    name += std::isalnum(static_cast<unsigned char>(c)) != 0
                ? static_cast<char>(std::tolower(static_cast<unsigned char>(c)))
                : '_';
  }
  if (name.empty() || std::isalpha(static_cast<unsigned char>(name[0])) == 0) name = "o_" + name;
  return name;
}

DemonstrationSet import_motive(const MotiveTake& take, const MotiveImportOptions& options) {
  if (!(options.max_gap >= 0.0)) throw std::invalid_argument("--max-gap must be >= 0");
  DemonstrationSet set;
  set.dimension = 3;
  set.has_orientation = true;
  Demonstration demo;
  demo.time = take.time;
  const auto track = [&](const std::string& body) {
    const auto it = take.samples.find(body);
    if (it == take.samples.end()) {
      throw std::invalid_argument(take.source + ": rigid body '" + body + "' was not read");
    }
    Samples s = it->second;
    fill_gaps(s, take, body, options.max_gap);
    return to_robot(s, take, options.mapping);
  };
  demo.arm[0] = track(options.left);
  demo.arm[1] = track(options.right);
  for (const MotiveObject& o : options.objects) {
    set.object_names.push_back(o.name);
    demo.objects.push_back(track(o.body));
  }
  set.demos.push_back(std::move(demo));
  validate(set);
  return set;
}

std::vector<TimeRange> parse_time_ranges(const std::string& text) {
  std::vector<TimeRange> out;
  for (const std::string_view range : split_fields(text)) {
    const std::size_t colon = range.find(':');
    TimeRange r;
    if (colon == std::string_view::npos || !parse_number(range.substr(0, colon), r.begin) ||
        !parse_number(range.substr(colon + 1), r.end)) {
      throw std::invalid_argument("segments '" + text +
                                  "': expected BEGIN:END[,BEGIN:END...] in s");
    }
    out.push_back(r);
  }
  return out;
}

std::vector<TimeRange> find_motion_segments(const Demonstration& take, const RestRule& rule) {
  const std::size_t n = take.samples();
  const auto t = [&](std::size_t i) { return take.time[i]; };
  // The larger of the two hands' speeds, by central differences, smoothed by a moving average.
  std::vector<double> speed(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t a = i == 0 ? 0 : i - 1;
    const std::size_t b = i + 1 == n ? i : i + 1;
    for (const BodyTrack& arm : take.arm) {
      const double v = (arm.position.col(static_cast<Eigen::Index>(b)) -
                        arm.position.col(static_cast<Eigen::Index>(a)))
                           .norm() /
                       (t(b) - t(a));
      speed[i] = std::max(speed[i], v);
    }
  }
  std::vector<bool> rest(n);
  for (std::size_t i = 0, lo = 0, hi = 0; i < n; ++i) {
    while (t(lo) < t(i) - rule.smoothing / 2)
      ++lo;
    while (hi + 1 < n && t(hi + 1) <= t(i) + rule.smoothing / 2)
      ++hi;
    double sum = 0.0;
    for (std::size_t k = lo; k <= hi; ++k)
      sum += speed[k];
    rest[i] = sum / static_cast<double>(hi - lo + 1) < rule.rest_speed;
  }
  // Long rests split; motion between them (short rests included) forms a segment.
  std::vector<TimeRange> rests;
  for (std::size_t i = 0; i < n;) {
    if (!rest[i]) {
      ++i;
      continue;
    }
    std::size_t end = i;
    while (end + 1 < n && rest[end + 1])
      ++end;
    if (t(end) - t(i) >= rule.min_rest) rests.push_back({t(i), t(end)});
    i = end + 1;
  }
  // The margin reaches at most halfway into a rest, so neighbouring segments never overlap.
  const auto reach = [&](const TimeRange& pause) {
    return std::min(rule.margin, (pause.end - pause.begin) / 2);
  };
  std::vector<TimeRange> segments;
  double begin = t(0);
  double before = rule.margin;
  for (std::size_t r = 0; r <= rests.size(); ++r) {
    const double end = r < rests.size() ? rests[r].begin : t(n - 1);
    const double after = r < rests.size() ? reach(rests[r]) : rule.margin;
    TimeRange s{std::max(t(0), begin - before), std::min(t(n - 1), end + after)};
    if (s.end - s.begin >= rule.min_length && end > begin) segments.push_back(s);
    if (r < rests.size()) {
      begin = rests[r].end;
      before = after;
    }
  }
  return segments;
}

DemonstrationSet split_demonstrations(const DemonstrationSet& take,
                                      const std::vector<TimeRange>& ranges) {
  if (take.demos.size() != 1) throw std::invalid_argument("split a single take");
  const Demonstration& whole = take.demos.front();
  DemonstrationSet out = take;
  out.demos.clear();
  for (const TimeRange& r : ranges) {
    const std::string what =
        "segment " + format_number(r.begin) + ":" + format_number(r.end) + " s";
    if (!(r.end > r.begin)) throw std::invalid_argument(what + " is empty or reversed");
    if (r.begin < whole.time.front() - 1e-9 || r.end > whole.time.back() + 1e-9) {
      throw std::invalid_argument(
          what + " lies outside the take (0:" + format_number(whole.time.back()) + " s)");
    }
    std::vector<Eigen::Index> keep;
    for (std::size_t i = 0; i < whole.samples(); ++i) {
      if (whole.time[i] >= r.begin - 1e-9 && whole.time[i] <= r.end + 1e-9) {
        keep.push_back(static_cast<Eigen::Index>(i));
      }
    }
    if (keep.size() < 2) throw std::invalid_argument(what + " holds fewer than 2 samples");
    Demonstration demo;
    demo.id = static_cast<int>(out.demos.size());
    const auto slice = [&](const BodyTrack& body) {
      BodyTrack part;
      part.position = body.position(Eigen::all, keep);
      for (const Eigen::Index i : keep) {
        if (!body.orientation.empty())
          part.orientation.push_back(body.orientation[static_cast<std::size_t>(i)]);
      }
      return part;
    };
    for (const Eigen::Index i : keep)
      demo.time.push_back(whole.time[static_cast<std::size_t>(i)] -
                          whole.time[static_cast<std::size_t>(keep.front())]);
    demo.arm = {slice(whole.arm[0]), slice(whole.arm[1])};
    for (const BodyTrack& o : whole.objects)
      demo.objects.push_back(slice(o));
    out.demos.push_back(std::move(demo));
  }
  validate(out);
  return out;
}

}  // namespace birp::offline
