# The libraries the quell modules link, as imported targets. Included by the build
# (cmake/Dependencies.cmake) and, installed beside quellConfig.cmake, by every project that calls
# find_package(quell): the modules are static archives (but for a shared build), so their private
# dependencies (SLICOT, CHOLMOD, FFTW, the matio and HDF5 archives) must resolve in the consumer
# too. Every dependency is a Debian package (scripts/install-deps.sh installs them).
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(LAPACK REQUIRED)
find_package(PkgConfig REQUIRED)

# A target whose property QUELL_STATIC_DEPENDENCIES is on (the quell executable) links the
# libraries below from their static archives where Debian ships them, every other target (tests,
# the Python extension, projects that find_package(quell)) the shared ones. A command's process
# start is then 4 instead of 10 ms of CPU: the dynamic loader's symbol lookups in OpenBLAS,
# libgfortran, SuiteSparse, FFTW and yaml-cpp were half of it.
set(quell_static_link "$<BOOL:$<TARGET_PROPERTY:QUELL_STATIC_DEPENDENCIES>>")
# quell_dependency(NAME SHARED ARCHIVE_NAME [ARCHIVE_DEPENDENCY ...]): the imported target NAME,
# SHARED (a library or target) or, when static, the archive found by ARCHIVE_NAME followed by the
# archives or libraries it needs; without the archive, always SHARED.
function(quell_dependency name shared archive_name)
  if(TARGET ${name})
    return()
  endif()
  string(MAKE_C_IDENTIFIER "QUELL_ARCHIVE_${archive_name}" archive_variable)
  find_library(${archive_variable} NAMES ${archive_name}
               HINTS ${CMAKE_CXX_IMPLICIT_LINK_DIRECTORIES} NO_CACHE)
  add_library(${name} INTERFACE IMPORTED)
  if(${archive_variable})
    target_link_libraries(${name} INTERFACE
                          "$<IF:${quell_static_link},${${archive_variable}},${shared}>"
                          "$<${quell_static_link}:${ARGN}>")
  else()
    target_link_libraries(${name} INTERFACE ${shared})
  endif()
endfunction()

# The Fortran run time of the static OpenBLAS and SLICOT, itself static.
find_library(QUELL_GFORTRAN_ARCHIVE NAMES libgfortran.a HINTS ${CMAKE_CXX_IMPLICIT_LINK_DIRECTORIES}
             NO_CACHE)
find_library(QUELL_QUADMATH_ARCHIVE NAMES libquadmath.a HINTS ${CMAKE_CXX_IMPLICIT_LINK_DIRECTORIES}
             NO_CACHE)
find_package(Threads REQUIRED)
# Boost.Math (header only, inside linalg's .cpp files: Brent's method).
find_package(Boost 1.74 REQUIRED)
if(QUELL_GFORTRAN_ARCHIVE AND QUELL_QUADMATH_ARCHIVE)
  quell_dependency(quell_lapack "${LAPACK_LIBRARIES}" libopenblas.a
                   ${QUELL_GFORTRAN_ARCHIVE} ${QUELL_QUADMATH_ARCHIVE} Threads::Threads m)
else()
  quell_dependency(quell_lapack "${LAPACK_LIBRARIES}" no-static-fortran-run-time)
endif()
# matio (and the HDF5 behind its v7.3 files) are linked into executables from their static archives:
# Debian's shared libhdf5 pulls libcurl, GnuTLS, LDAP and Kerberos into every process, 37
# libraries whose symbol lookups were half of the 20 ms start of each quell command.
find_path(MATIO_INCLUDE_DIR matio.h REQUIRED)
find_library(MATIO_ARCHIVE NAMES libmatio.a REQUIRED)
find_library(HDF5_ARCHIVE NAMES libhdf5_serial.a libhdf5.a REQUIRED)
# The HDF5 C API is also called by quell::io itself (quell/io/hdf5_file.hpp: the sweep's HDF5
# export), through the same archive.
find_path(HDF5_INCLUDE_DIR hdf5.h PATH_SUFFIXES hdf5/serial REQUIRED)
find_library(HDF5_SHARED NAMES libhdf5_serial.so libhdf5.so REQUIRED)
find_library(SZIP_LIBRARY NAMES sz REQUIRED)
find_package(ZLIB REQUIRED)
if(NOT TARGET quell_matio)
  add_library(quell_matio INTERFACE IMPORTED)
  target_include_directories(quell_matio SYSTEM INTERFACE "${MATIO_INCLUDE_DIR}"
                                                          "${HDF5_INCLUDE_DIR}")
  # Debian's libmatio.a is not position independent: a shared module (the Python extension)
  # links the shared libmatio instead, which brings its HDF5; so does every target of a shared
  # build (BUILD_SHARED_LIBS), where one process must not hold two copies of HDF5.
  find_library(MATIO_SHARED NAMES libmatio.so REQUIRED)
  set(quell_matio_shared
      "$<OR:$<BOOL:${BUILD_SHARED_LIBS}>,$<STREQUAL:$<TARGET_PROPERTY:TYPE>,MODULE_LIBRARY>>")
  target_link_libraries(quell_matio INTERFACE
                        "$<$<NOT:${quell_matio_shared}>:${MATIO_ARCHIVE}>"
                        "$<$<NOT:${quell_matio_shared}>:${HDF5_ARCHIVE}>"
                        "$<$<NOT:${quell_matio_shared}>:${SZIP_LIBRARY}>"
                        "$<${quell_matio_shared}:${MATIO_SHARED}>"
                        "$<${quell_matio_shared}:${HDF5_SHARED}>"
                        ZLIB::ZLIB ${CMAKE_DL_LIBS} m)
endif()
find_package(yaml-cpp REQUIRED)
quell_dependency(quell_yaml_cpp yaml-cpp libyaml-cpp.a)
find_package(spectra REQUIRED CONFIG)

# SuiteSparse CHOLMOD (supernodal sparse Cholesky, METIS nested dissection); Debian 12 ships no
# CMake package for SuiteSparse 5, so the library is imported by hand.
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(CHOLMOD_LIBRARY NAMES cholmod REQUIRED)
# SuiteSparseQR (rank-revealing sparse QR: the kinematic rigid-body modes), imported the same way.
find_library(SPQR_LIBRARY NAMES spqr REQUIRED)
find_library(SUITESPARSECONFIG_LIBRARY NAMES suitesparseconfig REQUIRED)
# CHOLMOD's archive needs its orderings (AMD, COLAMD, CAMD, CCOLAMD: archives too), METIS (Debian
# ships it shared only) and GNU OpenMP; its BLAS and LAPACK come after it, from the linalg module.
find_library(METIS_LIBRARY NAMES metis libmetis.so.5 REQUIRED)
find_library(QUELL_GOMP_LIBRARY NAMES gomp HINTS ${CMAKE_CXX_IMPLICIT_LINK_DIRECTORIES} NO_CACHE)
set(quell_suitesparse_archives)
foreach(ordering ccolamd camd colamd amd suitesparseconfig)
  find_library(QUELL_ARCHIVE_${ordering} NAMES lib${ordering}.a NO_CACHE)
  list(APPEND quell_suitesparse_archives ${QUELL_ARCHIVE_${ordering}})
endforeach()
quell_dependency(SuiteSparse::CHOLMOD "${CHOLMOD_LIBRARY}" libcholmod.a
                 ${quell_suitesparse_archives} ${METIS_LIBRARY} ${QUELL_GOMP_LIBRARY})
target_include_directories(SuiteSparse::CHOLMOD INTERFACE "${CHOLMOD_INCLUDE_DIR}")
quell_dependency(SuiteSparse::SPQR "${SPQR_LIBRARY};${SUITESPARSECONFIG_LIBRARY}" libspqr.a
                 ${quell_suitesparse_archives})
target_link_libraries(SuiteSparse::SPQR INTERFACE SuiteSparse::CHOLMOD)

# FFTW 3 (double precision): the FFTs of the signal module.
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)
quell_dependency(quell_fftw3 PkgConfig::FFTW3 libfftw3.a)
target_include_directories(quell_fftw3 INTERFACE ${FFTW3_INCLUDE_DIRS})

find_library(SLICOT_LIBRARY NAMES slicot REQUIRED)
quell_dependency(slicot::slicot "${SLICOT_LIBRARY}" libslicot.a)
target_link_libraries(slicot::slicot INTERFACE quell_lapack)

# Ceres Solver 2.1 (bounded nonlinear least squares): the fits of the updating module, private to
# it. Imported by hand like CHOLMOD: its CMake package's FindSuiteSparse would append to and
# reorder the SuiteSparse targets above, and its FindMETIS finds no libmetis.so on Debian 12.
# Static (the executable): libceres.a with the archives it needs — CXSparse, SPQR, CHOLMOD and
# their orderings, glog and its gflags — as one linker group, since CMake keeps one mention of an
# archive and puts the SuiteSparse ones before libceres.a; then GCC's libgcc_s before glog's
# libunwind (and its LZMA), so that the C++ exceptions' _Unwind_* stay GCC's (libunwind.a defines
# them too, and its would break every throw).
find_path(CERES_INCLUDE_DIR ceres/ceres.h REQUIRED)
find_path(GLOG_INCLUDE_DIR glog/logging.h REQUIRED)
find_library(CERES_LIBRARY NAMES ceres REQUIRED)
if(NOT TARGET quell_ceres)
  set(quell_ceres_static ON)
  set(quell_ceres_group "-Wl")
  foreach(archive --start-group ceres cxsparse spqr cholmod ccolamd camd colamd amd suitesparseconfig
                  glog gflags --end-group -lgcc_s unwind lzma)
    if(archive MATCHES "^-")
      string(APPEND quell_ceres_group "$<COMMA>${archive}")
      continue()
    endif()
    find_library(QUELL_ARCHIVE_${archive} NAMES lib${archive}.a NO_CACHE)
    if(NOT QUELL_ARCHIVE_${archive})
      set(quell_ceres_static OFF)
    endif()
    string(APPEND quell_ceres_group "$<COMMA>${QUELL_ARCHIVE_${archive}}")
  endforeach()
  add_library(quell_ceres INTERFACE IMPORTED)
  target_include_directories(quell_ceres SYSTEM INTERFACE "${CERES_INCLUDE_DIR}" "${GLOG_INCLUDE_DIR}")
  if(quell_ceres_static)
    target_link_libraries(quell_ceres INTERFACE
                          "$<IF:${quell_static_link},${quell_ceres_group},${CERES_LIBRARY}>"
                          "$<${quell_static_link}:${METIS_LIBRARY};${QUELL_GOMP_LIBRARY}>"
                          quell_lapack Threads::Threads)
  else()
    target_link_libraries(quell_ceres INTERFACE ${CERES_LIBRARY})
  endif()
endif()
# SQLite 3: the result store of the sweep module (Debian libsqlite3-dev).
find_package(SQLite3 REQUIRED)
quell_dependency(quell_sqlite3 SQLite::SQLite3 libsqlite3.a Threads::Threads ${CMAKE_DL_LIBS} m)
target_include_directories(quell_sqlite3 INTERFACE ${SQLite3_INCLUDE_DIRS})

# MPI (optional; Debian libopenmpi-dev): `mpirun -n N quell sweep` distributes a sweep's points.
# Without it the sweep module refuses to run under an MPI launcher (--shard splits a sweep). The
# CXX component: a consumer project may enable C++ only (the sources use MPI's C interface).
find_package(MPI COMPONENTS CXX QUIET)
