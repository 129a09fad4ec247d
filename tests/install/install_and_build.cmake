# cmake -P: installs the build BUILD_DIR into WORK_DIR/prefix, then builds the outside project
# CONSUMER against it twice, with find_package(quell) and with pkg-config (quell.pc), and runs both
# programs. Any failing step fails the test. CXX_FLAGS and LINK_FLAGS (optional): the build's own
# compile and link flags (the sanitizer preset's -fsanitize=...), given to the consumer too.
foreach(variable BUILD_DIR WORK_DIR CONSUMER CXX)
  if(NOT DEFINED ${variable})
    message(FATAL_ERROR "install_and_build.cmake: -D${variable}=... is required")
  endif()
endforeach()

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE status OUTPUT_VARIABLE output
                  ERROR_VARIABLE output)
  if(NOT status EQUAL 0)
    list(JOIN ARGN " " command)
    message(FATAL_ERROR "${command}\nfailed (${status}):\n${output}")
  endif()
  message(STATUS "${output}")
endfunction()

file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})
set(prefix ${WORK_DIR}/prefix)
run(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})

# find_package(quell) from a fresh project: only the installed tree is on its search path.
run(${CMAKE_COMMAND} -S ${CONSUMER} -B ${WORK_DIR}/build -DCMAKE_PREFIX_PATH=${prefix}
    -DCMAKE_CXX_COMPILER=${CXX} -DCMAKE_CXX_COMPILER_LAUNCHER=${LAUNCHER}
    "-DCMAKE_CXX_FLAGS=${CXX_FLAGS}" "-DCMAKE_EXE_LINKER_FLAGS=${LINK_FLAGS}" -Wno-dev)
run(${CMAKE_COMMAND} --build ${WORK_DIR}/build)
run(${WORK_DIR}/build/consumer ${WORK_DIR})

# pkg-config: the compiler line from quell.pc alone.
find_program(PKG_CONFIG pkg-config REQUIRED)
set(ENV{PKG_CONFIG_PATH} ${prefix}/lib/pkgconfig)
execute_process(COMMAND ${PKG_CONFIG} --cflags --libs quell OUTPUT_VARIABLE flags
                OUTPUT_STRIP_TRAILING_WHITESPACE COMMAND_ERROR_IS_FATAL ANY)
separate_arguments(flags UNIX_COMMAND "${CXX_FLAGS} ${flags} ${LINK_FLAGS}")
run(${LAUNCHER} ${CXX} ${CONSUMER}/main.cpp -o ${WORK_DIR}/consumer_pc ${flags})
# From a shared build (the sanitizer preset) the program finds the libraries as a user's would, on
# LD_LIBRARY_PATH: a pkg-config line carries no run path.
run(${CMAKE_COMMAND} -E env LD_LIBRARY_PATH=${prefix}/lib ${WORK_DIR}/consumer_pc ${WORK_DIR})
