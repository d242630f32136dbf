# The fuzz harnesses: one for each input opengeom reads from outside (tests/fuzz/README.md).
set(og_fuzz_harnesses command_line constructions frame_codec lsystem model_file png text)

# Their inputs: the corpus, and the inputs of the bugs they found.
function(og_fuzz_inputs name result)
  set(inputs ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
    list(APPEND inputs ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
  endif()
  set(${result} ${inputs} PARENT_SCOPE)
endfunction()

if(OG_FUZZ)
  # libFuzzer (clang; the libraries with ASan + UBSan): each harness is a ctest test running it for
  # OG_FUZZ_SECONDS from its inputs through scripts/fuzz, which also runs them long.
  set(OG_FUZZ_SECONDS 30 CACHE STRING "Seconds each harness runs as a test")
  foreach(name IN LISTS og_fuzz_harnesses)
    add_executable(og_fuzz_${name} ${name}_fuzz.cpp)
    target_include_directories(og_fuzz_${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/geometry)
    target_link_libraries(og_fuzz_${name} PRIVATE og_app og_options)
    target_link_options(og_fuzz_${name} PRIVATE -fsanitize=fuzzer)
    add_test(NAME fuzz_${name} COMMAND ${PROJECT_SOURCE_DIR}/scripts/fuzz run ${name} ${OG_FUZZ_SECONDS})
    set_tests_properties(fuzz_${name} PROPERTIES LABELS fuzz TIMEOUT 600
      ENVIRONMENT "OG_FUZZ_BUILD=${PROJECT_BINARY_DIR}")
  endforeach()
  return()
endif()

# In the main build, each harness replays its inputs once (replay_main.cpp), so the findings stay
# fixed without clang. FuzzedDataProvider.h comes with clang; only that header is copied, since
# clang's other headers must not shadow the compiler's own.
file(GLOB og_fuzzed_data_provider /usr/lib/llvm-*/lib/clang/*/include/fuzzer/FuzzedDataProvider.h)
if(NOT og_fuzzed_data_provider)
  message(STATUS "fuzz replays skipped: no fuzzer/FuzzedDataProvider.h (Debian package libclang-rt-14-dev)")
  return()
endif()
list(GET og_fuzzed_data_provider 0 og_fuzzed_data_provider)
configure_file(${og_fuzzed_data_provider} ${CMAKE_CURRENT_BINARY_DIR}/include/fuzzer/FuzzedDataProvider.h COPYONLY)
foreach(name IN LISTS og_fuzz_harnesses)
  add_executable(og_fuzz_replay_${name} ${name}_fuzz.cpp replay_main.cpp)
  target_include_directories(og_fuzz_replay_${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/geometry
    ${CMAKE_CURRENT_BINARY_DIR}/include)
  target_link_libraries(og_fuzz_replay_${name} PRIVATE og_app og_options)
  og_fuzz_inputs(${name} inputs)
  set(dict)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${name}.dict)
    set(dict -dict=${CMAKE_CURRENT_SOURCE_DIR}/${name}.dict)
  endif()
  add_test(NAME fuzz_replay_${name} COMMAND og_fuzz_replay_${name} ${dict} ${inputs})
  set_tests_properties(fuzz_replay_${name} PROPERTIES LABELS fuzz_replay TIMEOUT 300)
endforeach()
