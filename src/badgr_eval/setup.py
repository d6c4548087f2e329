# Installs the badgr_eval Python library (src/badgr_eval) through catkin_python_setup.
from setuptools import setup
from catkin_pkg.python_setup import generate_distutils_setup

setup(**generate_distutils_setup(packages=['badgr_eval', 'badgr_eval.improve'], package_dir={'': 'src'}))
