# Every *.vert / *.frag / *.comp / *.geom under shaders/<renderer or sample>/ becomes
# build/<preset>/shaders/<renderer or sample>/<file>.spv (the folders are kept, so pipelines name
# "forward/forward.frag"). shaders/include/ holds what they #include; shaders/tests/ what the tests use.
# The framework finds the output through TESTBED_SHADER_DIR.
file(GLOB_RECURSE glsl RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} CONFIGURE_DEPENDS
     *.vert *.frag *.comp *.geom)
list(FILTER glsl EXCLUDE REGEX "^include/")
testbed_compile_shaders(testbed_shaders ${glsl})
