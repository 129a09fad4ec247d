% Writes fir1_octave_reference.json: Octave signal's fir1 for every band type, and filter /
% filtfilt on a deterministic test signal.
% Run: cd tests/signal/data && octave --no-gui --norc -q make_fir1_reference.m   (octave-signal)
pkg load signal

function s = vec(v)
  s = ["[" strjoin(arrayfun(@(x) sprintf("%.17g", x), v(:)', "UniformOutput", false), ",") "]"];
end

% name, order, cutoffs, type, window ('' = fir1's default hamming(n+1)), scale
cases = {
  "low",             20,   0.3,                 "low",      "",         "scale";
  "high_odd_order",  21,   0.4,                 "high",     "",         "scale";
  "high_hann",       30,   0.25,                "high",     "hann",     "scale";
  "bandpass_blackman", 40, [0.2 0.5],           "bandpass", "blackman", "scale";
  "stop_rect",       32,   [0.3 0.6],           "stop",     "boxcar",   "scale";
  "dc0_multiband",   48,   [0.2 0.4 0.6 0.8],   "dc-0",     "",         "scale";
  "dc1_multiband",   36,   [0.25 0.5 0.75],     "dc-1",     "",         "scale";
  "low_odd_order",   15,   0.45,                "low",      "",         "scale";
  "low_noscale",     10,   0.5,                 "low",      "",         "noscale";
  "bandpass_odd",    25,   [0.3 0.7],           "bandpass", "",         "scale";
  "low_long",        1500, 0.1,                 "low",      "",         "scale";
};
out = fopen("fir1_octave_reference.json", "w");
fprintf(out, "{\"fir1\": [\n");
for k = 1:rows(cases)
  [name, n, w, type, win, scale] = cases{k, :};
  if isempty(win)
    b = fir1(n, w, type, scale);
  else
    b = fir1(n, w, type, feval(win, n + 1), scale);
  end
  fprintf(out, "{\"name\": \"%s\", \"order\": %d, \"cutoff\": %s, \"type\": \"%s\", ", name, n, vec(w), type);
  fprintf(out, "\"window\": \"%s\", \"scale\": %s, \"b\": %s}", win, merge(strcmp(scale, "scale"), "true", "false"), vec(b));
  if k < rows(cases), fprintf(out, ",\n"); end
end
% The test signal: two sines and a deterministic sawtooth-like perturbation.
t = (0:399)' / 100;
x = sin(2*pi*1.5*t) + 0.5*sin(2*pi*20*t + 0.3) + 0.1*mod(7*(0:399)', 13) / 13;
[bi, ai] = butter(4, 0.2);
bf = fir1(30, 0.25);
zi = [0.1; -0.2; 0.3; 0.05];
[yf, zf] = filter(bi, ai, x, zi);
fprintf(out, "\n],\n\"x\": %s,\n", vec(x));
fprintf(out, "\"iir_b\": %s, \"iir_a\": %s, \"fir_b\": %s,\n", vec(bi), vec(ai), vec(bf));
fprintf(out, "\"filter_zi\": %s, \"filter_y\": %s, \"filter_zf\": %s,\n", vec(zi), vec(yf), vec(zf));
fprintf(out, "\"filtfilt_iir\": %s,\n", vec(filtfilt(bi, ai, x)));
fprintf(out, "\"filtfilt_fir\": %s\n}\n", vec(filtfilt(bf, 1, x)));
fclose(out);
