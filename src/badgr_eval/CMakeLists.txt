cmake_minimum_required(VERSION 3.10)
project(badgr_eval)

find_package(catkin REQUIRED)
catkin_python_setup()
catkin_package()

# The Python command-line tools (run, summary, pairs); a glob, so a new one needs no change.
file(GLOB BADGR_EVAL_NODES ${CMAKE_CURRENT_SOURCE_DIR}/nodes/*)
catkin_install_python(PROGRAMS "${BADGR_EVAL_NODES}" DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
# scripts/experiments is bash (catkin_install_python's devel wrapper would run it with Python).
install(PROGRAMS scripts/experiments DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

install(DIRECTORY experiments DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
