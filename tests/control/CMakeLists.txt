quell_test(test_control
  SOURCES
    test_lqr.cpp
    test_lqe.cpp
    test_lqg.cpp
    test_cantilever_lqr.cpp
    test_makeweight.cpp
    test_augw.cpp
    test_hinfsyn.cpp
    test_hinfsyn_discrete.cpp
    test_h2syn.cpp
    test_controller_reduction.cpp
    test_two_link_hinf.cpp
    test_five_dof_hinf.cpp
    test_place.cpp
    test_pbh_scaling.cpp
  DEPENDS quell::control quell::modal quell::reduction quell::simulation
          quell_test_support)
# quell::noisy_plant on its own (issue 17), a small binary beside test_control.
quell_test(test_noisy_plant SOURCES test_noisy_plant.cpp DEPENDS quell::control quell::analysis)
# The option texts of quell place (--poles) and augw/mixsyn (--ws, --wu, --wt), a small binary.
quell_test(test_control_text SOURCES test_pole_list.cpp test_weight_text.cpp
           DEPENDS quell::control)
