% Helpers shared by the Octave side of the comparison scripts (bench/compare_octave*.sh), which
% `source` this file. The leading statement makes it a script file that defines functions.
1;
function save_model(file, sys)
  [A, B, C, D] = ssdata(sys);
  save("-mat7-binary", file, "A", "B", "C", "D");
end
function s = median_time(f, repeats)
  times = zeros(1, repeats);
  for r = 1:repeats
    tic; result = f(); times(r) = toc;  % one output: no plot
  end
  s = median(times);
end
% A modal model (thesis eq. 3-33): mode i at w(i) rad/s with damping zeta(i), inputs on the
% velocity states and outputs on the positions, entries from randn (seed it first).
function sys = modal_model(w, zeta, m, p)
  modes = numel(w);
  A = zeros(2 * modes); B = zeros(2 * modes, m); C = zeros(p, 2 * modes);
  for i = 1:modes
    k = 2 * i - 1;
    A(k:k+1, k:k+1) = [0 1; -w(i)^2, -2 * zeta(i) * w(i)];
    B(k + 1, :) = randn(1, m);
    C(:, k) = randn(p, 1);
  end
  sys = ss(A, B, C, zeros(p, m));
end
% modes frequencies log-uniform in [wmin, wmax] rad/s (seeded by rand), ascending.
function w = log_uniform(modes, wmin, wmax)
  w = sort(wmin * (wmax / wmin) .^ rand(1, modes));
end
% The mildly damped benchmark model: modes log-spaced from 50 to 5e4 rad/s, ζ = 5e-5 + 0.02·U(0, 1).
function sys = mild_model(modes, m, p)
  sys = modal_model(logspace(log10(50), log10(5e4), modes), 5e-5 + 0.02 * rand(1, modes), m, p);
end
