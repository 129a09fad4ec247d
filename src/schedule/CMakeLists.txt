# The schedule module (issue 21): gain-scheduled controllers over pose variables — modal plants
# on one consistent modal basis across poses, LQG point designs, the interpolated controller and
# its frozen-pose stability.
quell_module(schedule
  SOURCES
    schedule_grid.cpp
    aligned_modal_plants.cpp
    grid_interpolation.cpp
    scheduled_controller.cpp
    schedule_lqg.cpp
    frozen_pose_stability.cpp
    frozen_disk_margins.cpp
    moving_loop.cpp
    schedule_file.cpp
    discrete_schedule.cpp
  DEPENDS quell::modal quell::control
  PRIVATE quell::io)
