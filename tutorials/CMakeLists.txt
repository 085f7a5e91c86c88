# SPDX-License-Identifier: GPL-3.0-or-later
# Every tutorial with an Allrun is a smoke test (label `tutorial`): tutorials/Alltest copies it
# into the build tree, caps endTime, runs it and checks its logs.
file(GLOB tutorialDirs LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(case ${tutorialDirs})
    if(NOT IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${case}
       OR NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${case}/Allrun)
        continue()
    endif()
    add_test(NAME tutorial_${case}
             COMMAND ${PROJECT_SOURCE_DIR}/tutorials/Alltest ${case}
                     -dest ${CMAKE_CURRENT_BINARY_DIR}/${case})
    set_tests_properties(tutorial_${case} PROPERTIES
        ENVIRONMENT "PATH=${PROJECT_BINARY_DIR}/bin:$ENV{PATH};MPS_PROJECT_DIR=${PROJECT_SOURCE_DIR};MPS_BUILD_DIR=${PROJECT_BINARY_DIR}"
        LABELS tutorial
        TIMEOUT 600)
endforeach()
