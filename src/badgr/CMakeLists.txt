cmake_minimum_required(VERSION 3.10)
project(badgr)

find_package(catkin REQUIRED)
catkin_package()

# The user-facing launch files live in src/badgr/launch; the repository's top-level launch/ is a symlink
# to it, so `roslaunch badgr <name>.launch` finds them and users find them at the top of the tree.
# (The real folder sits inside the package because roslaunch-check resolves a file's package from its
# real path.)
install(DIRECTORY launch/ DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION}/launch)
install(DIRECTORY rviz DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
# collect_many runs collect.launch (many worlds, resumable): it lives beside the launch file it runs, so no
# package below the bringup launches the bringup.
catkin_install_python(PROGRAMS scripts/collect_many DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  find_package(roslaunch REQUIRED)
  # Parse every launch file of the stack.
  file(GLOB BADGR_LAUNCH_FILES ${CMAKE_CURRENT_SOURCE_DIR}/launch/*.launch)
  foreach(f ${BADGR_LAUNCH_FILES})
    roslaunch_add_file_check(${f} USE_TEST_DEPENDENCIES)
  endforeach()
  add_rostest(test/bringup.test)
  # collect.launch run as a user runs it, on its own master (test/nodes/collect_*_check.py): end to end in
  # the wall world, and the recorder killed mid-run. collect_many's own tests: test/python (scripts/test).
  add_rostest(test/collect_sim.test)
  add_rostest(test/collect_fault.test)
  # Integration on top: the simulator's topics through sim.launch, and the closed loop (navigate.launch) of
  # each policy in the simulator (learned/: the learned policy with badgr_planner's shipped default model)
  file(GLOB BADGR_SIM_ROSTESTS ${CMAKE_CURRENT_SOURCE_DIR}/test/sim_*.test
       ${CMAKE_CURRENT_SOURCE_DIR}/test/learned/*.test)
  foreach(t ${BADGR_SIM_ROSTESTS})
    add_rostest(${t})
  endforeach()
endif()
