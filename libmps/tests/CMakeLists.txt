# SPDX-License-Identifier: GPL-3.0-or-later
# One GoogleTest executable per libmps module folder (tests/<module>/*.cpp), label `quick`.
# Files named *Long.cpp form test_<module>_long, label `long` (excluded from CI); files named
# *Validation.cpp form test_<module>_validation, label `validation` (short end-to-end runs with
# acceptance bounds, run in CI).
file(GLOB testModules LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}
     ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(module ${testModules})
    if(NOT IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${module} OR module STREQUAL "data")
        continue()
    endif()
    file(GLOB allSources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/*.cpp)
    set(quickSources)
    set(longSources)
    set(validationSources)
    foreach(source ${allSources})
        if(source MATCHES "Long\\.cpp$")
            list(APPEND longSources ${source})
        elseif(source MATCHES "Validation\\.cpp$")
            list(APPEND validationSources ${source})
        else()
            list(APPEND quickSources ${source})
        endif()
    endforeach()
    foreach(kind quick long validation)
        set(sources ${${kind}Sources})
        if(NOT sources)
            continue()
        endif()
        if(kind STREQUAL "quick")
            set(target test_${module})
        else()
            set(target test_${module}_${kind})
        endif()
        add_executable(${target} ${sources})
        target_link_libraries(${target} PRIVATE mps GTest::gtest GTest::gtest_main)
        target_compile_definitions(${target} PRIVATE
            MPS_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
            MPS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
            MPS_BINARY_DIR="${PROJECT_BINARY_DIR}")
        gtest_discover_tests(${target} PROPERTIES LABELS ${kind} DISCOVERY_TIMEOUT 60)
    endforeach()
endforeach()
