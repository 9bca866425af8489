# Writes OUT (a .cpp) defining `std::string_view <FUNCTION>()` in namespace NAMESPACE that
# returns the text of IN, for files served by the binary (openapi.yaml).
file(READ "${IN}" text)
string(FIND "${text}" ")rollres_text\"" clash)
if(NOT clash EQUAL -1)
  message(FATAL_ERROR "${IN} contains the raw-string delimiter )rollres_text\"")
endif()
get_filename_component(header "${HEADER}" NAME)
set(body "// Generated from ${IN} by cmake/embed_text.cmake; do not edit.\n#include \"${HEADER}\"\nnamespace ${NAMESPACE} {\nstd::string_view ${FUNCTION}() {\n  static constexpr char text[] = R\"rollres_text(${text})rollres_text\";\n  return std::string_view(text, sizeof text - 1);  // no constexpr strlen: the file may be large\n}\n}  // namespace ${NAMESPACE}\n")
file(WRITE "${OUT}.tmp" "${body}")
execute_process(COMMAND ${CMAKE_COMMAND} -E copy_if_different "${OUT}.tmp" "${OUT}")
