# psoloc::remote: the core's Localizer interface over the client SDK
# (RemoteLocalizer), so any code written against a Localizer can run on a server.
# The SDK itself stays free of the core; this library joins the two.
add_library(psoloc_remote remote_localizer.cc client_config.cc client_map.cc)
add_library(psoloc::remote ALIAS psoloc_remote)
target_include_directories(psoloc_remote PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(psoloc_remote PUBLIC psoloc::core psoloc::client PRIVATE psoloc::warnings)
