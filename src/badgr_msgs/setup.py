# Installs the badgr_msgs Python helpers (src/badgr_msgs, beside the generated msg/srv modules) through
# catkin_python_setup, as sensor_msgs does for point_cloud2.
from setuptools import setup
from catkin_pkg.python_setup import generate_distutils_setup

setup(**generate_distutils_setup(packages=['badgr_msgs'], package_dir={'': 'src'}))
