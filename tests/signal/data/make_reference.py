#!/usr/bin/python3
"""Writes welch_reference.json (scipy.signal.welch / csd on seeded signals) and
fir1_scipy_reference.json (scipy.signal.firwin: the window method of MATLAB's fir1).

Run with Debian's interpreter (python3-scipy):  /usr/bin/python3 tests/signal/data/make_reference.py
Every case passes SciPy the explicit window array that quell builds for the same options
(symmetric as MATLAB's hamming(n), or periodic as get_window's default), so the comparison is
of the spectra, not of window conventions. Floats are written by json (repr: round-trip exact).
"""
import json
import os

import numpy as np
import scipy.signal as sig

HERE = os.path.dirname(os.path.abspath(__file__))
NAMES = {"hamming": "hamming", "hann": "hann", "rect": "boxcar", "blackman": "blackman"}


def window(name, n, symmetric):
    return sig.get_window(NAMES[name], n, fftbins=not symmetric)


def signals():
    rng = np.random.default_rng(20261213)
    n = 2000
    fs = 100.0
    t = np.arange(n) / fs
    noise = rng.standard_normal((n, 2))
    # column 0: coloured (AR(1)) noise + a 12.5 Hz sine + an offset; column 1: white noise + a
    # 30 Hz sine. No filter zero on the unit circle: the spectra span a few decades only, so an
    # entry-by-entry relative comparison measures the method, not FFT rounding at bins 1e-11
    # below the peak.
    x0 = sig.lfilter([1.0], [1.0, -0.6], noise[:, 0]) + np.sin(2 * np.pi * 12.5 * t) + 0.7
    x1 = noise[:, 1] + 0.5 * np.cos(2 * np.pi * 30.0 * t + 0.3)
    # y: a lightly damped resonance driven by x0, plus measurement noise
    bd, ad = sig.cheby1(2, 1.0, [0.15, 0.25], btype="bandpass")
    y = sig.lfilter(bd, ad, x0) + 0.05 * rng.standard_normal(n)
    return fs, np.column_stack([x0, x1]), y


# name, window, symmetric, nperseg, noverlap, nfft, detrend, onesided
CASES = [
    ("matlab_defaults", "hamming", True, 2 * 2000 // 9, 2 * 2000 // 9 // 2, 512, "none", True),
    ("hann_periodic_twosided_odd_nfft", "hann", False, 256, 100, 301, "constant", False),
    ("blackman_periodic_no_overlap", "blackman", False, 200, 0, 200, "constant", True),
    ("rect_zero_padded", "rect", True, 128, 64, 512, "none", True),
    ("hamming_odd_nfft_onesided", "hamming", False, 250, 125, 255, "constant", True),
    ("hann_twosided_even", "hann", True, 300, 150, 300, "none", False),
    ("hamming_linear_detrend", "hamming", True, 400, 300, 512, "linear", True),
]


def options(case):
    name, win, symmetric, nperseg, noverlap, nfft, detrend, onesided = case
    return {"name": name, "window": win, "symmetric": symmetric, "nperseg": nperseg,
            "noverlap": noverlap, "nfft": nfft, "detrend": detrend, "onesided": onesided}


def scipy_kwargs(case, fs):
    _, win, symmetric, nperseg, noverlap, nfft, detrend, onesided = case
    return dict(fs=fs, window=window(win, nperseg, symmetric), nperseg=nperseg, noverlap=noverlap,
                nfft=nfft, detrend=False if detrend == "none" else detrend,
                return_onesided=onesided, scaling="density")


def bin_order(f, fs):
    # SciPy's two-sided frequencies are fftfreq's (negative half as f - fs): same bins, [0, fs)
    return np.where(f < 0, f + fs, f)


# name, order (even where the last band passes, as fir1 increments), cutoffs, type, window, scale
FIR_CASES = [
    ("low", 20, [0.3], "low", "hamming", True),
    ("high", 22, [0.4], "high", "hamming", True),
    ("high_hann", 30, [0.25], "high", "hann", True),
    ("bandpass_blackman", 40, [0.2, 0.5], "bandpass", "blackman", True),
    ("stop_rect", 32, [0.3, 0.6], "stop", "rect", True),
    ("dc0_multiband", 48, [0.2, 0.4, 0.6, 0.8], "dc-0", "hamming", True),
    ("dc1_multiband", 36, [0.25, 0.5, 0.75], "dc-1", "hamming", True),
    ("low_odd_order", 15, [0.45], "low", "hamming", True),
    ("low_noscale", 10, [0.5], "low", "hamming", False),
    ("bandpass_odd", 25, [0.3, 0.7], "bandpass", "hamming", True),
]
PASS_ZERO = {"low": True, "high": False, "bandpass": False, "stop": True, "dc-0": False,
             "dc-1": True}


def fir_reference():
    cases = []
    for name, order, cutoff, ftype, win, scale in FIR_CASES:
        b = sig.firwin(order + 1, cutoff, window=NAMES[win], pass_zero=PASS_ZERO[ftype],
                       scale=scale)
        cases.append({"name": name, "order": order, "cutoff": cutoff, "type": ftype,
                      "window": win, "scale": scale, "b": b.tolist()})
    with open(os.path.join(HERE, "fir1_scipy_reference.json"), "w") as f:
        json.dump({"fir1": cases}, f)
        f.write("\n")


def main():
    fir_reference()
    fs, x, y = signals()
    out = {"fs": fs, "x0": x[:, 0].tolist(), "x1": x[:, 1].tolist(), "y": y.tolist(), "cases": []}
    for case in CASES:
        kw = scipy_kwargs(case, fs)
        f, pxx = sig.welch(x, axis=0, **kw)
        _, pxy = sig.csd(x[:, 0], y, **kw)
        _, pyy = sig.welch(y, **kw)
        entry = options(case)
        entry.update({"f": bin_order(f, fs).tolist(), "psd0": pxx[:, 0].tolist(),
                      "psd1": pxx[:, 1].tolist(), "psd_y": pyy.tolist(),
                      "pxy_re": pxy.real.tolist(), "pxy_im": pxy.imag.tolist()})
        out["cases"].append(entry)
    with open(os.path.join(HERE, "welch_reference.json"), "w") as f:
        json.dump(out, f)
        f.write("\n")


if __name__ == "__main__":
    main()
