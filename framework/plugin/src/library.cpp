// A plug-in loaded in this process (see fw/plugin/plugin.hpp).
#include "fw/base/error.hpp"
#include "fw/plugin/plugin.hpp"

#include <dlfcn.h>

#include <filesystem>
#include <utility>

namespace fw::plugin {

Library Library::open(const std::string& path) {
  // RTLD_LOCAL: the plug-in's own symbols never interpose on the testbed's (and vice versa).
  // A bare file name means the file here, not a search of the library path.
  const std::string file = path.find('/') == std::string::npos && std::filesystem::exists(path) ? "./" + path : path;
  void* handle = dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    const char* why = dlerror();
    throw fw::Error("plug-in " + path + ": cannot load (" + (why ? why : "unknown reason") + ")");
  }
  Library lib;
  lib.handle_ = handle;  // from here the destructor closes it, also when a check below throws
  const auto versionFn =
      reinterpret_cast<testbed_collider_abi_version_fn>(dlsym(handle, "testbed_collider_abi_version"));
  if (!versionFn) {
    throw fw::Error("plug-in " + path +
                    ": no testbed_collider_abi_version() (write TESTBED_COLLIDER_PLUGIN_VERSION once in its source)");
  }
  const unsigned long version = versionFn();
  if (version != TESTBED_COLLIDER_ABI_VERSION) {
    throw fw::Error("plug-in " + path + ": ABI version " + std::to_string(version) + ", the testbed needs " +
                    std::to_string(TESTBED_COLLIDER_ABI_VERSION) +
                    " (rebuild it against this testbed's include/testbed/collider_plugin.h)");
  }
  lib.collide_ = reinterpret_cast<testbed_collide_fn>(dlsym(handle, "testbed_collide"));
  if (!lib.collide_)
    throw fw::Error("plug-in " + path +
                    ": no testbed_collide() exported (it must be extern \"C\" with default visibility)");
  lib.batch_ = reinterpret_cast<testbed_collide_batch_fn>(dlsym(handle, "testbed_collide_batch"));
  if (const auto nameFn = reinterpret_cast<testbed_collider_name_fn>(dlsym(handle, "testbed_collider_name"))) {
    if (const char* n = nameFn()) lib.name_ = n;
  }
  if (lib.name_.empty()) {
    lib.name_ = std::filesystem::path(path).stem().string();
    if (lib.name_.starts_with("lib")) lib.name_.erase(0, 3);
  }
  if (const auto versionStrFn = reinterpret_cast<testbed_collider_name_fn>(dlsym(handle, "testbed_collider_version"))) {
    if (const char* v = versionStrFn()) lib.version_ = v;
  }
  return lib;
}

Library::Library(Library&& other) noexcept
    : handle_(std::exchange(other.handle_, nullptr)),
      collide_(other.collide_),
      batch_(other.batch_),
      name_(std::move(other.name_)),
      version_(std::move(other.version_)) {}

Library& Library::operator=(Library&& other) noexcept {
  if (this != &other) {
    if (handle_) dlclose(handle_);
    handle_ = std::exchange(other.handle_, nullptr);
    collide_ = other.collide_;
    batch_ = other.batch_;
    name_ = std::move(other.name_);
    version_ = std::move(other.version_);
  }
  return *this;
}

Library::~Library() {
  if (handle_) dlclose(handle_);
}

int Library::collide(const fw::collision::Collider& a, const fw::collision::Collider& b) const {
  const CShapeTree ta(a), tb(b);
  return collide_(ta.root(), tb.root());
}

}  // namespace fw::plugin
