# SPDX-License-Identifier: GPL-3.0-or-later
# Finds CHOLMOD (SuiteSparse). SuiteSparse >= 7 ships a CMake config; Debian 12's 5.12 does not,
# so fall back to locating the header and the libraries. Defines SuiteSparse::CHOLMOD.
find_package(CHOLMOD CONFIG QUIET)
if(TARGET SuiteSparse::CHOLMOD)
    set(CHOLMOD_FOUND TRUE)
    return()
endif()
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse)
set(_cholmodVars)
foreach(_l cholmod amd camd colamd ccolamd suitesparseconfig)
    string(TOUPPER ${_l} _L)
    find_library(${_L}_LIBRARY NAMES ${_l})
    list(APPEND _cholmodVars ${_L}_LIBRARY)
endforeach()
find_package(LAPACK QUIET)
include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(CHOLMOD REQUIRED_VARS CHOLMOD_INCLUDE_DIR ${_cholmodVars})
if(CHOLMOD_FOUND AND NOT TARGET SuiteSparse::CHOLMOD)
    add_library(SuiteSparse::CHOLMOD UNKNOWN IMPORTED)
    set(_deps ${AMD_LIBRARY} ${CAMD_LIBRARY} ${COLAMD_LIBRARY} ${CCOLAMD_LIBRARY}
        ${SUITESPARSECONFIG_LIBRARY})
    if(LAPACK_FOUND)
        list(APPEND _deps ${LAPACK_LIBRARIES})
    endif()
    set_target_properties(SuiteSparse::CHOLMOD PROPERTIES
        IMPORTED_LOCATION "${CHOLMOD_LIBRARY}"
        INTERFACE_INCLUDE_DIRECTORIES "${CHOLMOD_INCLUDE_DIR}"
        INTERFACE_LINK_LIBRARIES "${_deps}")
endif()
