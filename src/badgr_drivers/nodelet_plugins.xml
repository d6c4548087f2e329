<class_libraries>
  <library path="lib/libbadgr_drivers_nodelets">
    <class name="badgr_drivers/LidarCollisionDetector" type="badgr_drivers::LidarCollisionDetectorNodelet"
           base_class_type="nodelet::Nodelet">
      <description>LIDAR collision detector: scan -> events/collision (one Collision per scan).</description>
    </class>
    <class name="badgr_drivers/ImuCollisionDetector" type="badgr_drivers::ImuCollisionDetectorNodelet"
           base_class_type="nodelet::Nodelet">
      <description>IMU impact / stuck / flip detector: imu/data, odometry/filtered, cmd_vel -> events/collision.</description>
    </class>
    <class name="badgr_drivers/BumpinessLabeller" type="badgr_drivers::BumpinessLabellerNodelet"
           base_class_type="nodelet::Nodelet">
      <description>IMU bumpiness labeller: imu/data -> events/bumpiness.</description>
    </class>
  </library>
  <library path="lib/libbadgr_drivers_bench_nodelets">
    <class name="badgr_drivers/LatencyProbe" type="badgr_drivers::LatencyProbe" base_class_type="nodelet::Nodelet">
      <description>Benchmark only (bench/detectors.py): publishes stamped inputs, measures events/* latency.</description>
    </class>
  </library>
</class_libraries>
