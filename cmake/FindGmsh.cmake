# SPDX-License-Identifier: GPL-3.0-or-later
# Finds the gmsh SDK (Debian's libgmsh-dev has no CMake config or .pc file). Set GMSH_ROOT to use
# another SDK (for example the PyPI wheel's); its headers and library are then used together.
# Defines Gmsh::Gmsh and Gmsh_VERSION.
set(_gmshRoots ${GMSH_ROOT} $ENV{GMSH_ROOT})
if(_gmshRoots)
    find_path(GMSH_INCLUDE_DIR gmsh.h PATHS ${_gmshRoots} PATH_SUFFIXES include NO_DEFAULT_PATH)
    find_library(GMSH_LIBRARY NAMES gmsh PATHS ${_gmshRoots} PATH_SUFFIXES lib NO_DEFAULT_PATH)
    if(NOT GMSH_LIBRARY)
        file(GLOB _gmshLibs ${_gmshRoots}/lib/libgmsh.so.*)
        if(_gmshLibs)
            list(GET _gmshLibs 0 _gmshLib)
            set(GMSH_LIBRARY ${_gmshLib} CACHE FILEPATH "gmsh library" FORCE)
        endif()
    endif()
else()
    find_path(GMSH_INCLUDE_DIR gmsh.h)
    find_library(GMSH_LIBRARY NAMES gmsh)
endif()
if(GMSH_INCLUDE_DIR AND EXISTS "${GMSH_INCLUDE_DIR}/gmsh.h")
    file(STRINGS "${GMSH_INCLUDE_DIR}/gmsh.h" _gmshVersionLine
         REGEX "^#define GMSH_API_VERSION \"[0-9.]+\"")
    string(REGEX MATCH "[0-9]+\\.[0-9]+(\\.[0-9]+)?" Gmsh_VERSION "${_gmshVersionLine}")
endif()
include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(Gmsh REQUIRED_VARS GMSH_LIBRARY GMSH_INCLUDE_DIR
                                  VERSION_VAR Gmsh_VERSION)
if(Gmsh_FOUND AND NOT TARGET Gmsh::Gmsh)
    add_library(Gmsh::Gmsh UNKNOWN IMPORTED)
    set_target_properties(Gmsh::Gmsh PROPERTIES
        IMPORTED_LOCATION "${GMSH_LIBRARY}"
        INTERFACE_INCLUDE_DIRECTORIES "${GMSH_INCLUDE_DIR}")
endif()
