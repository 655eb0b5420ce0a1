# testbed_compile_shaders(<target> <source>...)
# Compiles GLSL sources (paths relative to the calling folder, e.g. forward/forward.frag) to SPIR-V at
# ${TESTBED_SHADER_DIR}/<same relative path>.spv, keeping the folders, at build time with
# glslangValidator, and adds them to <target> (a custom target). A pipeline then names a shader by
# that relative path ("forward/forward.frag"), so two renderers or samples never collide on a file
# name. Includes (#extension GL_GOOGLE_include_directive) resolve against shaders/include.
set(TESTBED_SHADER_DIR ${CMAKE_BINARY_DIR}/shaders CACHE INTERNAL "Where compiled SPIR-V goes")
function(testbed_compile_shaders target)
  set(outputs)
  file(GLOB includes CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/shaders/include/*.glsl)
  foreach(src IN LISTS ARGN)
    set(out ${TESTBED_SHADER_DIR}/${src}.spv)
    get_filename_component(outDir ${out} DIRECTORY)
    add_custom_command(
      OUTPUT ${out}
      COMMAND ${CMAKE_COMMAND} -E make_directory ${outDir}
      COMMAND ${GLSLANG_VALIDATOR} --target-env vulkan1.1 -I${CMAKE_SOURCE_DIR}/shaders/include
              -o ${out} ${CMAKE_CURRENT_SOURCE_DIR}/${src}
      DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${src} ${includes}
      COMMENT "GLSL -> SPIR-V ${src}"
      VERBATIM)
    list(APPEND outputs ${out})
  endforeach()
  add_custom_target(${target} ALL DEPENDS ${outputs})
endfunction()
