# Installs the badgr_drivers Python package (src/badgr_drivers: cores.py around the compiled
# badgr_drivers._cores, beside the generated badgr_drivers.cfg) through catkin_python_setup.
from setuptools import setup
from catkin_pkg.python_setup import generate_distutils_setup

setup(**generate_distutils_setup(packages=['badgr_drivers'], package_dir={'': 'src'}))
