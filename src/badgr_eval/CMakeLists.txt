cmake_minimum_required(VERSION 3.10)
project(badgr_eval)

find_package(catkin REQUIRED)
catkin_python_setup()
catkin_package()

# The Python command-line tools (run, summary, pairs, improve) and the plan_image node; a glob, so a new
# one needs no change.
file(GLOB BADGR_EVAL_NODES ${CMAKE_CURRENT_SOURCE_DIR}/nodes/*)
catkin_install_python(PROGRAMS "${BADGR_EVAL_NODES}" DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
# scripts/experiments, self_improvement and general_model are bash (catkin_install_python's devel wrapper would
# run them with Python); demo.py (make demo) and ess.py (the planner's effective sample size) are Python.
install(PROGRAMS scripts/experiments scripts/general_model scripts/self_improvement DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(FILES scripts/publish_results.sh DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})  # sourced by all three
catkin_install_python(PROGRAMS scripts/demo.py scripts/ess.py DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

install(DIRECTORY experiments DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(DIRECTORY launch loops DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  find_package(roslaunch REQUIRED)
  roslaunch_add_file_check(launch USE_TEST_DEPENDENCIES)
  # plan_image against synthetic image, CameraInfo and Plan messages
  add_rostest(test/plan_image.test)
endif()
