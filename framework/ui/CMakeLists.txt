# fw::ui — Dear ImGui over the framework (docs/debugger.md, "Panel"): ImGuiLayer draws ImGui inside
# a subpass of a gpu::RenderPass (its own descriptor pool, the font uploaded once, frames in
# flight; the GLFW backend with a window, caller-set input offscreen) and DebugPanel is the
# debugger's control side, over plain data, returning what the user asked for.
#
# Debian's libimgui-dev ships libimgui.a and the headers, but the GLFW and Vulkan backends only as
# example sources: they are compiled here from the package's path (nothing is copied into the tree).
find_package(PkgConfig REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
set(imgui_backends /usr/share/doc/libimgui-dev/examples/backends)
foreach(backend glfw vulkan)
  if(NOT EXISTS ${imgui_backends}/imgui_impl_${backend}.cpp)
    message(FATAL_ERROR "framework/ui: ${imgui_backends}/imgui_impl_${backend}.cpp not found: "
                        "install Debian's libimgui-dev (scripts/install-deps.sh)")
  endif()
endforeach()

# The two backends, as the package ships them: no project warnings on code that is not ours.
add_library(fw_imgui_backends STATIC ${imgui_backends}/imgui_impl_glfw.cpp ${imgui_backends}/imgui_impl_vulkan.cpp)
target_include_directories(fw_imgui_backends SYSTEM PUBLIC ${IMGUI_INCLUDEDIR}/backends)
target_link_libraries(fw_imgui_backends PUBLIC PkgConfig::IMGUI Vulkan::Vulkan glfw)

fw_add_module(ui
  SOURCES src/imgui_layer.cpp src/debug_panel.cpp src/panel_tables.cpp src/panel_rows.cpp src/debugger_panel.cpp
  PUBLIC_DEPS fw_core fw_gpu fw_debug fw_world glm::glm
  PRIVATE_DEPS fw_imgui_backends fw_base)
# ImGui itself is public: a caller may draw its own widgets in the layer's frames, and the tests
# read ImGui's own state (window rectangles).
target_link_libraries(fw_ui PUBLIC PkgConfig::IMGUI)
