cmake_minimum_required(VERSION 3.10)
project(badgr_learning)

find_package(catkin REQUIRED)
catkin_python_setup()
catkin_package()

# Every executable under nodes/ (export, train, the collector) and scripts/ (helper tools) is installed;
# a glob, so a new one needs no change here.
file(GLOB BADGR_LEARNING_NODES ${CMAKE_CURRENT_SOURCE_DIR}/nodes/* ${CMAKE_CURRENT_SOURCE_DIR}/scripts/*)
if(BADGR_LEARNING_NODES)
  catkin_install_python(PROGRAMS "${BADGR_LEARNING_NODES}"
    DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
endif()

install(DIRECTORY config DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  # Every rostest of the package (export's and the collector's).
  file(GLOB BADGR_LEARNING_ROSTESTS ${CMAKE_CURRENT_SOURCE_DIR}/test/*.test)
  foreach(t ${BADGR_LEARNING_ROSTESTS})
    add_rostest(${t})
  endforeach()
endif()
