# psoloc::test_support: shared matchers and fixtures (PoseNear, bundled paths).
add_library(psoloc_test_support INTERFACE)
add_library(psoloc::test_support ALIAS psoloc_test_support)
target_include_directories(psoloc_test_support INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(psoloc_test_support INTERFACE psoloc::core GTest::gmock)

# psoloc::test_process: child-process harness for the process-level tests, with the
# lab's impaired link (tools/lab/link: a proxy that can stall and cut) when the
# network parts are built.
add_library(psoloc_test_process STATIC child_process.cc)
add_library(psoloc::test_process ALIAS psoloc_test_process)
target_include_directories(psoloc_test_process PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(psoloc_test_process PRIVATE psoloc::warnings)
if(TARGET psoloc::link_proxy)
  target_link_libraries(psoloc_test_process PUBLIC psoloc::link_proxy)
endif()
