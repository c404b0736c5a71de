# SPDX-License-Identifier: GPL-3.0-or-later
# One libFuzzer executable per decoder (clang only; configure with -DBRAKELAB_FUZZ=ON, which
# also turns on ASan and UBSan). docs/fuzzing.md.
foreach(_fmt Csv Nmea Ubx Novatel Vbo Mixed Vbb Sbf Unicore)
    string(TOLOWER ${_fmt} _name)
    add_executable(fuzz_${_name} fuzz_decoder.cpp)
    target_compile_definitions(fuzz_${_name} PRIVATE BRAKELAB_FUZZ_FORMAT=${_fmt})
    target_compile_options(fuzz_${_name} PRIVATE -fsanitize=fuzzer)
    target_link_options(fuzz_${_name} PRIVATE -fsanitize=fuzzer)
    target_link_libraries(fuzz_${_name} PRIVATE brakelab_core)
    set_target_properties(fuzz_${_name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/fuzz")
endforeach()
