quell_module(analysis
  SOURCES
    poles.cpp
    dcgain.cpp
    freqresp.cpp
    bode.cpp
    sigma.cpp
    modal_frequency_response.cpp
    gram.cpp
    modal_lyapunov.cpp
    modal_solve.cpp
    norm_h2.cpp
    norm_hinf.cpp
    modal_hinf_norm.cpp
    delay_margin.cpp
  DEPENDS quell::lti)
