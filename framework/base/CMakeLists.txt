# fw::base: the few plain types every module shares, so that collision, scene and gpu need not reach
# into each other or into core: fw::Error (every library failure) and fw::MeshData (a triangle mesh
# as plain data). Header-only, no Vulkan.
add_library(fw_base INTERFACE)
add_library(fw::base ALIAS fw_base)
target_include_directories(fw_base INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(fw_base INTERFACE glm::glm)

# fw::json: the JSON reader with path-carrying typed getters and the one error dialect
# ("FILE: /json/pointer: expected ..., got ..."), shared by the shape codec and the scene loader.
fw_add_module(json STATIC SOURCES src/json_reader.cpp PUBLIC_DEPS fw_base nlohmann_json::nlohmann_json glm::glm)
