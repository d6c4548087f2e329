cmake_minimum_required(VERSION 3.10)
project(badgr_planner)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_package(catkin REQUIRED COMPONENTS
  badgr_drivers
  badgr_msgs
  cv_bridge
  dynamic_reconfigure
  geometry_msgs
  nav_msgs
  nodelet
  roscpp
  sensor_msgs
  visualization_msgs
)
find_package(Eigen3 REQUIRED)
find_package(Boost REQUIRED)

# GeographicLib (Debian: libgeographiclib-dev); its library is libGeographicLib (older: libGeographic).
find_path(GEOGRAPHICLIB_INCLUDE_DIR GeographicLib/LocalCartesian.hpp)
find_library(GEOGRAPHICLIB_LIBRARY NAMES GeographicLib Geographic)
if(NOT GEOGRAPHICLIB_INCLUDE_DIR OR NOT GEOGRAPHICLIB_LIBRARY)
  message(FATAL_ERROR "GeographicLib not found: install libgeographiclib-dev")
endif()

# LibTorch from the venv's torch wheel.
execute_process(
  COMMAND ${PYTHON_EXECUTABLE} -c "import torch; print(torch.utils.cmake_prefix_path)"
  OUTPUT_VARIABLE TORCH_CMAKE_PREFIX OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE TORCH_FOUND_RC)
if(NOT TORCH_FOUND_RC EQUAL 0)
  message(FATAL_ERROR "cannot import torch with ${PYTHON_EXECUTABLE}: activate the venv (source scripts/env.sh)")
endif()
set(Torch_DIR "${TORCH_CMAKE_PREFIX}/Torch")
find_package(Torch REQUIRED)
# at::parallel_for is inline OpenMP in the wheel's ATen (its backend): the operator library compiles with it.
# At run time the process has one libgomp.so.1, the one torch loaded first.
find_package(OpenMP REQUIRED)

catkin_python_setup()

generate_dynamic_reconfigure_options(cfg/Planner.cfg)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES ${PROJECT_NAME}_core ${PROJECT_NAME}_ros ${PROJECT_NAME}_torch ${PROJECT_NAME}_ops
  CATKIN_DEPENDS badgr_drivers badgr_msgs cv_bridge dynamic_reconfigure geometry_msgs nav_msgs nodelet roscpp sensor_msgs
    visualization_msgs
  DEPENDS EIGEN3
)

set(CMAKE_INSTALL_RPATH_USE_LINK_PATH TRUE)

include_directories(include ${catkin_INCLUDE_DIRS})
# Third-party headers as system headers, so their warnings never fail our -Werror build: Eigen, Boost,
# GeographicLib here; ROS, OpenCV and generated headers by badgr_system_include_directories (from
# badgr_drivers' cmake/badgr_warnings.cmake, like badgr_strict_warnings); LibTorch's come with its
# imported targets, which CMake always includes as system headers.
include_directories(SYSTEM ${EIGEN3_INCLUDE_DIRS} ${Boost_INCLUDE_DIRS} ${GEOGRAPHICLIB_INCLUDE_DIR})
badgr_system_include_directories(${catkin_INCLUDE_DIRS})

# ROS-free core: optimizer, critics, LIDAR model + recovery, naive policy, geodesy, watchdog, rate monitor,
# lockstep gate, model metadata, the planner settings.
add_library(${PROJECT_NAME}_core
  src/core/critics.cpp
  src/core/geodesy.cpp
  src/core/lidar_model.cpp
  src/core/lockstep_gate.cpp
  src/core/model_metadata.cpp
  src/core/mppi_planner.cpp
  src/core/optimizer.cpp
  src/core/planner_settings.cpp
  src/core/precision.cpp
  src/core/rate_monitor.cpp
  src/core/recovery.cpp
  src/core/watchdog.cpp
)
target_link_libraries(${PROJECT_NAME}_core ${GEOGRAPHICLIB_LIBRARY})

# The planner's TorchScript operators (badgr::action_lstm, what model.pt's PlanningModule calls): a shared
# library registered when it loads; linked by the planner, loaded from Python by torch.ops.load_library
# (badgr_learning.planning_module.load_ops). ATen headers only, no torch/script.h.
add_library(${PROJECT_NAME}_ops SHARED src/core/action_lstm_op.cpp)
target_link_libraries(${PROJECT_NAME}_ops ${TORCH_LIBRARIES} OpenMP::OpenMP_CXX)

# The learned model: the only translation unit that includes torch/script.h.
add_library(${PROJECT_NAME}_torch src/core/torch_model.cpp)
target_link_libraries(${PROJECT_NAME}_torch ${PROJECT_NAME}_core ${PROJECT_NAME}_ops ${TORCH_LIBRARIES})

# ROS class, nodelet and node.
add_library(${PROJECT_NAME}_ros src/ros/conversions.cpp src/ros/planner_ros.cpp)
add_dependencies(${PROJECT_NAME}_ros ${catkin_EXPORTED_TARGETS} ${PROJECT_NAME}_gencfg)
target_link_libraries(${PROJECT_NAME}_ros ${PROJECT_NAME}_torch ${PROJECT_NAME}_core ${catkin_LIBRARIES} ${TORCH_LIBRARIES})

add_library(${PROJECT_NAME}_nodelet src/ros/nodelet.cpp)
target_link_libraries(${PROJECT_NAME}_nodelet ${PROJECT_NAME}_ros ${catkin_LIBRARIES})

add_executable(planner_node src/ros/node.cpp)
target_link_libraries(planner_node ${PROJECT_NAME}_ros ${catkin_LIBRARIES})

# Tools: the latency bench (bench/planner.py) and the file-driven step the Python reference is checked on.
add_executable(${PROJECT_NAME}_bench src/tools/bench_main.cpp)
target_link_libraries(${PROJECT_NAME}_bench ${PROJECT_NAME}_torch ${PROJECT_NAME}_core)
add_executable(${PROJECT_NAME}_replay src/tools/replay_main.cpp)
target_link_libraries(${PROJECT_NAME}_replay ${PROJECT_NAME}_torch ${PROJECT_NAME}_core)
add_executable(${PROJECT_NAME}_agreement src/tools/agreement_main.cpp)
target_link_libraries(${PROJECT_NAME}_agreement ${PROJECT_NAME}_torch ${PROJECT_NAME}_core)

badgr_strict_warnings(${PROJECT_NAME}_core ${PROJECT_NAME}_ops ${PROJECT_NAME}_torch ${PROJECT_NAME}_ros ${PROJECT_NAME}_nodelet
  planner_node ${PROJECT_NAME}_bench ${PROJECT_NAME}_replay ${PROJECT_NAME}_agreement)

install(TARGETS ${PROJECT_NAME}_core ${PROJECT_NAME}_nodelet ${PROJECT_NAME}_ops ${PROJECT_NAME}_ros
  ${PROJECT_NAME}_torch
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_GLOBAL_BIN_DESTINATION})
install(TARGETS ${PROJECT_NAME}_agreement ${PROJECT_NAME}_bench ${PROJECT_NAME}_replay planner_node
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
catkin_install_python(PROGRAMS scripts/planner_inputs DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(FILES nodelet_plugins.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(DIRECTORY config launch models DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  find_package(roslaunch REQUIRED)
  roslaunch_add_file_check(launch/planner.launch USE_TEST_DEPENDENCIES)
  catkin_add_gtest(test_planner_core
    test/test_optimizer.cpp
    test/test_critics.cpp
    test/test_geodesy.cpp
    test/test_watchdog.cpp
    test/test_lidar_model.cpp
    test/test_lockstep_gate.cpp
    test/test_metadata.cpp
    test/test_planner_settings.cpp
    test/test_recovery.cpp
    test/test_precision.cpp
    test/test_rate_monitor.cpp
  )
  target_link_libraries(test_planner_core ${PROJECT_NAME}_core gtest_main)
  badgr_strict_warnings(test_planner_core)
  # The planner on its own (synthetic inputs, refusals); the closed-loop tests in the simulator live in the
  # bringup package (src/badgr/test), which sits above the planner and the sim.
  file(GLOB BADGR_PLANNER_ROSTESTS ${CMAKE_CURRENT_SOURCE_DIR}/test/*.test)
  foreach(t ${BADGR_PLANNER_ROSTESTS})
    add_rostest(${t} DEPENDENCIES ${PROJECT_NAME}_nodelet planner_node)
  endforeach()
endif()
