# psoloc::test_support: shared matchers and fixtures (PoseNear, bundled paths).
add_library(psoloc_test_support INTERFACE)
add_library(psoloc::test_support ALIAS psoloc_test_support)
target_include_directories(psoloc_test_support INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(psoloc_test_support INTERFACE psoloc::core GTest::gmock)
