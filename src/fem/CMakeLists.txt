# The fem module (issue 3): structure file, frame elements, assembly of K, M and the DOF map.
quell_module(fem
  SOURCES
    section.cpp
    frame_element.cpp
    point_reference.cpp
    structure_file.cpp
    mesh.cpp
    dof_map.cpp
    rigid_body_modes.cpp
    clique_assembly.cpp
    assembly.cpp
    matrix_market.cpp
    joint_coordinate_model.cpp
    structure_parameter.cpp
    structure_parameter_text.cpp
    pose.cpp
    forward_kinematics.cpp
    prismatic_joint.cpp
    joint_state.cpp
  DEPENDS quell::base
  PRIVATE quell::yaml SuiteSparse::SPQR)
