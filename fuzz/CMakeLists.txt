# One libFuzzer target per fuzz_*.cpp, every one built and run by scripts/fuzz.sh. The server's
# dependency-free parsers are built here, once. fuzz_http_request drives the whole request
# path and links the server library, so the fuzz preset builds the server (httplib, SQLite and
# spdlog are Debian's shared libraries, uninstrumented); without it the configuration fails
# rather than leave a target out.
if(NOT TARGET rollres_server)
  message(FATAL_ERROR "the fuzz targets need the server (fuzz_http_request): configure with ROLLRES_SERVER=ON, as the fuzz preset does")
endif()
add_library(rollres_fuzz_server_parsers STATIC ${PROJECT_SOURCE_DIR}/server/http_negotiation.cpp
  ${PROJECT_SOURCE_DIR}/server/config.cpp)
target_link_libraries(rollres_fuzz_server_parsers PUBLIC rollres_api Threads::Threads)
target_include_directories(rollres_fuzz_server_parsers PUBLIC ${PROJECT_SOURCE_DIR})
file(GLOB ROLLRES_FUZZ_SRC CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(src ${ROLLRES_FUZZ_SRC})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  if(name STREQUAL "fuzz_http_request")
    target_link_libraries(${name} PRIVATE rollres_server PkgConfig::HTTPLIB nlohmann_json::nlohmann_json)
  else()
    target_link_libraries(${name} PRIVATE rollres_fuzz_server_parsers)
  endif()
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()
