# Unit tests of the modal module.
quell_test(test_modal SOURCES test_cantilever.cpp test_two_link.cpp test_frame3d.cpp
           test_modal_model.cpp test_joints_masses.cpp
           test_modal_import.cpp test_plant_spec.cpp test_cholmod_factor.cpp
           test_modal_state_space.cpp test_second_order_model.cpp test_modal_assurance.cpp
           test_four_bar.cpp
           DEPENDS quell::modal quell::io quell_test_support)
quell_test(test_joint_coordinate SOURCES ../fem/test_joint_coordinate.cpp
           DEPENDS quell::modal quell_test_support)
# Mode tracking across poses by MAC (issue 20).
quell_test(test_mode_tracking SOURCES test_mode_tracking.cpp DEPENDS quell::modal quell_test_support)
# Mode kinds by part: the 5-DOF arm's ball screw modes (issue 20).
quell_test(test_mode_parts SOURCES test_mode_parts.cpp DEPENDS quell::modal)
# quell's own 5-DOF arm predicting thesis Appendix J.3 without refitting (issue 20).
quell_test(test_five_dof_arm_prediction SOURCES test_five_dof_arm_prediction.cpp
           test_five_dof_arm_yaw.cpp
           DEPENDS quell::modal quell_test_support)
