<library path="lib/libbadgr_planner_nodelet">
  <class name="badgr_planner/PlannerNodelet" type="badgr_planner::PlannerNodelet" base_class_type="nodelet::Nodelet">
    <description>BADGR MPPI planner (learned, LIDAR or naive policy): GPS goal in, cmd_vel out.</description>
  </class>
</library>
