# SPDX-License-Identifier: GPL-3.0-or-later
# Each application is applications/<name>/main.cpp (plus any sources beside it).
file(GLOB applicationDirs LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}
     ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(app ${applicationDirs})
    if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${app} AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${app}/main.cpp)
        file(GLOB appSources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${app}/*.cpp)
        add_executable(${app} ${appSources})
        target_link_libraries(${app} PRIVATE mps)
        set_target_properties(${app} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
    endif()
endforeach()
