# The sweep module (issue 21): a case file's study run over a grid of its numeric fields on a
# thread pool or MPI ranks, the records kept in an SQLite result store (resume, shards, merge,
# CSV export).
quell_module(sweep
  SOURCES
    sweep_variable.cpp
    sweep_grid.cpp
    case_override.cpp
    point_record.cpp
    run_sweep.cpp
    shard.cpp
    result_store.cpp
    csv_export.cpp
    merge_stores.cpp
    mpi_launcher.cpp
    pose_variables.cpp
    pose_tracking.cpp
    sweep_quantity.cpp
    worst_point.cpp
    hdf5_export.cpp
  DEPENDS quell::study
  PRIVATE quell::yaml quell::io quell_sqlite3)

# The module's MPI interface (quell/sweep/mpi_sweep.hpp) comes in two archives, one of which an
# executable links: quell_sweep_mpi on OpenMPI when CMake finds MPI (cmake/quellDependencies.cmake),
# quell_sweep_without_mpi refusing. `quell` links the second and, started by an MPI launcher,
# replaces itself with `quell-mpi` (apps/quell): OpenMPI's seven shared libraries (libmpi,
# open-rte, open-pal, hwloc, libevent ×2, libudev) cost every other command ~4 ms of start-up
# (`quell --version` 4.2 → 8.2 ms, loader relocations 2.2M → 4.7M instructions).
add_library(quell_sweep_without_mpi STATIC mpi_unavailable.cpp)
target_link_libraries(quell_sweep_without_mpi PUBLIC quell::sweep PRIVATE quell_warnings)
if(TARGET MPI::MPI_CXX)
  add_library(quell_sweep_mpi STATIC mpi_sweep.cpp)
  target_link_libraries(quell_sweep_mpi PUBLIC quell::sweep PRIVATE MPI::MPI_CXX quell_warnings)
endif()
