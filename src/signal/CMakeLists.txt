# The signal module (issues 4, 6): RMS, the normalized RMS difference of thesis eq. 3-47, FFT
# (FFTW, private), windows, Welch spectra, spectrum peaks, FIR design and filtering.
quell_module(signal
  SOURCES
    rms.cpp
    fft_plan.cpp
    fft.cpp
    window.cpp
    welch.cpp
    spectrum_peaks.cpp
    fir1.cpp
    fir_frequency_sampling.cpp
    filter.cpp
    filtfilt.cpp
    detrend.cpp
    decimate.cpp
    find_clipping.cpp
    find_outliers.cpp
  DEPENDS quell::base
  PRIVATE quell_fftw3)
