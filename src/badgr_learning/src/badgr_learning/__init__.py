"""BADGR learning: bag -> dataset export, the predictive model, training and TorchScript export.

Nothing in this library imports rospy; the executables under nodes/ are thin wrappers.
"""

__version__ = '0.1.0'
