# The project's warning policy for its own C++ targets (one place for every catkin package).
# badgr_drivers includes this file itself and exports it (catkin_package CFG_EXTRAS), so any package that
# finds badgr_drivers through catkin gets the same two functions:
#
#   badgr_system_include_directories(<dir>...)
#                                        after a plain include_directories(include ${catkin_INCLUDE_DIRS}):
#                                        marks every directory that is not the project's own (not in this
#                                        package or the workspace's source tree: ROS, OpenCV, generated
#                                        message and dynamic_reconfigure headers) as a system directory, so
#                                        GCC searches it with -isystem and third-party warnings never fail
#                                        the build (a directory named both ways is a system one)
#   badgr_strict_warnings(<target>...)   BADGR_WARNING_FLAGS (below) and, while BADGR_WERROR is ON (the
#                                        default), -Werror
#
# Checked but left out: -Wconversion (the nodes and libraries are clean; the tests' double literals in
# float Eigen matrices and the benches' int64 -> double timings are not), -Wsign-conversion (Eigen/std
# index mixing), -Wdouble-promotion (float message fields used in double arithmetic on purpose).
#
# Users on another compiler or with newer dependency headers can build with -DBADGR_WERROR=OFF (a cached
# option: -DBADGR_WERROR=ON turns it back on).
#
# One option for every BADGR package on purpose (catkin_lint wants a per-package name).
#catkin_lint: ignore_once global_var_collision
option(BADGR_WERROR "Treat warnings in the BADGR packages' own C++ code as errors" ON)

set(BADGR_WARNING_FLAGS -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Woverloaded-virtual
  -Wold-style-cast -Wcast-qual -Wmissing-declarations -Wredundant-decls -Wformat=2)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  list(APPEND BADGR_WARNING_FLAGS -Wduplicated-cond -Wlogical-op)  # GCC only; clang would reject them
endif()

function(badgr_system_include_directories)
  foreach(dir ${ARGN})
    get_filename_component(abs "${dir}" ABSOLUTE)
    string(FIND "${abs}/" "${PROJECT_SOURCE_DIR}/" in_package)
    string(FIND "${abs}/" "${CMAKE_SOURCE_DIR}/" in_workspace)
    if(NOT in_package EQUAL 0 AND NOT in_workspace EQUAL 0)
      include_directories(SYSTEM "${abs}")
    endif()
  endforeach()
  # dynamic_reconfigure adds the devel include folder (its generated *Config.h) with a plain -I.
  if(CATKIN_DEVEL_PREFIX)
    include_directories(SYSTEM "${CATKIN_DEVEL_PREFIX}/include")
  endif()
endfunction()

function(badgr_strict_warnings)
  foreach(target ${ARGN})
    target_compile_options(${target} PRIVATE ${BADGR_WARNING_FLAGS})
    if(BADGR_WERROR)
      target_compile_options(${target} PRIVATE -Werror)
    endif()
  endforeach()
endfunction()
