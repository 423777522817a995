# Applies PSOLOC_SANITIZE to every target in the tree (CI's sanitizer stages).
if(PSOLOC_SANITIZE)
  message(STATUS "psoloc: building with -fsanitize=${PSOLOC_SANITIZE}")
  add_compile_options(-fsanitize=${PSOLOC_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${PSOLOC_SANITIZE})
endif()
