# cmake -DIN=core/x/Y.h -DOUT=include/graspbox/x/Y.h -DLIST=core/public-headers.txt -P RewriteHeader.cmake
# Copies a public header into the installable tree with its includes of other public headers
# written as <graspbox/...>, so that a consumer's include path needs only PREFIX/include.
file(STRINGS "${LIST}" lines)
file(READ "${IN}" text)
foreach(h ${lines})
  if(h MATCHES "^#" OR h STREQUAL "")
    continue()
  endif()
  string(REPLACE "#include \"${h}\"" "#include <graspbox/${h}>" text "${text}")
endforeach()
file(WRITE "${OUT}.tmp" "${text}")
file(RENAME "${OUT}.tmp" "${OUT}")
