// The quell side of bench/compare_scipy.sh: assembles the benchmark grillage (or, with --lattice,
// the lattice) of about N DOFs, writes K.mtx and M.mtx (so SciPy solves exactly the same
// problem), and times the lowest 30 modes (sparse shift-invert Lanczos, σ = −1). Prints one JSON
// object (the assembly time too, outside the comparison).
// Usage: compare_scipy N OUTDIR [--lattice]
#include <fmt/core.h>

#include <chrono>
#include <fstream>
#include <string>

#include "grillage.hpp"
#include "quell/base/heap.hpp"
#include "quell/fem/fe_model.hpp"
#include "quell/fem/matrix_market.hpp"
#include "quell/fem/structure.hpp"
#include "quell/modal/modal_analysis.hpp"

int main(int argc, char** argv) {
  quell::keep_freed_memory();
  const bool lattice = argc == 4 && std::string(argv[3]) == "--lattice";
  if (argc != 3 && !lattice) {
    fmt::print(stderr, "usage: compare_scipy N OUTDIR [--lattice]\n");
    return 2;
  }
  const long dofs = std::stol(argv[1]);
  const auto [m, e] =
      lattice ? quell::bench::lattice_size(dofs) : quell::bench::grillage_size(dofs);
  const std::string dir = argv[2];
  const auto assembly_start = std::chrono::steady_clock::now();
  const quell::fem::FeModel fe =
      quell::fem::assemble(quell::fem::parse_structure(quell::bench::grillage_yaml(m, e)));
  const double assembly_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - assembly_start).count();
  std::ofstream k(dir + "/K.mtx"), mass(dir + "/M.mtx");
  quell::fem::write_matrix_market(k, fe.K);
  quell::fem::write_matrix_market(mass, fe.M);
  const auto start = std::chrono::steady_clock::now();
  const quell::ModalSolution s =
      quell::modal_analysis(fe, {.modes = 30, .method = quell::EigenMethod::sparse});
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  fmt::print(
      "{{\"dofs\": {}, \"seconds\": {:.6g}, \"omega_1\": {:.12g}, \"omega_30\": {:.12g}, "
      "\"assembly_s\": {:.3g}}}\n",
      fe.dofs.size(), seconds, s.omega(0), s.omega(29), assembly_seconds);
  return 0;
}
