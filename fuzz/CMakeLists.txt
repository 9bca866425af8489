# One libFuzzer target per fuzz_*.cpp, every one built and run by scripts/fuzz.sh. Every target
# links the server library (fuzz_http_request drives the whole request path; the others take
# only the objects of the parsers they call from it, so nothing is compiled twice). The fuzz
# preset therefore builds the server (httplib, SQLite and spdlog are Debian's shared
# libraries, uninstrumented); without it the configuration fails rather than leave a target out.
if(NOT TARGET rollres_server)
  message(FATAL_ERROR "the fuzz targets need the server (fuzz_http_request): configure with ROLLRES_SERVER=ON, as the fuzz preset does")
endif()
# Coverage feedback is for what the targets aim at: parsing, validation, routing, error
# rendering. core/'s numerical code (integrators, solvers, physics models) is built with
# ASan/UBSan but without coverage instrumentation: in fuzz_http_request it runs on worker
# threads under a 50 ms wall limit, so its edges depend on timing and on which earlier input
# a worker is still finishing (noise that libFuzzer takes for new features: the same seeds
# replayed twice gave features differing by 8% and 17% with core/ instrumented, 0.1% and 3%
# without). It was half of fuzz_http_request's counters (110,802 -> 54,538); the runs per CPU
# second barely moved.
# core/'s checking of a case and its messages (case, rule, format) keep coverage, and
# fuzz_request's plan() still drives the numerical code (trajectory generation) under ASan.
file(GLOB_RECURSE ROLLRES_FUZZ_NO_COVERAGE CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/core/*.cpp)
list(FILTER ROLLRES_FUZZ_NO_COVERAGE EXCLUDE REGEX "/core/(case|rule|format)\\.cpp$")
set_property(SOURCE ${ROLLRES_FUZZ_NO_COVERAGE} DIRECTORY ${PROJECT_SOURCE_DIR} APPEND PROPERTY COMPILE_OPTIONS
             -fno-sanitize-coverage=inline-8bit-counters,indirect-calls,trace-cmp,pc-table)
# The sanitizers the targets link with; CMAKE_CXX_FLAGS must compile with the same ones. The
# fuzz preset (CI) uses address,undefined; a long run may use undefined alone (README).
set(ROLLRES_FUZZ_SANITIZERS "address,undefined" CACHE STRING "sanitizers of the fuzz targets, besides fuzzer")
file(GLOB ROLLRES_FUZZ_SRC CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(src ${ROLLRES_FUZZ_SRC})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE rollres_server PkgConfig::HTTPLIB nlohmann_json::nlohmann_json)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,${ROLLRES_FUZZ_SANITIZERS})
endforeach()
