# One libFuzzer target per fuzz_*.cpp. The server is not built in this preset (its HTTP
# library is compiled for GCC), so its dependency-free parsers are built here, once.
add_library(rollres_fuzz_server_parsers STATIC ${PROJECT_SOURCE_DIR}/server/http_negotiation.cpp
  ${PROJECT_SOURCE_DIR}/server/config.cpp)
target_link_libraries(rollres_fuzz_server_parsers PUBLIC rollres_api Threads::Threads)
target_include_directories(rollres_fuzz_server_parsers PUBLIC ${PROJECT_SOURCE_DIR})
file(GLOB ROLLRES_FUZZ_SRC CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(src ${ROLLRES_FUZZ_SRC})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE rollres_fuzz_server_parsers)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()
