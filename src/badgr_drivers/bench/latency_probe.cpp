// Latency probe for bench/detectors.py: a nodelet loaded into the detectors' manager that publishes stamped
// scans (10 Hz), IMU samples (100 Hz), commands and odometry (10 Hz) as shared pointers and measures, for
// every events/* message, receive time minus header stamp (both ros::Time::now(), wall clock). Publisher,
// detectors and subscriber share one process: roscpp hands the pointers over without serialising.
//
// Private parameters: ~output (required; written when done, atomically: a JSON object with the lists
// "lidar", "imu", "bumpiness" in ms, "wakeup_late" (how late the publishing thread woke for each message
// of the window, ms: the machine's scheduling jitter at the manager's priority), or "error"), ~seconds (15),
// ~warmup_s (2), ~connect_timeout_s (30).
#include <badgr_msgs/Bumpiness.h>
#include <badgr_msgs/Collision.h>
#include <geometry_msgs/Twist.h>
#include <nav_msgs/Odometry.h>
#include <nodelet/nodelet.h>
#include <ros/ros.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/LaserScan.h>

#include <atomic>
#include <boost/make_shared.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <mutex>
#include <pluginlib/class_list_macros.hpp>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace badgr_drivers {

namespace {
using Clock = std::chrono::steady_clock;
Clock::duration wallSeconds(double s) {
  return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s));
}
}  // namespace

class LatencyProbe : public nodelet::Nodelet {
 public:
  ~LatencyProbe() override {
    stop_ = true;
    if (thread_.joinable()) thread_.join();
  }

 private:
  // One events/* stream: latencies of the messages stamped inside the measured window.
  struct Stream {
    std::vector<double> ms;
    bool after_end = false;  // an event stamped after the window arrived: all earlier ones have too
  };

  void onInit() override {
    ros::NodeHandle nh = getNodeHandle();
    ros::NodeHandle pnh = getPrivateNodeHandle();
    if (!pnh.getParam("output", output_) || output_.empty()) throw std::runtime_error("~output is required");
    pnh.param("seconds", seconds_, 15.0);
    pnh.param("warmup_s", warmup_s_, 2.0);
    pnh.param("connect_timeout_s", connect_timeout_s_, 30.0);
    scan_pub_ = nh.advertise<sensor_msgs::LaserScan>("scan", 10);
    imu_pub_ = nh.advertise<sensor_msgs::Imu>("imu/data", 100);
    cmd_pub_ = nh.advertise<geometry_msgs::Twist>("cmd_vel", 10);
    odom_pub_ = nh.advertise<nav_msgs::Odometry>("odometry/filtered", 10);
    subs_.push_back(nh.subscribe<badgr_msgs::Collision>(
        "lidar/events/collision", 100,
        [this](const badgr_msgs::Collision::ConstPtr& m) { received(&lidar_, m->header.stamp); }));
    subs_.push_back(nh.subscribe<badgr_msgs::Collision>(
        "imu/events/collision", 100,
        [this](const badgr_msgs::Collision::ConstPtr& m) { received(&imu_, m->header.stamp); }));
    subs_.push_back(nh.subscribe<badgr_msgs::Bumpiness>(
        "events/bumpiness", 100,
        [this](const badgr_msgs::Bumpiness::ConstPtr& m) { received(&bump_, m->header.stamp); }));
    thread_ = std::thread([this] { run(); });  // never block in onInit
  }

  void received(Stream* s, const ros::Time& stamp) {
    const ros::Time now = ros::Time::now();
    std::lock_guard<std::mutex> lock(mutex_);
    if (!window_set_) return;
    if (stamp > end_) {
      s->after_end = true;
    } else if (stamp >= start_) {
      s->ms.push_back((now - stamp).toSec() * 1000.0);
    }
  }

  bool connected() const {
    for (const auto& p : {scan_pub_, imu_pub_, cmd_pub_, odom_pub_})
      if (p.getNumSubscribers() == 0) return false;
    for (const auto& s : subs_)
      if (s.getNumPublishers() == 0) return false;
    return true;
  }

  bool drained() {
    std::lock_guard<std::mutex> lock(mutex_);
    return lidar_.after_end && imu_.after_end && bump_.after_end;
  }

  void run() {
    const Clock::time_point connect_deadline = Clock::now() + wallSeconds(connect_timeout_s_);
    while (!connected()) {
      if (stop_ || !ros::ok()) return;
      if (Clock::now() > connect_deadline) return writeError("the detectors did not connect");
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    sensor_msgs::LaserScan scan;
    scan.header.frame_id = "laser";
    scan.angle_min = -M_PI;
    scan.angle_increment = 2.0 * M_PI / 360.0;
    scan.angle_max = scan.angle_min + 359 * scan.angle_increment;
    scan.range_min = 0.1;
    scan.range_max = 12.0;
    std::mt19937 rng(3);
    std::uniform_real_distribution<float> range(0.5f, 11.0f);
    scan.ranges.resize(360);
    for (float& r : scan.ranges) r = range(rng);

    const ros::Time t0 = ros::Time::now();
    {
      std::lock_guard<std::mutex> lock(mutex_);
      start_ = t0 + ros::Duration(warmup_s_);
      end_ = start_ + ros::Duration(seconds_);
      window_set_ = true;
    }
    // 100 Hz on the steady clock; after the window, until every stream has shown an event stamped after it.
    const Clock::time_point c0 = Clock::now();
    const double drain_limit_s = warmup_s_ + seconds_ + 5.0;
    for (int64_t k = 0; !stop_ && ros::ok(); ++k) {
      const double t = 0.01 * static_cast<double>(k);
      if (t > warmup_s_ + seconds_ && drained()) break;
      if (t > drain_limit_s) return writeError("events stopped arriving");
      const Clock::time_point due = c0 + wallSeconds(t);
      std::this_thread::sleep_until(due);
      if (t >= warmup_s_ && t <= warmup_s_ + seconds_) {
        const double late_ms = std::chrono::duration<double, std::milli>(Clock::now() - due).count();
        std::lock_guard<std::mutex> lock(mutex_);
        wakeup_late_ms_.push_back(late_ms);
      }
      // Fresh messages each time (never touched after publishing); built before the stamp is taken.
      sensor_msgs::ImuPtr imu = boost::make_shared<sensor_msgs::Imu>();
      imu->header.frame_id = "imu_link";
      imu->linear_acceleration.z = 9.81;
      imu->angular_velocity.x = (k % 2) ? 0.2 : -0.2;
      sensor_msgs::LaserScanPtr s;
      nav_msgs::OdometryPtr odom;
      geometry_msgs::TwistPtr cmd;
      if (k % 10 == 0) {
        s = boost::make_shared<sensor_msgs::LaserScan>(scan);
        odom = boost::make_shared<nav_msgs::Odometry>();
        odom->twist.twist.linear.x = 1.0;
        cmd = boost::make_shared<geometry_msgs::Twist>();
        cmd->linear.x = 1.0;
      }
      const ros::Time stamp = ros::Time::now();
      imu->header.stamp = stamp;
      imu_pub_.publish(imu);
      if (s) {
        s->header.stamp = stamp;
        scan_pub_.publish(s);
        cmd_pub_.publish(cmd);
        odom->header.stamp = stamp;
        odom_pub_.publish(odom);
      }
    }
    if (!stop_) writeResult();
  }

  static void writeList(std::ostringstream* out, const char* key, const std::vector<double>& v) {
    *out << '"' << key << "\": [";
    for (std::size_t i = 0; i < v.size(); ++i) *out << (i ? ", " : "") << v[i];
    *out << ']';
  }

  // Written to a temporary name, then renamed: the reader never sees half a file.
  void writeFile(const std::string& body) {
    const std::string tmp = output_ + ".tmp";
    std::FILE* f = std::fopen(tmp.c_str(), "w");
    if (!f) {
      NODELET_ERROR("latency probe: cannot write %s", tmp.c_str());
      return;
    }
    std::fputs(body.c_str(), f);
    std::fclose(f);
    std::rename(tmp.c_str(), output_.c_str());
  }

  void writeError(const std::string& what) {
    NODELET_ERROR("latency probe: %s", what.c_str());
    writeFile("{\"error\": \"" + what + "\"}\n");
  }

  void writeResult() {
    std::ostringstream out;
    out.precision(9);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      out << '{';
      writeList(&out, "lidar", lidar_.ms);
      out << ", ";
      writeList(&out, "imu", imu_.ms);
      out << ", ";
      writeList(&out, "bumpiness", bump_.ms);
      out << ", ";
      writeList(&out, "wakeup_late", wakeup_late_ms_);
      out << "}\n";
    }
    writeFile(out.str());
  }

  std::string output_;
  double seconds_ = 15.0, warmup_s_ = 2.0, connect_timeout_s_ = 30.0;
  ros::Publisher scan_pub_, imu_pub_, cmd_pub_, odom_pub_;
  std::vector<ros::Subscriber> subs_;
  std::mutex mutex_;
  bool window_set_ = false;
  ros::Time start_, end_;
  Stream lidar_, imu_, bump_;
  std::vector<double> wakeup_late_ms_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace badgr_drivers

PLUGINLIB_EXPORT_CLASS(badgr_drivers::LatencyProbe, nodelet::Nodelet)
