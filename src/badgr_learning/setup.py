# Installs the badgr_learning Python library (src/badgr_learning) through catkin_python_setup.
from setuptools import setup
from catkin_pkg.python_setup import generate_distutils_setup

setup(**generate_distutils_setup(
    packages=['badgr_learning', 'badgr_learning.collector', 'badgr_learning.generate'],
    package_dir={'': 'src'}))
