# The schedule module (issue 21): gain-scheduled controllers over a pose variable — modal plants
# on one consistent modal basis across poses, LQG point designs, the interpolated controller and
# its frozen-pose stability.
quell_module(schedule
  SOURCES
    aligned_modal_plants.cpp
    grid_interpolation.cpp
    scheduled_controller.cpp
    schedule_lqg.cpp
    frozen_pose_stability.cpp
    moving_loop.cpp
  DEPENDS quell::modal quell::control)
