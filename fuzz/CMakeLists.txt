# One libFuzzer target per fuzz_*.cpp, every one built and run by scripts/fuzz.sh. Every target
# links the server library (fuzz_http_request drives the whole request path; the others take
# only the objects of the parsers they call from it, so nothing is compiled twice). The fuzz
# preset therefore builds the server (httplib, SQLite and spdlog are Debian's shared
# libraries, uninstrumented); without it the configuration fails rather than leave a target out.
if(NOT TARGET rollres_server)
  message(FATAL_ERROR "the fuzz targets need the server (fuzz_http_request): configure with ROLLRES_SERVER=ON, as the fuzz preset does")
endif()
file(GLOB ROLLRES_FUZZ_SRC CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(src ${ROLLRES_FUZZ_SRC})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE rollres_server PkgConfig::HTTPLIB nlohmann_json::nlohmann_json)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()
