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

# fw::tasks: forEachTask, independent tasks on TBB's threads (TBB comes with Embree's Debian package;
# without it the tasks run in order on the caller).
fw_add_module(tasks STATIC SOURCES src/tasks.cpp PUBLIC_DEPS fw_base)
find_package(TBB QUIET CONFIG)
if(TBB_FOUND)
  target_link_libraries(fw_tasks PRIVATE TBB::tbb)
  target_compile_definitions(fw_tasks PRIVATE FW_HAVE_TBB=1)
endif()
