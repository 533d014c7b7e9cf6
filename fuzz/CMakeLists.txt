# libFuzzer targets, one per input format (fuzz/README.md). Built only with -DGS_FUZZ=ON.
foreach(t scenario scene params sizing catalogue sweep shard ecu_log hydro_log)
  add_executable(fuzz_${t} fuzz_${t}.cpp)
  target_include_directories(fuzz_${t} PRIVATE ${CMAKE_SOURCE_DIR})
  target_link_libraries(fuzz_${t} PRIVATE gs_machine)
  target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(fuzz_${t} PRIVATE GRADER_SIM_SCENARIOS_DIR="${CMAKE_SOURCE_DIR}/scenarios")
endforeach()
