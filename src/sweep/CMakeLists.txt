# The sweep module (issue 21): a case file's study run over a grid of its numeric fields on a
# thread pool or MPI ranks, the records kept in an SQLite result store (resume, shards, merge,
# CSV export). The MPI build is on when CMake finds MPI (cmake/quellDependencies.cmake).
if(TARGET MPI::MPI_CXX)
  set(quell_sweep_mpi mpi_sweep.cpp)
  set(quell_sweep_mpi_library MPI::MPI_CXX)
else()
  set(quell_sweep_mpi mpi_unavailable.cpp)
  set(quell_sweep_mpi_library)
endif()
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
    ${quell_sweep_mpi}
  DEPENDS quell::study
  PRIVATE quell::yaml quell::io quell_sqlite3 ${quell_sweep_mpi_library})
