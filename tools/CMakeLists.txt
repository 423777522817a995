# The command line tools, one CMake target per folder:
#   psoloc/      the user CLI `psoloc`: run/ (options and the log pipeline), render/
#                (SVG/PNG figures), commands/ (one file per command), main.cc.
#   lab/         `psoloc-lab`, the experiments: report/ (Markdown + CSV reports),
#                paper/ (bench paper), real/ (bench real), load/ (bench latency, load,
#                soak: the only code here that links psoloc::server, for an in-process
#                server), commands/ (the bench group), main.cc.
# The lab links the user CLI's libraries, never the other way round.
add_subdirectory(psoloc)
add_subdirectory(lab)
