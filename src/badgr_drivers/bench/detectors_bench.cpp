// Core throughput of the three detectors (no ROS): prints one JSON object.
//   usage: detectors_bench [scans] [imu_samples]
// The LIDAR detector runs in 5 interleaved rounds of the cached-geometry path (LidarCollision::process) and
// the straightforward reference (lidarCollisionReference), scans/5 each (a quarter of that for the slow
// reference): the rates are the medians of the rounds, the speed-up the median of the per-round ratios
// (neighbours in time share the machine's load).
#include <algorithm>
#include <chrono>
#include <cinttypes>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <vector>

#include "badgr_drivers/core/bumpiness.hpp"
#include "badgr_drivers/core/imu_collision.hpp"
#include "badgr_drivers/core/lidar_collision.hpp"

namespace {
double seconds(std::chrono::steady_clock::time_point a, std::chrono::steady_clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t m = v.size() / 2;
  return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}
}  // namespace

int main(int argc, char** argv) {
  const int64_t scans = argc > 1 ? std::atol(argv[1]) : 200000;
  const int64_t imu_n = argc > 2 ? std::atol(argv[2]) : 2000000;
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> range(0.2f, 14.0f);  // some beyond 12 m max: "no return"
  std::normal_distribution<double> noise(0.0, 0.3);

  // 64 pre-generated 360-beam scans (1 deg, full circle), cycled.
  std::vector<std::vector<float>> pool(64, std::vector<float>(360));
  for (auto& s : pool)
    for (float& r : s) r = range(rng);
  badgr_drivers::LidarCollision lidar{badgr_drivers::LidarCollisionConfig()};
  badgr_drivers::LidarScanView v(-M_PI, 2.0 * M_PI / 360.0, 0.05, 12.0, nullptr, 360);
  const int rounds = 5;
  const int64_t per_round = std::max<int64_t>(64, scans / rounds);
  const int64_t per_reference_round = std::max<int64_t>(64, per_round / 4);
  std::vector<double> cached_rates, reference_rates, ratios;
  int64_t hits = 0;
  std::chrono::steady_clock::time_point t0, t1;
  for (int round = 0; round < rounds; ++round) {
    int64_t cached_hits = 0, reference_hits = 0, cached_hits_compared = 0;
    t0 = std::chrono::steady_clock::now();
    for (int64_t i = 0; i < per_round; ++i) {
      v.ranges = pool[i % pool.size()].data();
      cached_hits += lidar.process(v).collision ? 1 : 0;
      if (i + 1 == per_reference_round) cached_hits_compared = cached_hits;
    }
    t1 = std::chrono::steady_clock::now();
    cached_rates.push_back(per_round / seconds(t0, t1));
    t0 = std::chrono::steady_clock::now();
    for (int64_t i = 0; i < per_reference_round; ++i) {
      v.ranges = pool[i % pool.size()].data();
      reference_hits += badgr_drivers::lidarCollisionReference(lidar.config(), v).collision ? 1 : 0;
    }
    t1 = std::chrono::steady_clock::now();
    reference_rates.push_back(per_reference_round / seconds(t0, t1));
    ratios.push_back(cached_rates.back() / reference_rates.back());
    if (cached_hits_compared != reference_hits) {
      std::fprintf(stderr, "LIDAR cached path and reference disagree: %" PRId64 " vs %" PRId64
                   " collisions\n", cached_hits_compared, reference_hits);
      return 1;
    }
    hits += cached_hits;
  }
  const double lidar_rate = median(cached_rates);

  // IMU at 100 Hz with commands and odometry at 10 Hz (as in the simulator).
  badgr_drivers::ImuCollision imu{badgr_drivers::ImuCollisionConfig()};
  badgr_drivers::Bumpiness bump{badgr_drivers::BumpinessConfig()};
  std::vector<Eigen::Vector3d> acc(1024), gyr(1024);
  for (int i = 0; i < 1024; ++i) {
    acc[i] = Eigen::Vector3d(noise(rng), noise(rng), 9.81 + noise(rng));
    gyr[i] = Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
  }
  int64_t events = 0;
  t0 = std::chrono::steady_clock::now();
  for (int64_t i = 0; i < imu_n; ++i) {
    const double t = i * 0.01;
    if (i % 10 == 0) {
      imu.addCommand(t, 1.0);
      imu.addOdometry(t, 1.0);
    }
    imu.addImu(t, acc[i & 1023], gyr[i & 1023]);
    events += imu.result().collision ? 1 : 0;
  }
  t1 = std::chrono::steady_clock::now();
  const double imu_rate = imu_n / seconds(t0, t1);

  t0 = std::chrono::steady_clock::now();
  int64_t bumpy = 0;
  for (int64_t i = 0; i < imu_n; ++i) {
    bump.addSample(i * 0.01, gyr[i & 1023].x(), gyr[i & 1023].y());
    if (i % 5 == 0) bumpy += bump.result().bumpy ? 1 : 0;  // 20 Hz publishing of 100 Hz IMU
  }
  t1 = std::chrono::steady_clock::now();
  const double bump_rate = imu_n / seconds(t0, t1);

  std::printf(
      "{\"lidar_scans_per_s\": %.1f, \"lidar_reference_scans_per_s\": %.1f, \"lidar_speedup\": %.2f, "
      "\"imu_msgs_per_s\": %.1f, \"bumpiness_msgs_per_s\": %.1f, "
      "\"scans\": %" PRId64 ", \"imu_samples\": %" PRId64 ", \"checksum\": %" PRId64 "}\n",
      lidar_rate, median(reference_rates), median(ratios), imu_rate, bump_rate, per_round * rounds, imu_n,
      hits + events + bumpy);
  return 0;
}
