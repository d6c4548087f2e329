cmake_minimum_required(VERSION 3.10)
project(badgr_drivers)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_package(catkin REQUIRED COMPONENTS
  badgr_msgs
  dynamic_reconfigure
  geometry_msgs
  nav_msgs
  nodelet
  pluginlib
  roscpp
  sensor_msgs
  tf2_ros
)
find_package(Eigen3 REQUIRED)
# pybind11 through CMake's FindPython3, on the interpreter catkin builds for (the venv's, scripts/build).
set(Python3_EXECUTABLE ${PYTHON_EXECUTABLE})
find_package(Python3 REQUIRED COMPONENTS Interpreter Development)
find_package(pybind11 CONFIG REQUIRED)
# The Python package badgr_drivers (src/badgr_drivers: cores.py around the binding below); before the
# dynamic_reconfigure generation, which adds badgr_drivers.cfg to it.
catkin_python_setup()
# The project's warning policy (BADGR_WERROR, badgr_strict_warnings); exported below for the other packages.
include(cmake/badgr_warnings.cmake)

# Live thresholds (same names as the YAML parameters).
generate_dynamic_reconfigure_options(
  cfg/BumpinessLive.cfg
  cfg/ImuCollisionLive.cfg
  cfg/LidarCollisionLive.cfg
)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES ${PROJECT_NAME}_core
  CATKIN_DEPENDS badgr_msgs dynamic_reconfigure geometry_msgs nav_msgs nodelet pluginlib roscpp sensor_msgs tf2_ros
  DEPENDS EIGEN3
  CFG_EXTRAS badgr_warnings.cmake
)

include_directories(include ${catkin_INCLUDE_DIRS})
# ROS, Eigen and generated headers as system headers: their warnings are not ours
# (cmake/badgr_warnings.cmake).
include_directories(SYSTEM ${EIGEN3_INCLUDE_DIRS})
badgr_system_include_directories(${catkin_INCLUDE_DIRS})

# ROS-free core: Eigen and the standard library only.
add_library(${PROJECT_NAME}_core
  src/core/bumpiness.cpp
  src/core/imu_collision.cpp
  src/core/imu_frame.cpp
  src/core/imu_rules.cpp
  src/core/lidar_collision.cpp
  src/core/stamp_guard.cpp
)
# The LIDAR core's per-beam loop vectorises only when sqrt may run on every beam; no flag changes a result
# (IEEE rounding stays; no errno, no trap handlers, no fused multiply-add): the gtest checks bit-identity.
set_source_files_properties(src/core/lidar_collision.cpp PROPERTIES
  COMPILE_OPTIONS "-fno-math-errno;-fno-trapping-math;-ffp-contract=off")

# The cores for Python (badgr_drivers._cores, wrapped by badgr_drivers.cores): one compile unit, no ROS.
# (add_library and pybind11_extension rather than pybind11_add_module: catkin_lint knows the target; no LTO.)
add_library(${PROJECT_NAME}_cores_py MODULE src/python/cores.cpp)
target_include_directories(${PROJECT_NAME}_cores_py SYSTEM PRIVATE ${Python3_INCLUDE_DIRS} ${pybind11_INCLUDE_DIRS})
target_link_libraries(${PROJECT_NAME}_cores_py PRIVATE ${PROJECT_NAME}_core pybind11::module)
pybind11_extension(${PROJECT_NAME}_cores_py)  # no lib prefix, the interpreter's suffix (.cpython-311-...so)
set_target_properties(${PROJECT_NAME}_cores_py PROPERTIES OUTPUT_NAME _cores
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON
  LIBRARY_OUTPUT_DIRECTORY ${CATKIN_DEVEL_PREFIX}/${CATKIN_PACKAGE_PYTHON_DESTINATION})

# Thin ROS shells, shared by the nodelets and the nodes.
add_library(${PROJECT_NAME}_ros
  src/ros/bumpiness_labeller.cpp
  src/ros/imu_collision_detector.cpp
  src/ros/lidar_collision_detector.cpp
)
target_link_libraries(${PROJECT_NAME}_ros ${PROJECT_NAME}_core ${catkin_LIBRARIES})
add_dependencies(${PROJECT_NAME}_ros ${PROJECT_NAME}_gencfg ${catkin_EXPORTED_TARGETS})

add_library(${PROJECT_NAME}_nodelets src/ros/nodelets.cpp)
target_link_libraries(${PROJECT_NAME}_nodelets ${PROJECT_NAME}_ros ${catkin_LIBRARIES})

add_executable(lidar_collision_detector src/ros/lidar_collision_detector_node.cpp)
target_link_libraries(lidar_collision_detector ${PROJECT_NAME}_ros ${catkin_LIBRARIES})
add_executable(imu_collision_detector src/ros/imu_collision_detector_node.cpp)
target_link_libraries(imu_collision_detector ${PROJECT_NAME}_ros ${catkin_LIBRARIES})
add_executable(bumpiness_labeller src/ros/bumpiness_labeller_node.cpp)
target_link_libraries(bumpiness_labeller ${PROJECT_NAME}_ros ${catkin_LIBRARIES})

# Core throughput benchmark (run by bench/detectors.py).
add_executable(detectors_bench bench/detectors_bench.cpp)
target_link_libraries(detectors_bench ${PROJECT_NAME}_core)
# End-to-end latency probe nodelet (loaded into the detectors' manager by bench/detectors.py).
add_library(${PROJECT_NAME}_bench_nodelets bench/latency_probe.cpp)
target_link_libraries(${PROJECT_NAME}_bench_nodelets ${catkin_LIBRARIES})
add_dependencies(${PROJECT_NAME}_bench_nodelets ${catkin_EXPORTED_TARGETS})

badgr_strict_warnings(${PROJECT_NAME}_core ${PROJECT_NAME}_cores_py ${PROJECT_NAME}_ros ${PROJECT_NAME}_nodelets
  lidar_collision_detector imu_collision_detector bumpiness_labeller detectors_bench
  ${PROJECT_NAME}_bench_nodelets)

install(TARGETS ${PROJECT_NAME}_bench_nodelets ${PROJECT_NAME}_core ${PROJECT_NAME}_nodelets ${PROJECT_NAME}_ros
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION}
)
install(TARGETS bumpiness_labeller detectors_bench imu_collision_detector lidar_collision_detector
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION}
)
install(TARGETS ${PROJECT_NAME}_cores_py LIBRARY DESTINATION ${CATKIN_PACKAGE_PYTHON_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY config launch DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(FILES nodelet_plugins.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
catkin_install_python(PROGRAMS scripts/record_test_bags.py scripts/relabel scripts/relabel_supervisor.py scripts/test_bag_driver.py
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION}
)

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_${PROJECT_NAME}_core
    test/gtest/main.cpp
    test/gtest/test_bumpiness.cpp
    test/gtest/test_imu_collision.cpp
    test/gtest/test_imu_frame.cpp
    test/gtest/test_imu_rules.cpp
    test/gtest/test_lidar_collision.cpp
    test/gtest/test_lidar_collision_cached.cpp
    test/gtest/test_stamp_guard.cpp
    test/gtest/test_publish_grid.cpp
  )
  target_link_libraries(test_${PROJECT_NAME}_core ${PROJECT_NAME}_core)
  # The tests' shared fixtures: #include "test/gtest/...".
  target_include_directories(test_${PROJECT_NAME}_core PRIVATE ${PROJECT_SOURCE_DIR})
  badgr_strict_warnings(test_${PROJECT_NAME}_core)

  find_package(rostest REQUIRED)
  find_package(roslaunch REQUIRED)
  roslaunch_add_file_check(launch USE_TEST_DEPENDENCIES)
  add_rostest(test/synthetic_nodelet.test)
  add_rostest(test/synthetic_node.test)
  add_rostest(test/bad_config.test)
  add_rostest(test/relabel.test)
  add_rostest(test/clock_jump.test)
  # Simulator bags replayed on sim time (test/bags, recorded by scripts/record_test_bags.py).
  foreach(t wall_nodelet wall_node wall_jackal urban_nodelet grass_nodelet tall_nodelet thick_nodelet)
    add_rostest(test/bag_${t}.test)
  endforeach()
endif()
