# Planner override of the paved_v rostests: the released code's goal term (badgr_planner README, "The goal term")
goal_angle_form: sigmoid
