// The isolated plug-in: a forked worker process, its wire protocol and the host's watchdog (see the
// top of fw/plugin/plugin.hpp).
//
// Wire protocol over one socketpair, all integers in host byte order (both ends are one binary):
//   handshake (worker -> host): i32 status (0 ok), str name-or-error, str version, u32 hasBatch,
//                               u32 hasContact (str = u32 length + bytes)
//   request   (host -> worker): u32 count, u32 mode (0 one answer per case, 1 the batch entry,
//                               2 one contact per case), then per case two trees: u32 n, n raw
//                               testbed_shape, n u32 first child, u32 m, m floats (the hull points)
//   answers   (worker -> host): mode 0: one i32 per case, written as soon as it is known;
//                               mode 1: i32 batch status, then (status 0) one i32 per case;
//                               mode 2: per case one i32 and a raw testbed_contact_result.
#include "fw/base/error.hpp"
#include "fw/plugin/plugin.hpp"

#include <poll.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <optional>
#include <thread>

namespace fw::plugin {

using fw::differential::Answer;
using fw::differential::Outcome;
using Pairs = std::span<const fw::differential::ColliderPair>;
using Clock = std::chrono::steady_clock;

struct IsolatedPlugin::Worker {
  pid_t pid = -1;
  int fd = -1;
};

namespace {

constexpr std::uint32_t kModeSingle = 0, kModeBatch = 1, kModeContact = 2;

bool writeAll(int fd, const void* data, std::size_t n) {
  const char* p = static_cast<const char*>(data);
  while (n > 0) {
    const ssize_t k = send(fd, p, n, MSG_NOSIGNAL);
    if (k < 0 && errno == EINTR) continue;
    if (k <= 0) return false;
    p += k;
    n -= static_cast<std::size_t>(k);
  }
  return true;
}

enum class Read { Ok, Closed, Timeout };

/// Reads exactly n bytes before `deadline` (poll), or reports why not.
Read readAll(int fd, void* data, std::size_t n, Clock::time_point deadline) {
  char* p = static_cast<char*>(data);
  while (n > 0) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
    if (left <= 0) return Read::Timeout;
    pollfd pfd{fd, POLLIN, 0};
    const int r = poll(&pfd, 1, static_cast<int>(std::min<long long>(left, 1 << 30)));
    if (r < 0 && errno == EINTR) continue;
    if (r == 0) return Read::Timeout;
    if (r < 0) return Read::Closed;
    const ssize_t k = recv(fd, p, n, 0);
    if (k < 0 && errno == EINTR) continue;
    if (k <= 0) return Read::Closed;
    p += k;
    n -= static_cast<std::size_t>(k);
  }
  return Read::Ok;
}

/// The worker's blocking read: false when the host has gone.
bool readBlocking(int fd, void* data, std::size_t n) {
  char* p = static_cast<char*>(data);
  while (n > 0) {
    const ssize_t k = recv(fd, p, n, 0);
    if (k < 0 && errno == EINTR) continue;
    if (k <= 0) return false;
    p += k;
    n -= static_cast<std::size_t>(k);
  }
  return true;
}

void putBytes(std::vector<char>& buf, const void* data, std::size_t n) {
  const std::size_t at = buf.size();
  buf.resize(at + n);
  if (n) std::memcpy(buf.data() + at, data, n);
}

template <class T>
void put(std::vector<char>& buf, const T& v) {
  putBytes(buf, &v, sizeof v);
}

void putString(std::vector<char>& buf, const std::string& s) {
  put(buf, static_cast<std::uint32_t>(s.size()));
  putBytes(buf, s.data(), s.size());
}

void putTree(std::vector<char>& buf, const CShapeTree& tree) {
  const auto nodes = tree.nodes();
  put(buf, static_cast<std::uint32_t>(nodes.size()));
  putBytes(buf, nodes.data(), nodes.size_bytes());
  for (std::size_t i = 0; i < nodes.size(); ++i) put(buf, tree.firstChild(i));
  const auto points = tree.points();
  put(buf, static_cast<std::uint32_t>(points.size()));
  putBytes(buf, points.data(), points.size_bytes());
}

bool readTree(int fd, std::vector<CShapeTree>& out) {
  std::uint32_t n = 0;
  if (!readBlocking(fd, &n, sizeof n) || n == 0) return false;
  std::vector<testbed_shape> nodes(n);
  std::vector<std::uint32_t> first(n);
  std::uint32_t m = 0;
  if (!readBlocking(fd, nodes.data(), n * sizeof(testbed_shape)) ||
      !readBlocking(fd, first.data(), n * sizeof(std::uint32_t)) || !readBlocking(fd, &m, sizeof m)) {
    return false;
  }
  std::vector<float> points(m);
  if (!readBlocking(fd, points.data(), m * sizeof(float))) return false;
  out.push_back(CShapeTree::fromWire(std::move(nodes), std::move(first), std::move(points)));
  return true;
}

/// The worker process: load, hand-shake, then answer requests until the host closes the socket.
[[noreturn]] void workerMain(int fd, const std::string& path) {
  dup2(2, 1);  // the plug-in's prints must never mix into the testbed's result lines
  std::vector<char> buf;
  std::optional<Library> lib;
  try {
    lib.emplace(Library::open(path));
  } catch (const std::exception& e) {
    put(buf, std::int32_t{1});
    putString(buf, e.what());
    putString(buf, "");
    put(buf, std::uint32_t{0});
    put(buf, std::uint32_t{0});
    (void)writeAll(fd, buf.data(), buf.size());
    _exit(0);
  }
  put(buf, std::int32_t{0});
  putString(buf, lib->name());
  putString(buf, lib->version());
  put(buf, std::uint32_t{lib->hasBatch()});
  put(buf, std::uint32_t{lib->hasContact()});
  if (!writeAll(fd, buf.data(), buf.size())) _exit(0);
  for (;;) {
    std::uint32_t header[2];
    if (!readBlocking(fd, header, sizeof header)) _exit(0);
    std::vector<CShapeTree> trees;
    trees.reserve(2 * header[0]);
    for (std::uint32_t i = 0; i < 2 * header[0]; ++i) {
      if (!readTree(fd, trees)) _exit(0);
    }
    if (header[1] == kModeContact) {
      for (std::uint32_t i = 0; i < header[0]; ++i) {
        testbed_contact_result r{};
        const std::int32_t a = lib->hasContact() ? lib->contact(trees[2 * i].root(), trees[2 * i + 1].root(), &r)
                                                 : TESTBED_COLLIDE_UNSUPPORTED;
        buf.clear();
        put(buf, a);
        put(buf, r);
        if (!writeAll(fd, buf.data(), buf.size())) _exit(0);
      }
    } else if (header[1] == kModeBatch && lib->hasBatch()) {
      std::vector<testbed_pair> pairs(header[0]);
      for (std::uint32_t i = 0; i < header[0]; ++i) pairs[i] = {trees[2 * i].root(), trees[2 * i + 1].root()};
      std::vector<int> answers(header[0], 0);
      const std::int32_t status = lib->collideBatch(pairs.data(), header[0], answers.data());
      buf.clear();
      put(buf, status);
      if (status == 0) {
        for (int a : answers) put(buf, static_cast<std::int32_t>(a));
      }
      if (!writeAll(fd, buf.data(), buf.size())) _exit(0);
    } else {
      for (std::uint32_t i = 0; i < header[0]; ++i) {
        const std::int32_t a = lib->collide(trees[2 * i].root(), trees[2 * i + 1].root());
        if (!writeAll(fd, &a, sizeof a)) _exit(0);
      }
    }
  }
}

std::string describeStatus(int status) {
  if (WIFSIGNALED(status)) {
    const int sig = WTERMSIG(status);
    const char* abbrev = sigabbrev_np(sig);
    return std::string("killed by signal ") + std::to_string(sig) + " (SIG" + (abbrev ? abbrev : "?") + ": " +
           strsignal(sig) + ")";
  }
  if (WIFEXITED(status)) return "exited with status " + std::to_string(WEXITSTATUS(status));
  return "ended (status " + std::to_string(status) + ")";
}

}  // namespace

IsolatedPlugin::IsolatedPlugin(std::string path, WorkerOptions options) : path_(std::move(path)), options_(options) {
  if (options_.batchSize == 0) options_.batchSize = 1;
  start();
}

IsolatedPlugin::~IsolatedPlugin() {
  if (worker_) {
    kill(worker_->pid, SIGKILL);
    close(worker_->fd);
    int status = 0;
    waitpid(worker_->pid, &status, 0);
  }
}

void IsolatedPlugin::start() {
  // Flush first: the child is a copy of this process, buffered output included.
  std::fflush(stdout);
  std::fflush(stderr);
  int sv[2];
  if (socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, sv) != 0) {
    throw fw::Error("plug-in " + path_ + ": socketpair failed: " + std::strerror(errno));
  }
  const pid_t pid = fork();
  if (pid < 0) {
    close(sv[0]);
    close(sv[1]);
    throw fw::Error("plug-in " + path_ + ": fork failed: " + std::strerror(errno));
  }
  if (pid == 0) {
    close(sv[0]);
    workerMain(sv[1], path_);
  }
  close(sv[1]);
  worker_ = std::make_unique<Worker>(Worker{pid, sv[0]});
  ++started_;

  // Hand-shake: loading may run the library's constructors, so it is watched too.
  const auto deadline = Clock::now() + std::max<std::chrono::milliseconds>(options_.timeout, std::chrono::seconds(10));
  std::int32_t status = 0;
  std::uint32_t len = 0, batch = 0, contact = 0;
  std::string text, version;
  Read r = readAll(worker_->fd, &status, sizeof status, deadline);
  const auto readString = [&](std::string& s) {
    if (r == Read::Ok) r = readAll(worker_->fd, &len, sizeof len, deadline);
    if (r == Read::Ok && len > (1u << 20)) r = Read::Closed;
    if (r == Read::Ok) {
      s.resize(len);
      r = readAll(worker_->fd, s.data(), len, deadline);
    }
  };
  readString(text);
  readString(version);
  if (r == Read::Ok) r = readAll(worker_->fd, &batch, sizeof batch, deadline);
  if (r == Read::Ok) r = readAll(worker_->fd, &contact, sizeof contact, deadline);
  if (r != Read::Ok) {
    const bool hung = r == Read::Timeout;
    const std::string how = hung ? "did not finish loading in time (killed)" : "died while loading";
    if (hung) kill(worker_->pid, SIGKILL);
    int st = 0;
    waitpid(worker_->pid, &st, 0);
    close(worker_->fd);
    worker_.reset();
    throw fw::Error("plug-in " + path_ + ": the worker " + how + ", " + describeStatus(st));
  }
  if (status != 0) {
    stop();
    throw fw::Error(text);  // Library::open's message: names the file and what is wrong
  }
  name_ = text;
  version_ = version;
  hasBatch_ = batch != 0;
  hasContact_ = contact != 0;
}

// Ends the worker (however it is doing) and says how it ended.
namespace {
std::string endWorker(pid_t pid, int fd, bool forceKill) {
  close(fd);
  int status = 0;
  if (!forceKill) {
    // It closed its end (a crash or an exit): collect it, but never wait on a live one for long.
    for (int i = 0; i < 200; ++i) {
      const pid_t r = waitpid(pid, &status, WNOHANG);
      if (r == pid) return describeStatus(status);
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
  }
  kill(pid, SIGKILL);
  waitpid(pid, &status, 0);
  return describeStatus(status);
}
}  // namespace

void IsolatedPlugin::stop() {
  if (!worker_) return;
  (void)endWorker(worker_->pid, worker_->fd, true);
  worker_.reset();
}

std::size_t IsolatedPlugin::runRequest(Pairs pairs, std::uint32_t mode, std::vector<Answer>& out,
                                       std::vector<fw::collision::Contact>* contacts) {
  const bool asBatch = mode == kModeBatch;
  std::vector<char> buf;
  put(buf, static_cast<std::uint32_t>(pairs.size()));
  put(buf, mode);
  for (const auto& [a, b] : pairs) {
    putTree(buf, CShapeTree(*a));
    putTree(buf, CShapeTree(*b));
  }
  if (!worker_) start();
  if (!writeAll(worker_->fd, buf.data(), buf.size())) {
    // The worker died between requests: one fresh try before blaming the first case.
    stop();
    start();
    if (!writeAll(worker_->fd, buf.data(), buf.size())) {
      const std::string how = endWorker(worker_->pid, worker_->fd, false);
      worker_.reset();
      out.push_back({Outcome::Crashed, "the worker " + how + " before reading the case"});
      if (contacts) contacts->emplace_back();
      return 1;
    }
  }
  const int fd = worker_->fd;
  const auto fail = [&](Read r) {
    Answer a;
    if (r == Read::Timeout) {
      a = {Outcome::Hung, "no answer within " +
                              std::to_string(options_.timeout.count() * (asBatch ? pairs.size() : 1)) +
                              " ms (worker killed)"};
      (void)endWorker(worker_->pid, fd, true);
    } else {
      a = {Outcome::Crashed, "the worker " + endWorker(worker_->pid, fd, false)};
    }
    worker_.reset();
    return a;
  };
  if (asBatch) {
    const auto deadline = Clock::now() + options_.timeout * static_cast<long>(pairs.size());
    std::int32_t status = 0;
    Read r = readAll(fd, &status, sizeof status, deadline);
    if (r != Read::Ok) {
      out.push_back(fail(r));
      return 0;
    }
    if (status != 0) {
      out.push_back({Outcome::Garbage, "testbed_collide_batch returned " + std::to_string(status)});
      return 0;
    }
    std::vector<std::int32_t> answers(pairs.size());
    r = readAll(fd, answers.data(), answers.size() * sizeof(std::int32_t), deadline);
    if (r != Read::Ok) {
      out.push_back(fail(r));
      return 0;
    }
    for (std::int32_t v : answers) {
      out.push_back(fromReturnValue(v));
      if (out.back().outcome == Outcome::Garbage) {
        stop();
        return 0;
      }
    }
    return pairs.size();
  }
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    std::int32_t v = 0;
    const auto deadline = Clock::now() + options_.timeout;
    Read r = readAll(fd, &v, sizeof v, deadline);
    testbed_contact_result result{};
    if (r == Read::Ok && contacts) r = readAll(fd, &result, sizeof result, deadline);
    if (r != Read::Ok) {
      out.push_back(fail(r));
      if (contacts) contacts->emplace_back();
      return i + 1;
    }
    if (contacts) {
      fw::differential::ContactAnswer c = fromContactValue(v, result);
      out.push_back(std::move(c.answer));
      contacts->push_back(c.contact);
    } else {
      out.push_back(fromReturnValue(v));
    }
    if (out.back().outcome == Outcome::Garbage) {
      stop();  // its memory may be corrupt: the next case gets a fresh worker
      return i + 1;
    }
  }
  return pairs.size();
}

std::vector<Answer> IsolatedPlugin::answer(Pairs pairs) {
  std::vector<Answer> out;
  out.reserve(pairs.size());
  std::size_t done = 0;
  while (done < pairs.size()) {
    const auto chunk = pairs.subspan(done, std::min(options_.batchSize, pairs.size() - done));
    if (hasBatch_ && chunk.size() > 1) {
      std::vector<Answer> batch;
      if (runRequest(chunk, kModeBatch, batch) == chunk.size()) {
        out.insert(out.end(), batch.begin(), batch.end());
        done += chunk.size();
        continue;
      }
      // The batch failed somewhere: answer it again case by case to pin the failure down.
    }
    std::size_t k = 0;
    while (k < chunk.size()) k += runRequest(chunk.subspan(k), kModeSingle, out);
    done += chunk.size();
  }
  return out;
}

Answer IsolatedPlugin::answer(const fw::collision::Collider& a, const fw::collision::Collider& b) {
  const std::pair<const fw::collision::Collider*, const fw::collision::Collider*> p{&a, &b};
  return answer(Pairs(&p, 1)).front();
}

std::vector<fw::differential::ContactAnswer> IsolatedPlugin::contacts(Pairs pairs) {
  std::vector<Answer> answers;
  std::vector<fw::collision::Contact> found;
  answers.reserve(pairs.size());
  found.reserve(pairs.size());
  if (hasContact_) {
    std::size_t k = 0;
    while (k < pairs.size()) k += runRequest(pairs.subspan(k), kModeContact, answers, &found);
  }
  std::vector<fw::differential::ContactAnswer> out;
  out.reserve(pairs.size());
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    if (!hasContact_) {
      out.push_back({{Outcome::Unsupported, {}}, {}});
    } else {
      out.push_back({std::move(answers[i]), found[i]});
    }
  }
  return out;
}

}  // namespace fw::plugin
