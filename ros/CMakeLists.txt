# The ROS bridge: bridge/ is plain C++ (always built, unit-tested); node/ is the
# ROS 1 node, built when ROS 1 is installed (scripts/install-deps.sh installs it, so
# CI builds and tests it). scripts/ and launch/ are installed with the node.
add_subdirectory(bridge)

include(${PROJECT_SOURCE_DIR}/cmake/Ros1.cmake)
option(PSOLOC_ROS "Build psoloc_ros_node (ROS 1); default ON when ROS 1 is found"
       ${PSOLOC_ROS1_FOUND})
if(PSOLOC_ROS)
  if(NOT PSOLOC_ROS1_FOUND)
    message(FATAL_ERROR "PSOLOC_ROS=ON but ROS 1 is missing: ${PSOLOC_ROS1_MISSING} "
                        "(scripts/install-deps.sh installs it)")
  endif()
  add_subdirectory(node)
elseif(PSOLOC_ROS1_FOUND)
  message(WARNING "psoloc_ros_node is NOT built (PSOLOC_ROS=OFF); its system tests report SKIP")
else()
  message(WARNING "psoloc_ros_node is NOT built: ROS 1 is missing (${PSOLOC_ROS1_MISSING}; "
                  "scripts/install-deps.sh installs it); its system tests report SKIP")
endif()
