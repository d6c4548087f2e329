cmake_minimum_required(VERSION 3.10)
project(badgr_sim)
find_package(catkin REQUIRED)
catkin_package()
