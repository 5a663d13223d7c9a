# Dependencies of the shaken INTERFACE target. Included by the build tree and by the
# installed shakenConfig.cmake, so consumers see exactly the same requirements.
include(CMakeFindDependencyMacro)
macro(_shaken_find name version)
  if(CMAKE_FIND_PACKAGE_NAME)            # inside find_package(shaken): propagate QUIET etc.
    find_dependency(${name} ${version} CONFIG)
  else()                                 # the build tree itself
    find_package(${name} ${version} REQUIRED CONFIG)
  endif()
endmacro()

_shaken_find(Eigen3 3.4)
# the continuum's threads over columns (core/team.hpp: std::thread)
if(CMAKE_FIND_PACKAGE_NAME)
  find_dependency(Threads)
else()
  find_package(Threads REQUIRED)
endif()
_shaken_find(xsimd 8.1)
if(xsimd_VERSION VERSION_GREATER_EQUAL 9)
  message(FATAL_ERROR "shaken is written against the xsimd 8.1 API; found xsimd ${xsimd_VERSION}")
endif()
# Debian's xsimd config links an `xtl` target it never defines (linking then fails with
# `cannot find -lxtl`). shaken uses no xtl feature, so an empty target satisfies it.
if(NOT TARGET xtl)
  add_library(xtl INTERFACE IMPORTED)
endif()
