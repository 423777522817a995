# psoloc::scan_rules: the one definition of a valid scan (rules/scan_rules.h), header
# only and standard library only, so the core, the wire adapter and the client SDK
# (which depends on neither) check scans with the same limits and messages.
add_library(psoloc_scan_rules INTERFACE)
add_library(psoloc::scan_rules ALIAS psoloc_scan_rules)
target_include_directories(psoloc_scan_rules INTERFACE ${PROJECT_SOURCE_DIR})
