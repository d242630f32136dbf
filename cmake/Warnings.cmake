# og_options: warnings (and sanitizers with OG_SANITIZE) for the project's own targets.
add_library(og_options INTERFACE)
target_compile_options(og_options INTERFACE -Wall -Wextra -Wpedantic)
if(OG_SANITIZE)
  target_compile_options(og_options INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(og_options INTERFACE -fsanitize=address,undefined)
endif()
if(OG_FUZZ)
  # Coverage for libFuzzer in every library; the harnesses link the fuzzer itself.
  target_compile_options(og_options INTERFACE -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
    -fno-omit-frame-pointer -gline-tables-only)
  target_link_options(og_options INTERFACE -fsanitize=address,undefined)
endif()
