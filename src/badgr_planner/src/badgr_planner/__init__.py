"""BADGR planner: Python reference of the C++ MPPI planner (torch eager) and model export helpers."""
