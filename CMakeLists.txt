cmake_minimum_required(VERSION 3.22)
project(rollres VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(ROLLRES_TESTS "Build the tests" ON)
option(ROLLRES_BENCH "Build the benchmarks" ON)
option(ROLLRES_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
option(ROLLRES_WERROR "Treat warnings as errors" ON)
option(ROLLRES_SERVER "Build the server library and the rollres binary" ON)

set(ROLLRES_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
if(ROLLRES_WERROR)
  list(APPEND ROLLRES_WARNINGS -Werror)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(SUNDIALS REQUIRED COMPONENTS cvode arkode kinsol nvecserial sunmatrixdense sunlinsoldense)
find_package(Boost 1.74 REQUIRED)  # headers only: Sobol points and distributions (core/monte_carlo*)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
if(ROLLRES_SERVER)
  find_package(spdlog REQUIRED)  # the server's JSON-lines logs (server/log.cpp)
endif()
pkg_check_modules(RSVG REQUIRED IMPORTED_TARGET librsvg-2.0 cairo-pdf)  # PNG and PDF plots
pkg_check_modules(LIBPQ REQUIRED IMPORTED_TARGET libpq)  # the PostgreSQL job store

# ---- core: physics; Eigen and SUNDIALS only -------------------------------------------
file(GLOB_RECURSE ROLLRES_CORE_SRC CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/core/*.cpp)
add_library(rollres_core STATIC ${ROLLRES_CORE_SRC})
target_include_directories(rollres_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rollres_core
  PUBLIC Eigen3::Eigen
  PRIVATE Boost::headers SUNDIALS::cvode SUNDIALS::arkode SUNDIALS::kinsol SUNDIALS::nvecserial SUNDIALS::sunmatrixdense SUNDIALS::sunlinsoldense)
target_compile_options(rollres_core PRIVATE ${ROLLRES_WARNINGS})
# The motion right-hand side's complex products (core/motion.cpp, core/loads.cpp): GCC's C99
# rule tests every product for NaN + i NaN, to call __muldc3 and recover infinities, about
# 300 of a right-hand side's 1,700 instructions. These two files divide no complex by a
# complex (their objects reference __muldc3 only, never __divdc3), so -fcx-limited-range
# drops that test alone: every finite result is the same to the bit. (clang 14 has no such
# flag; the fuzz builds keep the C99 rule.)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set_source_files_properties(core/motion.cpp core/loads.cpp PROPERTIES COMPILE_OPTIONS -fcx-limited-range)
endif()

# ---- import: OpenRocket (.ork: libzip + pugixml) and RASP motor files into core types ------
pkg_check_modules(LIBZIP REQUIRED IMPORTED_TARGET libzip)
find_package(pugixml REQUIRED)
file(GLOB ROLLRES_IMPORT_SRC CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/import/*.cpp)
add_library(rollres_import STATIC ${ROLLRES_IMPORT_SRC})
target_link_libraries(rollres_import PUBLIC rollres_core PRIVATE PkgConfig::LIBZIP pugixml::pugixml)
target_compile_options(rollres_import PRIVATE ${ROLLRES_WARNINGS})

# ---- api: JSON <-> core, validation, error catalog, rendering -----------------------------
file(GLOB_RECURSE ROLLRES_API_SRC CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/api/*.cpp)
file(GLOB ROLLRES_EXAMPLES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/examples/*.json)
set(ROLLRES_EXAMPLES_CPP ${PROJECT_BINARY_DIR}/generated/examples_data.cpp)
add_custom_command(OUTPUT ${ROLLRES_EXAMPLES_CPP}
  COMMAND ${CMAKE_COMMAND} -DEXAMPLES_DIR=${PROJECT_SOURCE_DIR}/examples -DOUT=${ROLLRES_EXAMPLES_CPP}
          -P ${PROJECT_SOURCE_DIR}/cmake/embed_examples.cmake
  DEPENDS ${ROLLRES_EXAMPLES} ${PROJECT_SOURCE_DIR}/cmake/embed_examples.cmake
  COMMENT "Embedding examples/*.json")
# The US customary conversion table (api/units_us.json), read by api/units_us.cpp.
set(ROLLRES_UNITS_CPP ${PROJECT_BINARY_DIR}/generated/units_table_data.cpp)
add_custom_command(OUTPUT ${ROLLRES_UNITS_CPP}
  COMMAND ${CMAKE_COMMAND} -DIN=${PROJECT_SOURCE_DIR}/api/units_us.json -DOUT=${ROLLRES_UNITS_CPP}
          -DHEADER=api/units_table_data.hpp -DNAMESPACE=rollres::api::units -DFUNCTION=units_table_json
          -P ${PROJECT_SOURCE_DIR}/cmake/embed_text.cmake
  DEPENDS ${PROJECT_SOURCE_DIR}/api/units_us.json ${PROJECT_SOURCE_DIR}/cmake/embed_text.cmake
  COMMENT "Embedding api/units_us.json")
add_library(rollres_api STATIC ${ROLLRES_API_SRC} ${ROLLRES_EXAMPLES_CPP} ${ROLLRES_UNITS_CPP})
target_link_libraries(rollres_api PUBLIC rollres_core rollres_import PRIVATE nlohmann_json::nlohmann_json PkgConfig::RSVG)
target_include_directories(rollres_api SYSTEM PRIVATE ${RSVG_INCLUDE_DIRS})
# No source path here: it would differ per checkout and defeat a shared compiler cache.
# Tests and benchmarks that read files from the tree define ROLLRES_SOURCE_DIR themselves.
target_compile_definitions(rollres_api PUBLIC ROLLRES_VERSION="${PROJECT_VERSION}")
target_compile_options(rollres_api PRIVATE ${ROLLRES_WARNINGS})

# ---- server: HTTP, jobs, store, metrics ------------------------------------------------
if(ROLLRES_SERVER)
file(GLOB_RECURSE ROLLRES_SERVER_SRC CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/server/*.cpp)
list(FILTER ROLLRES_SERVER_SRC EXCLUDE REGEX ".*/server/main\\.cpp$")
set(ROLLRES_OPENAPI_CPP ${PROJECT_BINARY_DIR}/generated/openapi_data.cpp)
add_custom_command(OUTPUT ${ROLLRES_OPENAPI_CPP}
  COMMAND ${CMAKE_COMMAND} -DIN=${PROJECT_SOURCE_DIR}/openapi.yaml -DOUT=${ROLLRES_OPENAPI_CPP}
          -DHEADER=server/openapi_data.hpp -DNAMESPACE=rollres::server -DFUNCTION=openapi_yaml
          -P ${PROJECT_SOURCE_DIR}/cmake/embed_text.cmake
  DEPENDS ${PROJECT_SOURCE_DIR}/openapi.yaml ${PROJECT_SOURCE_DIR}/cmake/embed_text.cmake
  COMMENT "Embedding openapi.yaml")
# The /ui page: ui/*.html and ui/*.js, uPlot from npm (ui/package-lock.json, `npm ci` at build
# time, or an installed node_modules given as ROLLRES_UI_NODE_MODULES), and the case's form
# description read from openapi.yaml (ui/form_schema.mjs).
set(ROLLRES_UI_NODE_MODULES "" CACHE PATH "an installed ui/node_modules; empty: npm ci into the build tree")
find_program(ROLLRES_NODE node REQUIRED)
set(ROLLRES_UI_BUILD ${PROJECT_BINARY_DIR}/ui)
if(ROLLRES_UI_NODE_MODULES)
  set(ROLLRES_UI_MODULES ${ROLLRES_UI_NODE_MODULES})
  set(ROLLRES_UI_STAMP ${ROLLRES_UI_MODULES}/uplot/package.json)
else()
  find_program(ROLLRES_NPM npm REQUIRED)
  set(ROLLRES_UI_MODULES ${ROLLRES_UI_BUILD}/node_modules)
  set(ROLLRES_UI_STAMP ${ROLLRES_UI_BUILD}/npm-ci.stamp)
  add_custom_command(OUTPUT ${ROLLRES_UI_STAMP}
    COMMAND ${CMAKE_COMMAND} -E copy ${PROJECT_SOURCE_DIR}/ui/package.json ${PROJECT_SOURCE_DIR}/ui/package-lock.json ${ROLLRES_UI_BUILD}/
    COMMAND ${ROLLRES_NPM} ci --prefix ${ROLLRES_UI_BUILD} --no-audit --no-fund --ignore-scripts --loglevel=error
    COMMAND ${CMAKE_COMMAND} -E touch ${ROLLRES_UI_STAMP}
    DEPENDS ${PROJECT_SOURCE_DIR}/ui/package.json ${PROJECT_SOURCE_DIR}/ui/package-lock.json
    COMMENT "npm ci: the page's uPlot (ui/package-lock.json)")
endif()
set(ROLLRES_FORM_SCHEMA ${PROJECT_BINARY_DIR}/generated/form_schema.json)
add_custom_command(OUTPUT ${ROLLRES_FORM_SCHEMA}
  COMMAND ${CMAKE_COMMAND} -E env NODE_PATH=${ROLLRES_UI_MODULES} ${ROLLRES_NODE} ${PROJECT_SOURCE_DIR}/ui/form_schema.mjs
          ${PROJECT_SOURCE_DIR}/openapi.yaml ${ROLLRES_FORM_SCHEMA} ${ROLLRES_UI_MODULES}
  DEPENDS ${PROJECT_SOURCE_DIR}/openapi.yaml ${PROJECT_SOURCE_DIR}/ui/form_schema.mjs ${ROLLRES_UI_STAMP}
  COMMENT "The case's form description from openapi.yaml")
set(ROLLRES_UI_ASSETS page=${PROJECT_SOURCE_DIR}/ui/index.html form_js=${PROJECT_SOURCE_DIR}/ui/form.js
  charts_js=${PROJECT_SOURCE_DIR}/ui/charts.js app_js=${PROJECT_SOURCE_DIR}/ui/app.js
  uplot_js=${ROLLRES_UI_MODULES}/uplot/dist/uPlot.iife.min.js uplot_css=${ROLLRES_UI_MODULES}/uplot/dist/uPlot.min.css
  uplot_licence=${ROLLRES_UI_MODULES}/uplot/LICENSE form_schema=${ROLLRES_FORM_SCHEMA})
set(ROLLRES_UI_CPP ${PROJECT_BINARY_DIR}/generated/ui_assets.cpp)
string(REPLACE ";" "|" ROLLRES_UI_ASSET_LIST "${ROLLRES_UI_ASSETS}")
add_custom_command(OUTPUT ${ROLLRES_UI_CPP}
  COMMAND ${CMAKE_COMMAND} -DASSETS=${ROLLRES_UI_ASSET_LIST} -DOUT=${ROLLRES_UI_CPP} -P ${PROJECT_SOURCE_DIR}/cmake/embed_ui.cmake
  DEPENDS ${PROJECT_SOURCE_DIR}/ui/index.html ${PROJECT_SOURCE_DIR}/ui/form.js ${PROJECT_SOURCE_DIR}/ui/charts.js
          ${PROJECT_SOURCE_DIR}/ui/app.js ${ROLLRES_FORM_SCHEMA} ${ROLLRES_UI_STAMP} ${PROJECT_SOURCE_DIR}/cmake/embed_ui.cmake
  COMMENT "Embedding the /ui page" VERBATIM)
add_library(rollres_server STATIC ${ROLLRES_SERVER_SRC} ${ROLLRES_OPENAPI_CPP} ${ROLLRES_UI_CPP})
target_link_libraries(rollres_server PUBLIC rollres_api PRIVATE PkgConfig::HTTPLIB SQLite::SQLite3 PkgConfig::LIBPQ
  nlohmann_json::nlohmann_json Threads::Threads spdlog::spdlog)
target_compile_options(rollres_server PRIVATE ${ROLLRES_WARNINGS})

find_package(CLI11 2.1 REQUIRED)
add_executable(rollres server/main.cpp)
target_link_libraries(rollres PRIVATE rollres_server nlohmann_json::nlohmann_json CLI11::CLI11)
target_compile_options(rollres PRIVATE ${ROLLRES_WARNINGS})
install(TARGETS rollres RUNTIME DESTINATION bin)
install(FILES openapi.yaml DESTINATION share/rollres)
install(DIRECTORY examples/ DESTINATION share/rollres/examples)
endif()

if(ROLLRES_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(ROLLRES_BENCH)
  add_subdirectory(bench)
endif()
if(ROLLRES_FUZZ)
  add_subdirectory(fuzz)
endif()
