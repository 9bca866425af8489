# One libFuzzer target per fuzz_*.cpp. The server is not built in this preset (its HTTP
# library is compiled for GCC), so the server's dependency-free parsers are compiled in.
set(ROLLRES_FUZZ_SERVER_PARSERS ${PROJECT_SOURCE_DIR}/server/http_negotiation.cpp ${PROJECT_SOURCE_DIR}/server/config.cpp)
file(GLOB ROLLRES_FUZZ_SRC CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(src ${ROLLRES_FUZZ_SRC})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src} ${ROLLRES_FUZZ_SERVER_PARSERS})
  target_link_libraries(${name} PRIVATE rollres_api Threads::Threads)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()
