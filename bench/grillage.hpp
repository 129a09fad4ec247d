// The benchmark frames of bench_fem and compare_scipy: a square grillage of m × m nodes 1 m apart
// in the x–y plane, steel tube links meshed into e elements each, clamped at the four corners.
// Two families of about 1e4, 1e5, 1e6 DOFs: the grillage (few nodes, long links: little fill in
// the Cholesky factor) and the lattice (many nodes, 18 elements per link: a 2D mesh of junctions,
// more fill, and a 71 × 71 kinematic problem at 1e6 DOFs).
#pragma once

#include <fmt/format.h>

#include <string>
#include <utility>

namespace quell::bench {

// The grillage's structure file text.
inline std::string grillage_yaml(int m, int elements) {
  std::string nodes, links;
  auto name = [](int i, int j) { return fmt::format("n{}_{}", i, j); };
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < m; ++j) {
      nodes += fmt::format("  {}: [{}, {}, 0]\n", name(i, j), i, j);
      if (i + 1 < m)
        links += fmt::format(
            "  x{}_{}: {{from: {}, to: {}, material: steel, section: pipe, elements: {}}}\n", i, j,
            name(i, j), name(i + 1, j), elements);
      if (j + 1 < m)
        links += fmt::format(
            "  y{}_{}: {{from: {}, to: {}, material: steel, section: pipe, elements: {}}}\n", i, j,
            name(i, j), name(i, j + 1), elements);
    }
  return fmt::format(
      "dimension: 3d\nmaterials: {{steel: {{E: 2.1e11, rho: 7850, nu: 0.3}}}}\n"
      "sections: {{pipe: {{shape: tube, diameter: 0.05, thickness: 0.004}}}}\n"
      "nodes:\n{}links:\n{}supports: {{{}: fixed, {}: fixed, {}: fixed, {}: fixed}}\n",
      nodes, links, name(0, 0), name(0, m - 1), name(m - 1, 0), name(m - 1, m - 1));
}

// (m, elements per link) for about `dofs` DOFs: 6·(m² + 2m(m−1)(e−1)) ≈ 1e4, 1e5 or 1e6.
inline std::pair<int, int> grillage_size(long dofs) {
  if (dofs <= 10000) return {6, 28};
  if (dofs <= 100000) return {11, 76};
  return {21, 198};
}

// (m, 18) for about `dofs` DOFs of the lattice.
inline std::pair<int, int> lattice_size(long dofs) {
  if (dofs <= 10000) return {8, 18};
  if (dofs <= 100000) return {23, 18};
  return {71, 18};
}

}  // namespace quell::bench
