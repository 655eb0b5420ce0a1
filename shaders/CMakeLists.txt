# Every *.vert / *.frag / *.comp under shaders/ (one level of sample folders allowed) becomes
# build/<preset>/shaders/<file>.spv. The framework finds them through TESTBED_SHADER_DIR.
file(GLOB_RECURSE glsl RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} CONFIGURE_DEPENDS
     *.vert *.frag *.comp *.geom)
testbed_compile_shaders(testbed_shaders ${glsl})
