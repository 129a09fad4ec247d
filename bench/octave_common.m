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
