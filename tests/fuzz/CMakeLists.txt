# libFuzzer harnesses (OG_FUZZ=ON, clang; the libraries with ASan + UBSan): one for each input
# opengeom reads from outside. Each harness is a ctest test running it for OG_FUZZ_SECONDS from its
# corpus (corpus/<name>/) through scripts/fuzz, which also runs them long (tests/fuzz/README.md).
set(OG_FUZZ_SECONDS 30 CACHE STRING "Seconds each harness runs as a test")
set(og_fuzz_harnesses command_line constructions frame_codec lsystem model_file png text)
foreach(name IN LISTS og_fuzz_harnesses)
  add_executable(og_fuzz_${name} ${name}_fuzz.cpp)
  target_include_directories(og_fuzz_${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/geometry)
  target_link_libraries(og_fuzz_${name} PRIVATE og_app og_options)
  target_link_options(og_fuzz_${name} PRIVATE -fsanitize=fuzzer)
  add_test(NAME fuzz_${name} COMMAND ${PROJECT_SOURCE_DIR}/scripts/fuzz run ${name} ${OG_FUZZ_SECONDS})
  set_tests_properties(fuzz_${name} PROPERTIES LABELS fuzz TIMEOUT 600
    ENVIRONMENT "OG_FUZZ_BUILD=${PROJECT_BINARY_DIR}")
endforeach()
