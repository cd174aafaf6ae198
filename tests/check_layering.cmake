# SPDX-License-Identifier: BSD-3-Clause
# Fails when a core header or source includes I/O, collision or parser headers.
file(GLOB_RECURSE files ${ROOT}/include/reuleaux/core/*.hpp ${ROOT}/src/core/*.cpp
                        ${ROOT}/include/reuleaux/robot/*.hpp)
set(bad "")
foreach(f ${files})
  file(STRINGS ${f} lines REGEX "^#include")
  foreach(l ${lines})
    if(l MATCHES "reuleaux/io/|urdf|H5|hdf5|fcl/|tinyxml|yaml|assimp|CLI/")
      list(APPEND bad "${f}: ${l}")
    endif()
  endforeach()
endforeach()
if(bad)
  list(JOIN bad "\n" msg)
  message(FATAL_ERROR "core/robot headers include outside layers:\n${msg}")
endif()
message(STATUS "layering ok: ${files}")
