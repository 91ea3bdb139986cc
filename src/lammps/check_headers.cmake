# shockchain_lammps_check_headers(SRC LIB PKG_VERSION INCLUDE_DIR OUT_VERSION)
#
# Fails (FATAL_ERROR) unless the LAMMPS source tree SRC (a folder with src/) is that of the installed
# library: the version string of SRC/src/version.h ("29 Sep 2021 - Update 2") must equal the one compiled
# into the library LIB, its date (yyyymmdd) the version PKG_VERSION of the CMake package LAMMPS, and every
# header in INCLUDE_DIR (what liblammps-dev installs) must be byte-identical to its copy in SRC/src.
# Sets OUT_VERSION to the version string. Used by src/lammps/CMakeLists.txt at configure time, and in
# script mode by the test lammps_configure_rejects_mismatched_headers (verification/lammps/).
function(shockchain_lammps_check_headers src lib pkg_version inc out_version)
  file(STRINGS "${src}/src/version.h" _v REGEX "#define LAMMPS_VERSION ")
  file(STRINGS "${src}/src/version.h" _u REGEX "#define LAMMPS_UPDATE ")
  string(REGEX REPLACE ".*\"(.*)\".*" "\\1" _hver "${_v}")
  set(_hstr "${_hver}")
  if(_u)
    string(REGEX REPLACE ".*\"(.*)\".*" "\\1" _hupd "${_u}")
    string(APPEND _hstr " - ${_hupd}")
  endif()
  file(STRINGS "${lib}" _lstr REGEX "^Large-scale Atomic/Molecular Massively Parallel Simulator - " LIMIT_COUNT 1)
  string(REPLACE "Large-scale Atomic/Molecular Massively Parallel Simulator - " "" _lstr "${_lstr}")
  string(STRIP "${_lstr}" _lstr)
  if(NOT _lstr STREQUAL _hstr)
    message(FATAL_ERROR "shockchain-lmp: the LAMMPS source headers in ${src}/src are version '${_hstr}', the installed "
                        "library ${lib} is '${_lstr}': they do not match. Fetch the matching source "
                        "(tests/install_deps.sh as root) or point -DSHOCKCHAIN_LAMMPS_SOURCE_DIR at it.")
  endif()
  # The same date as the CMake package's version (yyyymmdd).
  string(REGEX MATCH "^([0-9]+) ([A-Za-z]+) ([0-9]+)$" _m "${_hver}")
  set(_months Jan Feb Mar Apr May Jun Jul Aug Sep Oct Nov Dec)
  list(FIND _months "${CMAKE_MATCH_2}" _mi)
  math(EXPR _mi "${_mi} + 1")
  set(_day "${CMAKE_MATCH_1}")
  string(LENGTH "${_day}" _dl)
  if(_dl EQUAL 1)
    set(_day "0${_day}")
  endif()
  if(_mi LESS 10)
    set(_mi "0${_mi}")
  endif()
  set(_hnum "${CMAKE_MATCH_3}${_mi}${_day}")
  if(NOT _hnum STREQUAL pkg_version)
    message(FATAL_ERROR "shockchain-lmp: the LAMMPS source headers in ${src}/src are version ${_hnum} ('${_hver}'), "
                        "the installed CMake package LAMMPS is ${pkg_version}: they do not match.")
  endif()
  file(GLOB _installed "${inc}/*.h")
  foreach(_h IN LISTS _installed)
    get_filename_component(_name "${_h}" NAME)
    if(NOT EXISTS "${src}/src/${_name}")
      message(FATAL_ERROR "shockchain-lmp: ${_h} has no copy in ${src}/src: not the matching LAMMPS source")
    endif()
    file(SHA256 "${_h}" _a)
    file(SHA256 "${src}/src/${_name}" _b)
    if(NOT _a STREQUAL _b)
      message(FATAL_ERROR "shockchain-lmp: ${_h} differs from ${src}/src/${_name}: not the matching LAMMPS source")
    endif()
  endforeach()
  set(${out_version} "${_hstr}" PARENT_SCOPE)
endfunction()

# Script mode: cmake -DSRC=... -DLIB=... -DPKG=... -DINC=... -P check_headers.cmake
if(CMAKE_SCRIPT_MODE_FILE STREQUAL CMAKE_CURRENT_LIST_FILE)
  shockchain_lammps_check_headers("${SRC}" "${LIB}" "${PKG}" "${INC}" _ver)
  message(STATUS "headers match: ${_ver}")
endif()
