// A collider plug-in (include/testbed/collider_plugin.h) seen from the testbed: the C shapes of a
// Collider tree, the library loaded in this process (Library: no isolation, for the fuzzer), and the
// library run in a worker process (IsolatedPlugin: what `testbed collide` and `pairs` use).
//
// Isolation (IsolatedPlugin): fork() without exec; the child dlopens the library, checks the ABI
// version and answers requests over a socketpair (a bidirectional pipe; MSG_NOSIGNAL, so a dead
// worker never raises SIGPIPE in the testbed). One worker answers many cases. Every answer has a
// watchdog: the host waits at most `timeout` per case (poll), then kills the worker (SIGKILL). A
// crash (the socket closes; waitpid names the signal or exit status), a hang or a garbage answer (not
// 0, 1 or TESTBED_COLLIDE_UNSUPPORTED) fails that case only: the worker is restarted and the next
// case goes to the fresh one. With the optional batch entry point, cases go in batches of
// `batchSize`; a batch that fails in any way is answered again one case at a time, so the failure
// is pinned to its case.
#pragma once

#include "fw/collision/collider.hpp"
#include "fw/differential/answer.hpp"
#include "testbed/collider_plugin.h"

#include <chrono>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <utility>
#include <vector>

namespace fw::plugin {

/// The C shapes of one Collider tree. nodes[0] is the root; the children of every bvh node are
/// consecutive (breadth-first layout), and `children` pointers point into `nodes`.
class CShapeTree {
 public:
  /// Converts the tree with an explicit queue (no recursion on depth).
  explicit CShapeTree(const fw::collision::Collider& root);
  CShapeTree(const CShapeTree& other);
  CShapeTree& operator=(const CShapeTree& other);
  CShapeTree(CShapeTree&&) noexcept = default;
  CShapeTree& operator=(CShapeTree&&) noexcept = default;

  /// The root shape (valid while this tree lives and is not modified).
  [[nodiscard]] const testbed_shape* root() const { return nodes_.data(); }
  /// All nodes, breadth-first.
  [[nodiscard]] std::span<const testbed_shape> nodes() const { return nodes_; }
  /// Index of the first child of node i in nodes() (0 when it has none).
  [[nodiscard]] std::uint32_t firstChild(std::size_t i) const { return first_[i]; }
  /// Rebuilds from raw nodes and first-child indices (what the worker receives); pointers relinked.
  static CShapeTree fromWire(std::vector<testbed_shape> nodes, std::vector<std::uint32_t> first);

 private:
  CShapeTree() = default;
  void relink();
  std::vector<testbed_shape> nodes_;
  std::vector<std::uint32_t> first_;
};

/// Maps a raw plug-in return value to an Answer (0, 1, -1 are verdicts; anything else garbage).
[[nodiscard]] fw::differential::Answer fromReturnValue(int value);

/// A plug-in loaded in this process: no isolation (a crash is this process's crash). The fuzzer uses
/// it, where a crash is a finding. Throws fw::Error when the file does not load, a required symbol
/// is missing or the ABI version differs.
class Library {
 public:
  /// dlopen(path), then the symbols and the version check.
  [[nodiscard]] static Library open(const std::string& path);
  Library(Library&& other) noexcept;
  Library& operator=(Library&& other) noexcept;
  Library(const Library&) = delete;
  Library& operator=(const Library&) = delete;
  ~Library();

  /// The plug-in's raw answer for one pair.
  [[nodiscard]] int collide(const testbed_shape* a, const testbed_shape* b) const { return collide_(a, b); }
  /// The raw answer for colliders (converted to C shapes first).
  [[nodiscard]] int collide(const fw::collision::Collider& a, const fw::collision::Collider& b) const;
  /// The batch entry point, or nullptr when the plug-in has none.
  [[nodiscard]] testbed_collide_batch_fn batch() const { return batch_; }
  /// testbed_collider_name(), else the file name without "lib" and extension.
  [[nodiscard]] const std::string& name() const { return name_; }
  /// testbed_collider_version(), else "".
  [[nodiscard]] const std::string& version() const { return version_; }

 private:
  Library() = default;
  void* handle_ = nullptr;
  testbed_collide_fn collide_ = nullptr;
  testbed_collide_batch_fn batch_ = nullptr;
  std::string name_, version_;
};

/// Settings of the isolated worker.
struct WorkerOptions {
  std::chrono::milliseconds timeout{2000};  ///< watchdog per case (a batch gets count * timeout)
  std::size_t batchSize = 64;               ///< cases per request when the plug-in has a batch entry
};

/// A plug-in running in a worker process (see the top of this file).
class IsolatedPlugin {
 public:
  /// Starts the first worker and waits for its handshake; throws fw::Error with the reason when the
  /// library does not load, lacks testbed_collide / testbed_collider_abi_version, reports another ABI
  /// version, or crashes or hangs while loading.
  IsolatedPlugin(std::string path, WorkerOptions options = {});
  ~IsolatedPlugin();
  IsolatedPlugin(const IsolatedPlugin&) = delete;
  IsolatedPlugin& operator=(const IsolatedPlugin&) = delete;

  /// One answer per pair, in order. Failures are answers (never exceptions).
  [[nodiscard]] std::vector<fw::differential::Answer> answer(std::span<const fw::differential::ColliderPair> pairs);
  /// One pair.
  [[nodiscard]] fw::differential::Answer answer(const fw::collision::Collider& a, const fw::collision::Collider& b);

  /// The plug-in's name (testbed_collider_name or the file name).
  [[nodiscard]] const std::string& name() const { return name_; }
  /// The plug-in's version string ("" if it has none).
  [[nodiscard]] const std::string& version() const { return version_; }
  /// How many times a worker was started (1 + restarts after failures).
  [[nodiscard]] int workersStarted() const { return started_; }

 private:
  struct Worker;
  void start();
  void stop();
  /// Answers pairs[begin, end) one request; fills out; returns how many got an answer before a
  /// failure (the failing one included, marked as failed), or all.
  std::size_t runRequest(std::span<const fw::differential::ColliderPair> pairs, bool asBatch,
                         std::vector<fw::differential::Answer>& out);

  std::string path_;
  WorkerOptions options_;
  std::string name_, version_;
  bool hasBatch_ = false;
  int started_ = 0;
  std::unique_ptr<Worker> worker_;
};

}  // namespace fw::plugin
