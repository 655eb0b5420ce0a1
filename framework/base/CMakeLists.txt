# fw::base: the few plain types every module shares, so that collision, scene and gpu need not reach
# into each other or into core: fw::Error (every library failure) and fw::MeshData (a triangle mesh
# as plain data). Header-only, no Vulkan.
add_library(fw_base INTERFACE)
add_library(fw::base ALIAS fw_base)
target_include_directories(fw_base INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(fw_base INTERFACE glm::glm)
