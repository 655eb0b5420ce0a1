// A plug-in loaded in this process (see fw/plugin/plugin.hpp).
#include "abi_v1.hpp"
#include "fw/base/error.hpp"
#include "fw/plugin/plugin.hpp"

#include <dlfcn.h>

#include <filesystem>
#include <utility>
#include <vector>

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
  if (version != 1 && version != TESTBED_COLLIDER_ABI_VERSION) {
    throw fw::Error("plug-in " + path + ": ABI version " + std::to_string(version) + ", the testbed needs 1 or " +
                    std::to_string(TESTBED_COLLIDER_ABI_VERSION) +
                    " (rebuild it against this testbed's include/testbed/collider_plugin.h)");
  }
  lib.abi_ = version;
  lib.collide_ = reinterpret_cast<testbed_collide_fn>(dlsym(handle, "testbed_collide"));
  if (!lib.collide_)
    throw fw::Error("plug-in " + path +
                    ": no testbed_collide() exported (it must be extern \"C\" with default visibility)");
  lib.batch_ = reinterpret_cast<testbed_collide_batch_fn>(dlsym(handle, "testbed_collide_batch"));
  // testbed_contact is part of version 2: a version 1 plug-in's symbol of that name is not it.
  if (version >= 2) lib.contact_ = reinterpret_cast<testbed_contact_fn>(dlsym(handle, "testbed_contact"));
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
      abi_(other.abi_),
      collide_(other.collide_),
      batch_(other.batch_),
      contact_(other.contact_),
      name_(std::move(other.name_)),
      version_(std::move(other.version_)) {}

Library& Library::operator=(Library&& other) noexcept {
  if (this != &other) {
    if (handle_) dlclose(handle_);
    handle_ = std::exchange(other.handle_, nullptr);
    abi_ = other.abi_;
    collide_ = other.collide_;
    batch_ = other.batch_;
    contact_ = other.contact_;
    name_ = std::move(other.name_);
    version_ = std::move(other.version_);
  }
  return *this;
}

Library::~Library() {
  if (handle_) dlclose(handle_);
}

// A version 1 plug-in was compiled against the version 1 layout: it gets a copy in that layout
// (the pointer casts below are the ABI boundary: it reads them as its own testbed_shape).
int Library::collide(const testbed_shape* a, const testbed_shape* b) const {
  if (abi_ != 1) return collide_(a, b);
  const detail::TreeV1 ta(a), tb(b);
  if (!ta.supported() || !tb.supported()) return TESTBED_COLLIDE_UNSUPPORTED;
  return collide_(reinterpret_cast<const testbed_shape*>(ta.root()), reinterpret_cast<const testbed_shape*>(tb.root()));
}

int Library::collideBatch(const testbed_pair* pairs, unsigned long count, int* answers) const {
  if (abi_ != 1) return batch_(pairs, count, answers);
  // The pairs a version 1 plug-in can read go to its batch entry; the others are unsupported.
  std::vector<detail::TreeV1> trees;
  std::vector<testbed_pair> supported;
  std::vector<unsigned long> where;
  trees.reserve(2 * count);
  for (unsigned long i = 0; i < count; ++i) {
    trees.emplace_back(pairs[i].a);
    trees.emplace_back(pairs[i].b);
    answers[i] = TESTBED_COLLIDE_UNSUPPORTED;
    if (!trees[2 * i].supported() || !trees[2 * i + 1].supported()) continue;
    supported.push_back({reinterpret_cast<const testbed_shape*>(trees[2 * i].root()),
                         reinterpret_cast<const testbed_shape*>(trees[2 * i + 1].root())});
    where.push_back(i);
  }
  std::vector<int> got(supported.size(), 0);
  const int status = supported.empty() ? 0 : batch_(supported.data(), supported.size(), got.data());
  for (std::size_t k = 0; k < where.size(); ++k) answers[where[k]] = got[k];
  return status;
}

int Library::contact(const testbed_shape* a, const testbed_shape* b, testbed_contact_result* out) const {
  *out = testbed_contact_result{};
  return contact_(a, b, out);
}

int Library::collide(const fw::collision::Collider& a, const fw::collision::Collider& b) const {
  const CShapeTree ta(a), tb(b);
  return collide_(ta.root(), tb.root());
}

}  // namespace fw::plugin
