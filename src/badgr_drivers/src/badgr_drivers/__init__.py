"""badgr_drivers for Python: the detectors' C++ cores (badgr_drivers.cores) and the live-threshold configs
that dynamic_reconfigure generates (badgr_drivers.cfg)."""
