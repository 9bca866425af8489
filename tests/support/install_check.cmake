# `cmake --install` into a fresh prefix puts a working rollres on PREFIX/bin, with its API
# description and examples under PREFIX/share/rollres. Run by ctest (install_prefix).
#   cmake -DBUILD_DIR=... -DPREFIX=... -P install_check.cmake
file(REMOVE_RECURSE ${PREFIX})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${PREFIX} RESULT_VARIABLE rc OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install ${BUILD_DIR} --prefix ${PREFIX} failed: ${rc}")
endif()
execute_process(COMMAND ${PREFIX}/bin/rollres --version RESULT_VARIABLE rc OUTPUT_VARIABLE version)
if(NOT rc EQUAL 0 OR NOT version MATCHES "^rollres [0-9]+\\.[0-9]+\\.[0-9]+")
  message(FATAL_ERROR "${PREFIX}/bin/rollres --version: exit ${rc}, '${version}'")
endif()
execute_process(COMMAND ${PREFIX}/bin/rollres run motion ${PREFIX}/share/rollres/examples/aerobee150.json --format csv
                RESULT_VARIABLE rc OUTPUT_VARIABLE out)
if(NOT rc EQUAL 0 OR NOT out MATCHES "^time_s,")
  message(FATAL_ERROR "the installed rollres cannot run its installed example: exit ${rc}")
endif()
foreach(f share/rollres/openapi.yaml share/rollres/examples/aerobee350.json)
  if(NOT EXISTS ${PREFIX}/${f})
    message(FATAL_ERROR "${PREFIX}/${f} was not installed")
  endif()
endforeach()
file(REMOVE_RECURSE ${PREFIX})
message(STATUS "installed and ran ${PREFIX}/bin/rollres: ${version}")
