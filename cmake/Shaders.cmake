# testbed_compile_shaders(<target> <source>...)
# Compiles GLSL sources (shaders/<name>.<stage>) to SPIR-V in ${TESTBED_SHADER_DIR}/<name>.<stage>.spv
# at build time with glslangValidator, and adds them to <target> (a custom target). Includes
# (#extension GL_GOOGLE_include_directive) resolve against shaders/include.
set(TESTBED_SHADER_DIR ${CMAKE_BINARY_DIR}/shaders CACHE INTERNAL "Where compiled SPIR-V goes")
function(testbed_compile_shaders target)
  set(outputs)
  foreach(src IN LISTS ARGN)
    get_filename_component(name ${src} NAME)
    set(out ${TESTBED_SHADER_DIR}/${name}.spv)
    file(GLOB includes CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/shaders/include/*.glsl)
    add_custom_command(
      OUTPUT ${out}
      COMMAND ${CMAKE_COMMAND} -E make_directory ${TESTBED_SHADER_DIR}
      COMMAND ${GLSLANG_VALIDATOR} --target-env vulkan1.1 -I${CMAKE_SOURCE_DIR}/shaders/include
              -o ${out} ${CMAKE_CURRENT_SOURCE_DIR}/${src}
      DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${src} ${includes}
      COMMENT "GLSL -> SPIR-V ${name}"
      VERBATIM)
    list(APPEND outputs ${out})
  endforeach()
  add_custom_target(${target} ALL DEPENDS ${outputs})
endfunction()
