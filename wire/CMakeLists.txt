# psoloc::wire: the one adapter between the core's plain types and the psoloc.v1
# messages (config, map, pose, scan, estimate). Every from_proto validates and names
# the field it refuses. Linked by the server, the CLI, the ROS node, the lab and the
# fuzzers; it knows nothing of the server (sessions, storage, handlers).
file(GLOB wire_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(psoloc_wire ${wire_sources})
add_library(psoloc::wire ALIAS psoloc_wire)
target_include_directories(psoloc_wire PUBLIC ${PROJECT_SOURCE_DIR})
# core_io: a SessionConfig may carry a whole YAML config, read by the CLI's reader.
target_link_libraries(psoloc_wire PUBLIC psoloc::core psoloc::proto
                      PRIVATE psoloc::core_io psoloc::warnings)
set_target_properties(psoloc_wire PROPERTIES POSITION_INDEPENDENT_CODE ON)
