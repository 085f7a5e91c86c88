# SPDX-License-Identifier: GPL-3.0-or-later
# libmps: one folder per concept of the method. Sources are picked up per module so that a new
# file in a module needs no edit here.
set(mpsModules core dictionary particles kernel neighbour operators pressure boundary scheme time
    io sampling geometry simulation)
set(mpsSources)
foreach(module ${mpsModules})
    file(GLOB moduleSources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/*.cpp)
    list(APPEND mpsSources ${moduleSources})
endforeach()

add_library(mps STATIC ${mpsSources})
# The neighbour search's two versions must give the same distances bit for bit
# (neighbour/neighboursInReach.hpp): no multiply-add fused in one and not the other.
set_source_files_properties(neighbour/neighboursInReach.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
target_include_directories(mps PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mps
    PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX yaml-cpp
    PRIVATE SuiteSparse::CHOLMOD VTK::CommonCore VTK::CommonDataModel VTK::IOXML Gmsh::Gmsh)
vtk_module_autoinit(TARGETS mps MODULES VTK::CommonCore VTK::CommonDataModel VTK::IOXML)
