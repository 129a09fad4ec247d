# Unit tests of the fem module.
quell_test(test_fem SOURCES test_structure_file.cpp test_frame_element.cpp test_dof_map.cpp
           test_matrix_market.cpp test_rigid_body_modes.cpp test_assembly.cpp
           DEPENDS quell::fem)
quell_test(test_structure_parameter SOURCES test_structure_parameter.cpp
           DEPENDS quell::fem quell_test_support)
# Joint variables, poses and forward kinematics (issue 20).
quell_test(test_pose SOURCES test_forward_kinematics.cpp DEPENDS quell::fem quell_test_support)
# The prismatic (telescopic) joint (issue 20).
quell_test(test_prismatic_joint SOURCES test_prismatic_joint.cpp DEPENDS quell::fem)
