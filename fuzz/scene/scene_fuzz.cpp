// fuzz/scene: libFuzzer target for the scene loader, the world colliders and the shape codec. The
// input bytes are JSON text, read three ways:
//  1. as a scene (fw::scene::loadSceneFromText, as if it were scenes/fuzz.json, so that relative
//     mesh and texture paths find the shipped assets): it either loads or throws a SceneError whose
//     every problem names the file and a JSON path ("FILE: /..."), never an internal error;
//  2. a loaded scene becomes a fw::world::World (always: the loader refuses what the world cannot
//     place), twice, stepped four times with instances moved,
//     teleported and removed by a source drawn from the input: both worlds give the same events and
//     state hashes, and each step's contacts equal brute force (every mover against every other
//     collider through collision::collides, the step's exact narrow phase);
//  3. as one SHAPE (fw::collision::decodeShape), and every model collider of a loaded scene: a
//     decoded shape encodes to a line that decodes to the same line again.
// Any other exception, a mismatch or a malformed message aborts (a finding). Inputs that name files
// outside scenes/ (an absolute path, "..", an escaped "/" or ".") are skipped: the loader reads every
// file a scene names, and the target is about its parsing, not the host's file system.
#include "../finding.hpp"
#include "fw/base/error.hpp"
#include "fw/cases/cases.hpp"
#include "fw/collision/placed.hpp"
#include "fw/collision/shape_codec.hpp"
#include "fw/scene/scene.hpp"
#include "fw/world/world.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace {

using fw::world::Contact;
using fw::world::InstanceId;
using fw::world::World;

/// The most colliders whose contacts are checked against brute force (quadratic).
constexpr std::size_t kMaxBruteForce = 256;

/// A finding (fuzz/finding.hpp: aborts under libFuzzer, thrown to the replay driver). A scene has
/// no case line: the input itself reproduces it.
[[noreturn]] void fail(const std::string& what) { fuzz::report({what, "", ""}); }

/// The scene file the input stands for: scenes/fuzz.json (it need not exist; its folder does).
const std::filesystem::path& sceneFile() {
  static const std::filesystem::path file = std::filesystem::path(TESTBED_SOURCE_DIR) / "scenes" / "fuzz.json";
  return file;
}

/// True when the text may name a file outside scenes/ (see the header comment).
bool leavesScenes(std::string_view text) {
  for (std::string_view bad : {std::string_view("\"/"), std::string_view(".."), std::string_view("\\/"),
                               std::string_view("\\u002"), std::string_view("\"~")}) {
    if (text.find(bad) != std::string_view::npos) return true;
  }
  return false;
}

/// Every problem of a rejected scene names the file and a JSON path, and none is an internal error.
void checkProblems(const fw::scene::SceneError& e) {
  if (e.problems.empty()) fail("a SceneError without problems: " + std::string(e.what()));
  const std::string prefix = sceneFile().string() + ": ";
  for (const std::string& line : e.problems) {
    if (line.rfind(prefix + "internal error", 0) == 0) fail("internal error: " + line);
    // A failed scene lists its warnings too, after its problems, as "warning: FILE: /path: ...".
    const std::string_view p = line.rfind("warning: ", 0) == 0 ? std::string_view(line).substr(9) : line;
    const bool listingCut = p.find("problems; the rest are not listed") != std::string::npos;
    if (p.rfind(prefix, 0) != 0 || (!listingCut && p.compare(prefix.size(), 1, "/") != 0)) {
      fail("a problem without the file and a JSON path: " + line);
    }
  }
}

/// Decoding `c`'s line gives the same line again (the codec's round trip).
void checkRoundTrip(const fw::collision::Collider& c, const std::string& what) {
  const std::string line = fw::collision::encodeShape(c);
  std::string again;
  try {
    again = fw::collision::encodeShape(fw::collision::decodeShape(line));
  } catch (const fw::Error& e) {
    fail(what + ": its own encoding does not decode: " + e.what() + "\n" + line);
  }
  if (again != line) fail(what + ": encode/decode round trip differs:\n" + line + "\n" + again);
}

/// The contacts of `world` now by brute force: every live pair with a mover, collides() exactly.
std::vector<Contact> bruteForce(const World& world) {
  const std::vector<InstanceId> ids = world.colliders();
  std::vector<fw::collision::PlacedCollider> placed;
  placed.reserve(ids.size());
  for (InstanceId id : ids) placed.push_back(world.placed(id));
  std::vector<Contact> out;
  for (std::size_t i = 0; i < ids.size(); ++i) {
    for (std::size_t j = i + 1; j < ids.size(); ++j) {
      const auto ra = world.role(ids[i]), rb = world.role(ids[j]);
      if (ra != fw::world::Role::Mover && rb != fw::world::Role::Mover) continue;
      if (!fw::collision::collides(placed[i], placed[j])) continue;
      out.push_back({0, ids[i], ids[j], ra == fw::world::Role::Trigger || rb == fw::world::Role::Trigger});
    }
  }
  return out;
}

/// One step's changes, drawn once and applied to both worlds alike.
struct Move {
  enum class Kind : std::uint8_t { Move, Teleport, Remove } kind = Kind::Move;
  InstanceId id = 0;
  glm::mat4 world{1.0f};
};

/// Up to 8 changes to the instances with colliders: a move by up to 2 units, a teleport, a removal.
std::vector<Move> drawMoves(fw::cases::RandomSource& random, const World& world) {
  const std::vector<InstanceId> ids = world.colliders();
  std::vector<Move> moves;
  if (ids.empty()) return moves;
  const int count = random.index(9);
  for (int k = 0; k < count; ++k) {
    Move m;
    m.id = ids[static_cast<std::size_t>(random.index(static_cast<int>(ids.size())))];
    const int kind = random.index(10);
    m.kind = kind < 7 ? Move::Kind::Move : kind < 9 ? Move::Kind::Teleport : Move::Kind::Remove;
    const glm::vec3 offset(random.uniform(-2.0, 2.0), random.uniform(-2.0, 2.0), random.uniform(-2.0, 2.0));
    const float angle = static_cast<float>(random.uniform(-3.2, 3.2));
    m.world = glm::rotate(glm::translate(glm::mat4(1.0f), offset), angle, glm::vec3(0.0f, 1.0f, 0.0f));
    moves.push_back(m);
  }
  return moves;
}

/// Applies `m` to `world`, the instance's world being `instanceWorld` now (a move composes in front of
/// it). False when the world refused the new place with a fw::Error (e.g. beyond the float range).
bool apply(World& world, const Move& m, const glm::mat4& instanceWorld) {
  if (!world.hasCollider(m.id)) return true;  // removed earlier this step
  if (m.kind == Move::Kind::Remove) {
    world.remove(m.id);
    return true;
  }
  try {
    if (m.kind == Move::Kind::Teleport)
      world.teleport(m.id, m.world * instanceWorld);
    else
      world.setWorld(m.id, m.world * instanceWorld);
    return true;
  } catch (const fw::Error&) {
    return false;
  }
}

/// Two worlds of `scene`, stepped alike four times: same events, same hashes, contacts = brute force.
void checkWorld(const fw::scene::Scene& scene, std::span<const std::uint8_t> data) {
  std::optional<World> a, b;
  try {
    a.emplace(scene);
  } catch (const fw::Error& e) {
    fail(std::string("a loaded scene whose world cannot be built (the loader should have said why): ") + e.what());
  }
  b.emplace(scene);
  std::vector<glm::mat4> worlds;  // by instance id: each instance's world matrix now
  for (const fw::scene::Technique& t : scene.techniques) {
    for (const fw::scene::Instance& i : t.instances) worlds.push_back(i.world);
  }
  fw::cases::RandomSource random(data.subspan(data.size() / 2));
  for (int step = 0; step < 4; ++step) {
    for (const Move& m : drawMoves(random, *a)) {
      const bool moved = apply(*a, m, worlds[m.id]);
      if (moved != apply(*b, m, worlds[m.id])) fail("the two worlds disagree on a move");
      if (moved) worlds[m.id] = m.world * worlds[m.id];
    }
    const fw::world::StepResult ra = a->step(), rb = b->step();
    if (ra.begin != rb.begin || ra.stay != rb.stay || ra.end != rb.end || a->stateHash() != b->stateHash()) {
      fail("two worlds given the same calls stepped differently at step " + std::to_string(step));
    }
    if (a->colliderCount() > kMaxBruteForce) continue;
    const std::vector<Contact> expected = bruteForce(*a);
    const auto got = a->contacts();
    bool same = expected.size() == got.size();
    for (std::size_t i = 0; same && i < got.size(); ++i) {
      same = got[i].a == expected[i].a && got[i].b == expected[i].b && got[i].trigger == expected[i].trigger;
    }
    if (!same) {
      fail("step " + std::to_string(step) + ": " + std::to_string(got.size()) + " contacts, brute force " +
           std::to_string(expected.size()));
    }
  }
}

/// The input as a scene: loads (then its world and its colliders' round trips) or is rejected well.
void fuzzScene(const std::string& text, std::span<const std::uint8_t> data) {
  fw::scene::Scene scene;
  try {
    scene = fw::scene::loadSceneFromText(text, sceneFile());
  } catch (const fw::scene::SceneError& e) {
    checkProblems(e);
    return;
  }
  for (const fw::scene::Model& m : scene.models) {
    if (m.collider) checkRoundTrip(m.collider->shape, "model \"" + m.id + "\"'s collider");
  }
  checkWorld(scene, data);
}

/// The input as one SHAPE: decodes (then its round trip) or is rejected with a fw::Error.
void fuzzShape(const std::string& text) {
  fw::collision::Collider c;
  try {
    c = fw::collision::decodeShape(text);
  } catch (const fw::Error&) {
    return;
  }
  checkRoundTrip(c, "the input SHAPE");
}

}  // namespace

const fuzz::TargetInfo& fuzz::targetInfo() {
  static const TargetInfo kInfo{"fuzz_scene",
                                "the scene target: JSON text -> the scene loader (a scene or its problems with their "
                                "paths), the world's colliders and steps against brute force, the shape codec"};
  return kInfo;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  if (leavesScenes(text)) return 0;
  try {
    fuzzScene(text, std::span(data, size));
    fuzzShape(text);
  } catch (const fw::Error& e) {
    fail(std::string("a fw::Error escaped the checks: ") + e.what());
  } catch (const std::exception& e) {
    fail(std::string("a non-fw exception: ") + e.what());
  }
  return 0;
}
