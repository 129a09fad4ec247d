# The installed library (cmake/Install.cmake): an outside project builds and runs against it with
# find_package(quell) and with pkg-config, compiled and linked with this build's own flags (a
# consumer of the sanitizer preset's libraries links the sanitizer runtimes, as any user would).
add_test(NAME install.outside_project
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/work
                 -DCONSUMER=${CMAKE_CURRENT_SOURCE_DIR}/consumer -DCXX=${CMAKE_CXX_COMPILER}
                 -DLAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}
                 "-DCXX_FLAGS=${CMAKE_CXX_FLAGS}" "-DLINK_FLAGS=${CMAKE_EXE_LINKER_FLAGS}"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/install_and_build.cmake)
set_tests_properties(install.outside_project PROPERTIES TIMEOUT 300)
