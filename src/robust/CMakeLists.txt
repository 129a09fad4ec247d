quell_module(robust
  SOURCES
    block_structure.cpp
    mu_scaled_bound.cpp
    mu_upper_bound_dg.cpp
    mu_lower_bound_power.cpp
    mussv.cpp
    mussv_frequency.cpp
    uncertain_parameter.cpp
    upper_lft.cpp
    uncertain_second_order.cpp
    usample.cpp
    robstab.cpp
    skewed_mu_gain.cpp
    worst_parameters.cpp
    wcgain.cpp
    musyn.cpp
    musyn_frequencies.cpp
    monte_carlo.cpp
    affine_parameter_text.cpp
    delay_cover.cpp
    add_loop_delay.cpp
    equivalent_delay.cpp
    destabilizing_values.cpp
    worst_delays.cpp
    mu_interval_bound.cpp
  DEPENDS quell::analysis quell::control
  PRIVATE Boost::headers)
