# Every dependency is a Debian package; scripts/install-deps installs them all.
# A missing one stops the configure step with the package to install.
find_package(PkgConfig QUIET)
if(NOT PkgConfig_FOUND)
  message(FATAL_ERROR "pkg-config not found: install the Debian package 'pkg-config' (scripts/install-deps)")
endif()

macro(velobench_require_pkgconfig target module debian)
  pkg_check_modules(${target} QUIET IMPORTED_TARGET ${module})
  if(NOT ${target}_FOUND)
    message(FATAL_ERROR "${module} not found: install the Debian package '${debian}' (scripts/install-deps)")
  endif()
endmacro()

macro(velobench_require_config name debian)
  find_package(${name} CONFIG QUIET ${ARGN})
  if(NOT ${name}_FOUND)
    message(FATAL_ERROR "${name} not found: install the Debian package '${debian}' (scripts/install-deps)")
  endif()
endmacro()

velobench_require_config(benchmark libbenchmark-dev)
if(BUILD_TESTING)
  velobench_require_config(GTest libgtest-dev)
endif()
velobench_require_config(TBB libtbb-dev)
velobench_require_config(nlohmann_json nlohmann-json3-dev)
velobench_require_config(CLI11 libcli11-dev)
velobench_require_pkgconfig(HWLOC hwloc libhwloc-dev)
velobench_require_pkgconfig(HWY libhwy libhwy-dev)
velobench_require_pkgconfig(PAPI papi libpapi-dev)

find_package(Threads REQUIRED)
