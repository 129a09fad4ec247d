# `cmake --install`: the public headers, the module archives, a CMake package (find_package(quell)
# with the targets quell::base ... quell::codegen, cmake/install/quellConfig.cmake.in) and a
# pkg-config file (quell.pc, every module).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

get_property(quell_modules GLOBAL PROPERTY QUELL_MODULES)
list(TRANSFORM quell_modules PREPEND quell_ OUTPUT_VARIABLE quell_module_targets)
install(TARGETS quell_base ${quell_module_targets} EXPORT quellTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/quell DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

set(quell_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/quell)
install(EXPORT quellTargets NAMESPACE quell:: DESTINATION ${quell_cmake_dir})
configure_package_config_file(cmake/install/quellConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/install/quellConfig.cmake
                              INSTALL_DESTINATION ${quell_cmake_dir})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/install/quellConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/install/quellConfig.cmake
              ${PROJECT_BINARY_DIR}/install/quellConfigVersion.cmake
              ${PROJECT_SOURCE_DIR}/cmake/quellDependencies.cmake
        DESTINATION ${quell_cmake_dir})

# quell.pc: the archives in link order (each module before the modules it links, Kahn's algorithm
# on the graph quell_module() recorded), then what they link.
get_property(quell_graph GLOBAL PROPERTY QUELL_MODULE_GRAPH)
set(quell_pending ${quell_modules})
set(quell_link_order "")
while(quell_pending)
  set(quell_progress FALSE)
  foreach(module IN LISTS quell_pending)
    set(used_by_pending FALSE)
    foreach(edge IN LISTS quell_graph)
      string(REGEX MATCH "^([^:]+): ?(.*)$" _ "${edge}")
      set(user ${CMAKE_MATCH_1})
      separate_arguments(deps UNIX_COMMAND "${CMAKE_MATCH_2}")
      if(module IN_LIST deps AND user IN_LIST quell_pending)
        set(used_by_pending TRUE)
      endif()
    endforeach()
    if(NOT used_by_pending)
      list(APPEND quell_link_order -lquell_${module})
      list(REMOVE_ITEM quell_pending ${module})
      set(quell_progress TRUE)
    endif()
  endforeach()
  if(NOT quell_progress)
    message(FATAL_ERROR "the module graph has a cycle among: ${quell_pending}")
  endif()
endwhile()
list(APPEND quell_link_order "${MATIO_ARCHIVE}" "${HDF5_ARCHIVE}" "${SZIP_LIBRARY}" -lz
     "${CHOLMOD_LIBRARY}" "${SPQR_LIBRARY}" "${SUITESPARSECONFIG_LIBRARY}" "${SLICOT_LIBRARY}"
     ${LAPACK_LIBRARIES})
list(APPEND quell_link_order "${SQLite3_LIBRARIES}" ${MPI_CXX_LIBRARIES})  # the sweep module
foreach(library IN LISTS CMAKE_DL_LIBS ITEMS m)
  list(APPEND quell_link_order -l${library})
endforeach()
list(REMOVE_DUPLICATES quell_link_order)
# A shared build (the sanitizer preset): the libraries record what they link themselves, so a
# consumer's line names the modules only.
if(BUILD_SHARED_LIBS)
  list(FILTER quell_link_order INCLUDE REGEX "^-lquell_")
  set(QUELL_PC_KIND "shared")
else()
  set(QUELL_PC_KIND "static")
endif()
list(JOIN quell_link_order " " QUELL_PC_LIBS)
configure_file(cmake/install/quell.pc.in ${PROJECT_BINARY_DIR}/install/quell.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/install/quell.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
