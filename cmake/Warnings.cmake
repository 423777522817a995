# psoloc::warnings: the project's warning set, linked PRIVATE by every target.
add_library(psoloc_warnings INTERFACE)
add_library(psoloc::warnings ALIAS psoloc_warnings)
target_compile_options(psoloc_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wold-style-cast
  -Woverloaded-virtual -Wnull-dereference -Wimplicit-fallthrough)
if(PSOLOC_WERROR)
  target_compile_options(psoloc_warnings INTERFACE -Werror)
endif()
