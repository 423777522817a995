# Links with lld when the compiler can use it (scripts/install-deps.sh installs it with
# the development packages). The tests are ~300 executables, each linking the static
# libraries: measured on one server test, lld takes 1.1 s where GNU ld takes 4.2 s
# under ASan (0.27 s and 1.1 s in Release), most of a sanitizer build's link time.
# Without lld (the demo's packages) the default linker is used.
option(PSOLOC_USE_LLD "Link with lld when the compiler accepts -fuse-ld=lld" ON)
if(PSOLOC_USE_LLD)
  include(CheckLinkerFlag)
  check_linker_flag(CXX "-fuse-ld=lld" PSOLOC_HAVE_LLD)
  if(PSOLOC_HAVE_LLD)
    add_link_options(-fuse-ld=lld)
  endif()
endif()
