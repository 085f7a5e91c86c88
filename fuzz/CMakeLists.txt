# SPDX-License-Identifier: GPL-3.0-or-later
# libFuzzer harnesses (option MPS_BUILD_FUZZERS, clang only): fuzzDictionary, fuzzParticleFile.
# The whole project is then built with -fsanitize=fuzzer-no-link,address,undefined (see the top
# CMakeLists.txt) so that libFuzzer sees the library's coverage; fuzz/Allrun builds and runs them.
foreach(harness fuzzDictionary fuzzParticleFile)
    add_executable(${harness} ${harness}.cpp)
    target_link_libraries(${harness} PRIVATE mps)
    target_link_options(${harness} PRIVATE -fsanitize=fuzzer)
endforeach()
