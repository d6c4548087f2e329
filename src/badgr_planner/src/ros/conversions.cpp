#include "badgr_planner/conversions.hpp"

#include <boost/make_shared.hpp>
#include <cv_bridge/cv_bridge.h>
#include <opencv2/imgproc.hpp>
#include <sensor_msgs/image_encodings.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

namespace badgr_planner {
namespace enc = sensor_msgs::image_encodings;

void Conversions::imageToRgb(const sensor_msgs::Image& msg, int height, int width,
                             std::vector<std::uint8_t>& out) {
  out.resize(static_cast<size_t>(height) * width * 3);
  if (msg.encoding == enc::RGB8 && static_cast<int>(msg.height) == height &&
      static_cast<int>(msg.width) == width) {
    // The common case (the sim publishes the model's size): copy the rows, honouring the step.
    if (msg.step < static_cast<uint32_t>(3 * width) ||
        msg.data.size() < static_cast<size_t>(msg.step) * height)
      throw std::runtime_error("image data shorter than step * height");
    for (int r = 0; r < height; ++r)
      std::memcpy(out.data() + static_cast<size_t>(r) * width * 3,
                  msg.data.data() + static_cast<size_t>(r) * msg.step, static_cast<size_t>(width) * 3);
    return;
  }
  if (msg.encoding != enc::RGB8 && msg.encoding != enc::BGR8 && msg.encoding != enc::RGBA8 &&
      msg.encoding != enc::BGRA8 && msg.encoding != enc::MONO8)
    throw std::runtime_error("unsupported image encoding '" + msg.encoding +
                             "' (rgb8, bgr8, rgba8, bgra8, mono8)");
  cv_bridge::CvImageConstPtr cv;
  try {
    cv = cv_bridge::toCvCopy(msg, enc::RGB8);
  } catch (const cv_bridge::Exception& e) {
    throw std::runtime_error(std::string("cannot convert image: ") + e.what());
  }
  cv::Mat dst(height, width, CV_8UC3, out.data());
  cv::resize(cv->image, dst, dst.size(), 0, 0, cv::INTER_AREA);
}

void Conversions::scanToPoints(const sensor_msgs::LaserScan& scan, const LaserPose& laser,
                               std::vector<Eigen::Vector2f>& points) {
  points.clear();
  points.reserve(scan.ranges.size());
  const double c = std::cos(laser.yaw_rad), s = std::sin(laser.yaw_rad);
  for (size_t i = 0; i < scan.ranges.size(); ++i) {
    const float r = scan.ranges[i];
    if (!std::isfinite(r) || r < scan.range_min || r > scan.range_max) continue;
    const double a = scan.angle_min + static_cast<double>(i) * scan.angle_increment;
    const double lx = r * std::cos(a), ly = r * std::sin(a);
    points.emplace_back(static_cast<float>(laser.x_m + c * lx - s * ly),
                        static_cast<float>(laser.y_m + s * lx + c * ly));
  }
}

visualization_msgs::MarkerArrayPtr Conversions::candidatesToMarkers(const Predictions& pred, int best,
                                                                    int max_candidates,
                                                                    const Eigen::Vector2f& goal,
                                                                    const std_msgs::Header& header) {
  auto arr = boost::make_shared<visualization_msgs::MarkerArray>();
  const int N = pred.samples(), H = pred.horizon();
  const int count = std::min(N, std::max(0, max_candidates));
  const int stride = count > 0 ? std::max(1, N / count) : 1;
  auto strip = [&](int n, const std::string& ns, int id, double width) {
    visualization_msgs::Marker m;
    m.header = header;
    m.ns = ns;
    m.id = id;
    m.type = visualization_msgs::Marker::LINE_STRIP;
    m.action = visualization_msgs::Marker::ADD;
    m.pose.orientation.w = 1.0;
    m.scale.x = width;
    geometry_msgs::Point origin;
    m.points.push_back(origin);
    for (int h = 0; h < H; ++h) {
      geometry_msgs::Point p;
      p.x = pred.position(n, 2 * h);
      p.y = pred.position(n, 2 * h + 1);
      m.points.push_back(p);
    }
    return m;
  };
  for (int k = 0; k < count; ++k) {
    const int n = k * stride;
    visualization_msgs::Marker m = strip(n, "candidates", k, 0.02);
    const float coll = pred.collision.row(n).maxCoeff();
    const float bump = pred.bumpy.row(n).maxCoeff();
    m.color.r = coll;
    m.color.g = std::max(0.0f, 1.0f - std::max(coll, bump));
    m.color.b = bump * (1.0f - coll);
    m.color.a = 0.6f;
    arr->markers.push_back(m);
  }
  if (best >= 0 && best < N) {
    visualization_msgs::Marker m = strip(best, "plan", 0, 0.06);
    m.color.r = m.color.g = m.color.b = m.color.a = 1.0f;
    arr->markers.push_back(m);
  }
  visualization_msgs::Marker g;
  g.header = header;
  g.ns = "goal_direction";
  g.id = 0;
  g.type = visualization_msgs::Marker::ARROW;
  g.action = visualization_msgs::Marker::ADD;
  g.pose.orientation.w = 1.0;
  g.scale.x = 0.05;
  g.scale.y = 0.1;
  g.scale.z = 0.1;
  g.color.r = 1.0f;
  g.color.g = 0.8f;
  g.color.a = 1.0f;
  const float d = goal.norm();
  const float len = d > 1e-6f ? std::min(d, 3.0f) / d : 0.0f;
  geometry_msgs::Point a, b;
  b.x = goal.x() * len;
  b.y = goal.y() * len;
  g.points = {a, b};
  arr->markers.push_back(g);
  return arr;
}

void Conversions::fillPlan(const ActionSequence& plan, const Predictions& pred, int best, float reward,
                           badgr_msgs::Plan* out) {
  for (int h = 0; h < plan.rows(); ++h) {
    out->linear_mps.push_back(plan(h, kLinear));
    out->angular_radps.push_back(plan(h, kAngular));
    out->collision_prob.push_back(pred.collision(best, h));
    out->bumpy_prob.push_back(pred.bumpy(best, h));
    out->position_x_m.push_back(pred.position(best, 2 * h));
    out->position_y_m.push_back(pred.position(best, 2 * h + 1));
  }
  out->reward = reward;
}

}  // namespace badgr_planner
