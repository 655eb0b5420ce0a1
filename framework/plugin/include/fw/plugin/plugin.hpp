// A collider plug-in (include/testbed/collider_plugin.h) seen from the testbed: the C shapes of a
// Collider tree, the library loaded in this process (Library: no isolation, for the fuzzer), and the
// library run in a worker process (IsolatedPlugin: what `testbed collide` and `pairs` use).
//
// Isolation (IsolatedPlugin): fork() without exec; the child dlopens the library, checks the ABI
// version and answers requests over a socketpair (a bidirectional pipe; MSG_NOSIGNAL, so a dead
// worker never raises SIGPIPE in the testbed). One worker answers many cases. Every answer has a
// watchdog: the host waits at most `timeout` per case (poll), then kills the worker (SIGKILL). A
// crash (the socket closes; waitpid names the signal or exit status), a hang or a garbage answer (not
// 0, 1 or TESTBED_COLLIDE_UNSUPPORTED; for a contact also a non-finite number, a negative depth or
// distance, a normal that is not unit) fails that case only: the worker is restarted and the next
// case goes to the fresh one. With the optional batch entry point, cases go in batches of
// `batchSize`; a batch that fails in any way is answered again one case at a time, so the failure
// is pinned to its case. Contacts (testbed_contact, ABI 2) go one case at a time.
//
// ABI versions: the loader accepts 1 and 2 (TESTBED_COLLIDER_ABI_VERSION); a version 1 plug-in is
// handed its own shape layout (src/abi_v1.hpp), never a hull or a cylinder (those pairs are
// unsupported for it), and has no contact entry point.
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
/// consecutive (breadth-first layout), and `children` pointers point into `nodes`; a hull's points
/// lie in points(), node after node.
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
  /// Every hull point of the tree (x, y, z each), in node order.
  [[nodiscard]] std::span<const float> points() const { return points_; }
  /// Rebuilds from raw nodes, first-child indices and points (what the worker receives); pointers
  /// relinked (a node whose children or points the message does not hold gets none).
  static CShapeTree fromWire(std::vector<testbed_shape> nodes, std::vector<std::uint32_t> first,
                             std::vector<float> points);

 private:
  CShapeTree() = default;
  void relink();
  std::vector<testbed_shape> nodes_;
  std::vector<std::uint32_t> first_;
  std::vector<float> points_;
};

/// Maps a raw plug-in return value to an Answer (0, 1, -1 are verdicts; anything else garbage).
[[nodiscard]] fw::differential::Answer fromReturnValue(int value);
/// Maps testbed_contact's return value and result to a contact answer (garbage: another return
/// value, a non-finite number (a distance may be +inf: to an empty bvh), a negative depth or distance,
/// a normal not unit within 1e-6).
[[nodiscard]] fw::differential::ContactAnswer fromContactValue(int value, const testbed_contact_result& r);

/// A plug-in loaded in this process: no isolation (a crash is this process's crash). The fuzzer uses
/// it, where a crash is a finding. Throws fw::Error when the file does not load, a required symbol
/// is missing or the ABI version is neither 1 nor 2. Every call takes the version 2 layout and
/// converts it for a version 1 plug-in.
class Library {
 public:
  /// dlopen(path), then the symbols and the version check.
  [[nodiscard]] static Library open(const std::string& path);
  Library(Library&& other) noexcept;
  Library& operator=(Library&& other) noexcept;
  Library(const Library&) = delete;
  Library& operator=(const Library&) = delete;
  ~Library();

  /// The plug-in's raw answer for one pair (TESTBED_COLLIDE_UNSUPPORTED, uncalled, for a type its
  /// ABI version does not know).
  [[nodiscard]] int collide(const testbed_shape* a, const testbed_shape* b) const;
  /// The raw answer for colliders (converted to C shapes first).
  [[nodiscard]] int collide(const fw::collision::Collider& a, const fw::collision::Collider& b) const;
  /// True when the plug-in exports testbed_collide_batch.
  [[nodiscard]] bool hasBatch() const { return batch_ != nullptr; }
  /// testbed_collide_batch's status (answers[i] for each pair); only when hasBatch().
  [[nodiscard]] int collideBatch(const testbed_pair* pairs, unsigned long count, int* answers) const;
  /// True when the plug-in exports testbed_contact (ABI 2).
  [[nodiscard]] bool hasContact() const { return contact_ != nullptr; }
  /// testbed_contact's raw return value, *out zeroed first; only when hasContact().
  [[nodiscard]] int contact(const testbed_shape* a, const testbed_shape* b, testbed_contact_result* out) const;
  /// The ABI version the plug-in reports (1 or 2).
  [[nodiscard]] unsigned long abiVersion() const { return abi_; }
  /// testbed_collider_name(), else the file name without "lib" and extension.
  [[nodiscard]] const std::string& name() const { return name_; }
  /// testbed_collider_version(), else "".
  [[nodiscard]] const std::string& version() const { return version_; }

 private:
  Library() = default;
  void* handle_ = nullptr;
  unsigned long abi_ = 0;
  testbed_collide_fn collide_ = nullptr;
  testbed_collide_batch_fn batch_ = nullptr;
  testbed_contact_fn contact_ = nullptr;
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
  /// One contact per pair, in order (one case per request); failures are answers. Every one is
  /// Unsupported when the plug-in has no testbed_contact.
  [[nodiscard]] std::vector<fw::differential::ContactAnswer> contacts(
      std::span<const fw::differential::ColliderPair> pairs);
  /// True when the plug-in exports testbed_contact.
  [[nodiscard]] bool hasContact() const { return hasContact_; }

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
  /// failure (the failing one included, marked as failed), or all. In contact mode `contacts` gets
  /// the contact of each answer too.
  std::size_t runRequest(std::span<const fw::differential::ColliderPair> pairs, std::uint32_t mode,
                         std::vector<fw::differential::Answer>& out,
                         std::vector<fw::collision::Contact>* contacts = nullptr);

  std::string path_;
  WorkerOptions options_;
  std::string name_, version_;
  bool hasBatch_ = false;
  bool hasContact_ = false;
  int started_ = 0;
  std::unique_ptr<Worker> worker_;
};

}  // namespace fw::plugin
