add_executable(og og/main.cpp)
target_link_libraries(og PRIVATE og_gallery og_app og_options)
# User scenes are shared objects that resolve the library's symbols from this program: it exports
# its symbols and holds every object of the layers, whether the gallery uses it or not.
set(og_layers og_app og_render og_solids og_geometry og_draw og_fractals og_core)
set(og_archives)
foreach(layer IN LISTS og_layers)
  list(APPEND og_archives $<TARGET_FILE:${layer}>)
endforeach()
target_link_options(og PRIVATE "LINKER:--whole-archive" ${og_archives} "LINKER:--no-whole-archive")
set_target_properties(og PROPERTIES ENABLE_EXPORTS ON RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
