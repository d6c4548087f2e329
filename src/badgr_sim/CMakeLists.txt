cmake_minimum_required(VERSION 3.10)
project(badgr_sim)

find_package(catkin REQUIRED)
catkin_python_setup()
catkin_package()

catkin_install_python(PROGRAMS nodes/sim_node nodes/render_world
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY config launch worlds DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  find_package(roslaunch REQUIRED)
  roslaunch_add_file_check(launch/sim.launch USE_TEST_DEPENDENCIES)
  add_rostest(test/sim_world_path.test)
  add_rostest(test/sim_fisheye_camera.test)
endif()
