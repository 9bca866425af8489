find_package(GTest REQUIRED)
include(GoogleTest)

# Known-answer problems shared by the test suites.
file(GLOB ROLLRES_TEST_SUPPORT CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
add_library(rollres_test_support STATIC ${ROLLRES_TEST_SUPPORT})
target_link_libraries(rollres_test_support PUBLIC rollres_core)
target_include_directories(rollres_test_support PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(rollres_test_support PRIVATE ${ROLLRES_WARNINGS})

# One executable per test file (tests/core/motion_test.cpp -> test_core_motion), so a
# change rebuilds and runs only what it touches.
function(rollres_tests dir)
  file(GLOB_RECURSE srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*_test.cpp)
  foreach(src ${srcs})
    file(RELATIVE_PATH rel ${CMAKE_CURRENT_SOURCE_DIR} ${src})
    string(REGEX REPLACE "_test\\.cpp$" "" rel ${rel})
    string(REPLACE "/" "_" name "test_${rel}")
    add_executable(${name} ${src})
    target_link_libraries(${name} PRIVATE ${ARGN} rollres_test_support GTest::gtest_main GTest::gmock)
    target_compile_options(${name} PRIVATE ${ROLLRES_WARNINGS})
    target_compile_definitions(${name} PRIVATE ROLLRES_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
      ROLLRES_BINARY="$<TARGET_FILE:rollres>")
    add_dependencies(${name} rollres)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)
  endforeach()
endfunction()

rollres_tests(core rollres_core)
rollres_tests(api rollres_api nlohmann_json::nlohmann_json)
rollres_tests(import rollres_import)
find_package(ZLIB REQUIRED)  # gzip request bodies in the server tests
rollres_tests(server rollres_server PkgConfig::HTTPLIB nlohmann_json::nlohmann_json SQLite::SQLite3 PkgConfig::LIBPQ
  ZLIB::ZLIB)

# openapi.yaml checked by the pinned npm tools of tools/openapi: redocly lint, the TypeScript
# types of openapi-typescript compiled with tsc, and the request examples (examples/*.json)
# against their schemas. The fixture installs the tools with npm ci (skipped while current).
set(ROLLRES_OPENAPI_CHECK ${PROJECT_SOURCE_DIR}/tools/openapi/check.sh)
set(ROLLRES_OPENAPI_ENV ROLLRES_OPENAPI_TOOLS=${PROJECT_BINARY_DIR}/openapi-tools)
add_test(NAME openapi_tools_install COMMAND ${ROLLRES_OPENAPI_CHECK} install)
set_tests_properties(openapi_tools_install PROPERTIES FIXTURES_SETUP openapi_tools
  ENVIRONMENT ${ROLLRES_OPENAPI_ENV} TIMEOUT 900)
foreach(step lint typescript examples units)
  add_test(NAME openapi_${step} COMMAND ${ROLLRES_OPENAPI_CHECK} ${step})
  set_tests_properties(openapi_${step} PROPERTIES FIXTURES_REQUIRED openapi_tools
    ENVIRONMENT ${ROLLRES_OPENAPI_ENV} TIMEOUT 600)
endforeach()

# `cmake --install` into a prefix gives a working rollres (tests/support/install_check.cmake).
add_test(NAME install_prefix COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
  -DPREFIX=${PROJECT_BINARY_DIR}/install-test -P ${CMAKE_CURRENT_SOURCE_DIR}/support/install_check.cmake)

# The Dockerfile's requirements, without a Docker engine (tests/support/dockerfile_check.py).
add_test(NAME dockerfile_check COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/support/dockerfile_check.py
  ${PROJECT_SOURCE_DIR} $<TARGET_FILE:rollres>)
# ... and each of its checks fails on a Dockerfile that breaks the requirement.
add_test(NAME dockerfile_check_self_test COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/support/dockerfile_check.py
  --self-test ${PROJECT_SOURCE_DIR})

# docs/ci-example.md run as written (its shell blocks, with jq and curl, against a real
# `rollres serve`), and what it says `rollres check` prints compared with what it prints.
add_test(NAME docs_ci_example COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/docs/ci_example_test.py)
set_tests_properties(docs_ci_example PROPERTIES TIMEOUT 900 ENVIRONMENT "ROLLRES_BINARY=$<TARGET_FILE:rollres>")

# The Python client (clients/python) against a real `rollres serve`, with Debian's python3
# (and its python3-pandas for the DataFrame extra).
add_test(NAME python_client COMMAND /usr/bin/python3 -m unittest discover -v -s ${PROJECT_SOURCE_DIR}/clients/python/tests)
set_tests_properties(python_client PROPERTIES TIMEOUT 900
  ENVIRONMENT "ROLLRES_BINARY=$<TARGET_FILE:rollres>;PYTHONPATH=${PROJECT_SOURCE_DIR}/clients/python/src")
