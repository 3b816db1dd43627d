# cmake -P embed_sources.cmake OUT=<file.inc> ROOT=<source root> GEN=<generated folder>
#   FILES=<dest>=<src>|...  : writes one C++ initializer row {"dest", R"(...)"} per file,
# the kernels' and the PMSIS runtime's sources that a GAP SDK project of generated code
# carries (codegen/deploy.cc). Paths in the rows are the destination's, never the source's.
set(_out "")
string(REPLACE "|" ";" FILES "${FILES}")
foreach(pair ${FILES})
  string(REPLACE "=" ";" kv "${pair}")
  list(GET kv 0 dest)
  list(GET kv 1 src)
  string(REPLACE "<gen>" "${GEN}" src "${src}")
  string(REPLACE "<root>" "${ROOT}" src "${src}")
  file(READ "${src}" text)
  string(APPEND _out "{\"${dest}\", R\"at_src(${text})at_src\"},\n")
endforeach()
file(WRITE "${OUT}.tmp" "${_out}")
execute_process(COMMAND ${CMAKE_COMMAND} -E copy_if_different "${OUT}.tmp" "${OUT}")
