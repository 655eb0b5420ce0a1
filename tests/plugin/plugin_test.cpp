// tests/plugin: bring your own collider (fw::plugin, fw::differential). The example plug-ins judged by the exact oracle
// (not by counts from the code under test), the isolation of misbehaving plug-ins, the ABI check,
// the C shape conversion, shrinking a known legacy failure, and the regression files replayed.
#include "fw/plugin/plugin.hpp"
#include "fw/base/error.hpp"
#include "fw/cases/cases.hpp"
#include "fw/differential/implementation.hpp"
#include "fw/differential/shrink.hpp"
#include "fw/plugin/plugin_implementation.hpp"
#include "oracle/cgal/oracle.hpp"

#include "generated_cases.hpp"

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <string>

namespace {

using namespace fw::differential;
using namespace fw::plugin;
using fw::cases::Case;
using fw::collision::Collider;

std::vector<Case> readCases(const std::string& path) {
  std::ifstream in(path);
  std::vector<Case> out;
  std::string line;
  while (std::getline(in, line)) {
    if (line.find_first_not_of(" \t\r") != std::string::npos) out.push_back(fw::cases::parseCase(line));
  }
  return out;
}

bool wrongByOracle(Outcome o, const Case& c) {
  if (o != Outcome::Collides && o != Outcome::Separate) return false;
  const oracle::cgal::Verdict v = oracle::cgal::judge(c.a, c.b);
  return !v.inBand && v.collides != (o == Outcome::Collides);
}

// ---- the C shapes ----

TEST(CShapeTree, ChildrenAreConsecutiveAndMatchTheColliderTree) {
  // A bvh with a nested bvh and an empty one: walk the C tree and the Collider tree side by side.
  Collider inner = Collider::bvh({Collider::sphere({1, 2, 3}, 0.5f), Collider::point({4, 5, 6})});
  Collider root =
      Collider::bvh({Collider::obb({0, 0, 0}, {1, 1, 1}, glm::translate(glm::mat4(1.0f), glm::vec3(7, 8, 9))),
                     std::move(inner), Collider::bvh({})});
  const fw::plugin::CShapeTree tree(root);
  ASSERT_EQ(tree.nodes().size(), 6u);
  std::vector<std::pair<const Collider*, const testbed_shape*>> stack{{&root, tree.root()}};
  std::size_t visited = 0;
  while (!stack.empty()) {
    const auto [c, s] = stack.back();
    stack.pop_back();
    ++visited;
    EXPECT_EQ(s->type, static_cast<int>(c->type));
    for (int i = 0; i < 7; ++i) EXPECT_EQ(s->params[i], c->params[static_cast<std::size_t>(i)]);
    for (int i = 0; i < 16; ++i) EXPECT_EQ(s->world[i], c->world[i / 4][i % 4]);  // column-major
    ASSERT_EQ(s->child_count, c->children.size());
    EXPECT_EQ(s->children == nullptr, c->children.empty());
    for (std::size_t k = 0; k < c->children.size(); ++k) stack.emplace_back(&c->children[k], s->children + k);
  }
  EXPECT_EQ(visited, 6u);
}

TEST(CShapeTree, DeepHierarchyConvertsWithoutRecursion) {
  // 200,000 nested single-child bvhs: a recursive conversion would overflow the stack.
  Collider root = Collider::point({1, 2, 3});
  for (int i = 0; i < 200000; ++i) {
    Collider parent = Collider::bvh({});
    parent.children.push_back(std::move(root));
    root = std::move(parent);
  }
  const fw::plugin::CShapeTree tree(root);
  ASSERT_EQ(tree.nodes().size(), 200001u);
  const testbed_shape* s = tree.root();
  std::size_t depth = 0;
  while (s->type == TESTBED_SHAPE_BVH) {
    ASSERT_EQ(s->child_count, 1u);
    s = s->children;
    ++depth;
  }
  EXPECT_EQ(depth, 200000u);
  EXPECT_EQ(s->params[2], 3.0f);
  // Collider's own destructor recurses; unwind it iteratively.
  while (!root.children.empty()) root = std::move(root.children.front());
}

// ---- the example plug-ins against the oracle ----

struct Judged {
  std::size_t wrong = 0, answered = 0, unsupported = 0, failed = 0;
  std::map<std::string, std::size_t> wrongByFamily;
};

Judged judge(fw::differential::Implementation& impl, const std::vector<Case>& cases) {
  Judged j;
  const std::vector<Answer> answers = impl.answerAll(cases);
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const Outcome o = answers[i].outcome;
    if (o == Outcome::Unsupported)
      ++j.unsupported;
    else if (fw::differential::isFailure(o))
      ++j.failed;
    else
      ++j.answered;
    if (wrongByOracle(o, cases[i])) {
      ++j.wrong;
      ++j.wrongByFamily[cases[i].family];
    }
  }
  return j;
}

using plugin_tests::generated;

TEST(ExamplePlugins, LoadAndAreJudgedWrongWhereShearBreaksThemWhileRobustIsNot) {
  const std::vector<Case> cases = generated(2024, 4500);
  auto robust = fw::plugin::makeImplementation("robust");
  const Judged r = judge(*robust, cases);
  EXPECT_EQ(r.wrong, 0u);
  for (const char* path : {CORNER_SAT_PLUGIN, ERICSON_SAT_PLUGIN}) {
    SCOPED_TRACE(path);
    auto impl = fw::plugin::makeImplementation(std::string("plugin:") + path);
    Judged j = judge(*impl, cases);
    EXPECT_EQ(j.failed, 0u);
    EXPECT_GT(j.answered, cases.size() / 2);  // capsules are unsupported, most of the rest is answered
    EXPECT_GT(j.unsupported, 0u);
    // Shear (random linear parts) and singular matrices are what the corner / orthonormal SATs miss.
    EXPECT_GT(
        j.wrongByFamily["random"] + j.wrongByFamily["singular"] + j.wrongByFamily["flat"] + j.wrongByFamily["nested"],
        0u);
    EXPECT_LT(j.wrong, cases.size() / 5);  // and yet mostly right: the plug-in is really run
  }
}

TEST(ExamplePlugins, NamesComeFromThePlugin) {
  EXPECT_EQ(fw::plugin::makeImplementation(std::string("plugin:") + CORNER_SAT_PLUGIN)->name(), "plugin:corner_sat");
  const auto lib = fw::plugin::Library::open(ERICSON_SAT_PLUGIN);
  EXPECT_EQ(lib.name(), "ericson_sat");
  EXPECT_TRUE(lib.hasBatch());
}

// ---- misbehaving plug-ins ----

Collider trigger() { return Collider::point({666, 0, 0}); }

/// Five cases, the third (index 2) the trigger; the others have known answers (points equal or not).
struct FiveCases {
  std::vector<Collider> a{Collider::point({1, 2, 3}), Collider::point({1, 2, 3}), trigger(), Collider::point({4, 4, 4}),
                          Collider::point({5, 5, 5})};
  std::vector<Collider> b{Collider::point({1, 2, 3}), Collider::point({3, 2, 1}), Collider::point({0, 0, 0}),
                          Collider::point({4, 4, 4}), Collider::point({0, 5, 5})};
  std::vector<fw::differential::ColliderPair> pairs() const {
    std::vector<fw::differential::ColliderPair> p;
    for (std::size_t i = 0; i < a.size(); ++i) p.emplace_back(&a[i], &b[i]);
    return p;
  }
};

/// `workers`: 2 (the first, and a fresh one after the failure); 3 for a plug-in with a batch entry
/// (the batch fails, and the case-by-case retry that pins the failure down fails once more).
void expectFailureOnlyOnTheTrigger(const char* path, Outcome expected, int workers,
                                   fw::plugin::WorkerOptions options = {}) {
  IsolatedPlugin plugin(path, options);
  const FiveCases five;
  const auto pairs = five.pairs();
  const std::vector<Answer> answers = plugin.answer(pairs);
  ASSERT_EQ(answers.size(), 5u);
  EXPECT_EQ(answers[0].outcome, Outcome::Collides);
  EXPECT_EQ(answers[1].outcome, Outcome::Separate);
  EXPECT_EQ(answers[2].outcome, expected) << answers[2].detail;
  EXPECT_FALSE(answers[2].detail.empty());
  EXPECT_EQ(answers[3].outcome, Outcome::Collides);  // the run goes on in a fresh worker
  EXPECT_EQ(answers[4].outcome, Outcome::Separate);
  EXPECT_EQ(plugin.workersStarted(), workers);
  // And the fresh worker keeps answering.
  EXPECT_EQ(plugin.answer(five.a[0], five.b[0]).outcome, Outcome::Collides);
}

TEST(IsolatedPlugin, SegfaultFailsOnlyItsCaseEvenInsideABatch) {
  expectFailureOnlyOnTheTrigger(SEGFAULT_PLUGIN, Outcome::Crashed, 3);
  IsolatedPlugin plugin(SEGFAULT_PLUGIN);
  const FiveCases five;
  const auto pairs = five.pairs();
  const auto answers = plugin.answer(pairs);
#ifdef TESTBED_SANITIZED
  // Under ASan/UBSan the sanitizer catches the bad store in the plug-in and ends the worker itself.
  EXPECT_NE(answers[2].detail.find("the worker"), std::string::npos) << answers[2].detail;
#else
  EXPECT_NE(answers[2].detail.find("SIGSEGV"), std::string::npos) << answers[2].detail;
#endif
}

TEST(IsolatedPlugin, HangIsKilledByTheWatchdog) {
  const auto start = std::chrono::steady_clock::now();
  expectFailureOnlyOnTheTrigger(HANG_PLUGIN, Outcome::Hung, 2, {std::chrono::milliseconds(300), 64});
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(20));  // no hang of the host
}

TEST(IsolatedPlugin, GarbageAnswerIsAFailureOfThatCase) {
  expectFailureOnlyOnTheTrigger(GARBAGE_PLUGIN, Outcome::Garbage, 2);
}

TEST(IsolatedPlugin, WrongAbiVersionIsRefusedBeforeAnyCase) {
  try {
    IsolatedPlugin plugin(WRONG_ABI_PLUGIN);
    FAIL() << "a plug-in with ABI version 999 was accepted";
  } catch (const fw::Error& e) {
    EXPECT_NE(std::string(e.what()).find("ABI version 999"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)fw::plugin::Library::open(WRONG_ABI_PLUGIN), fw::Error);
  EXPECT_THROW((void)fw::plugin::Library::open("/nonexistent/libnothing.so"), fw::Error);
}

// ---- shrinking ----

TEST(Shrink, ShearedObbLegacyFailureShrinksToAStableMinimalCaseStillWrongByTheOracle) {
  const std::vector<Case> input = readCases(PLUGIN_DATA_DIR "/sheared_obb_legacy.jsonl");
  ASSERT_EQ(input.size(), 1u);
  IsolatedPlugin corner(CORNER_SAT_PLUGIN);
  const Outcome original = corner.answer(input[0].a, input[0].b).outcome;
  ASSERT_TRUE(wrongByOracle(original, input[0])) << "the data file no longer holds a corner-SAT failure";
  const fw::differential::StillFails stillFails = [&](const Case& c) {
    return corner.answer(c.a, c.b).outcome == original && wrongByOracle(original, c);
  };
  const fw::differential::ShrinkResult first = fw::differential::shrinkCase(input[0], stillFails);
  const fw::differential::ShrinkResult second = fw::differential::shrinkCase(input[0], stillFails);
  EXPECT_FALSE(first.budgetExhausted);
  EXPECT_EQ(fw::cases::formatCase(first.shrunk), fw::cases::formatCase(second.shrunk));  // deterministic

  // Still wrong, judged here by the exact oracle on the plug-in's own answer.
  EXPECT_TRUE(wrongByOracle(corner.answer(first.shrunk.a, first.shrunk.b).outcome, first.shrunk));
  // Smaller: no more shapes, far fewer numbers and digits.
  const auto before = fw::differential::measure(input[0]), after = fw::differential::measure(first.shrunk);
  EXPECT_LE(after.shapes, 2u);
  EXPECT_LT(after.nontrivialNumbers, before.nontrivialNumbers);
  EXPECT_LE(after.digits, before.digits / 4);
  // Only the numbers it needs: setting any remaining number to its trivial value (1 on the matrix
  // diagonal, else 0; where the case stays valid) makes it stop failing.
  for (int side = 0; side < 2; ++side) {
    for (int slot = 0; slot < 7 + 12; ++slot) {
      Case c = first.shrunk;
      Collider& s = side == 0 ? c.a : c.b;
      float& v = slot < 7 ? s.params[static_cast<std::size_t>(slot)] : s.world[(slot - 7) / 3][(slot - 7) % 3];
      if (slot < 7 && slot >= fw::collision::paramCount(s.type)) continue;
      const float trivial = slot >= 7 && (slot - 7) / 3 == (slot - 7) % 3 ? 1.0f : 0.0f;
      if (v == trivial) continue;
      v = trivial;
      try {
        fw::collision::validate(c.a);
        fw::collision::validate(c.b);
      } catch (const fw::Error&) {
        continue;
      }
      EXPECT_FALSE(stillFails(c)) << "side " << side << " slot " << slot << " is not needed:\n"
                                  << fw::cases::formatCase(first.shrunk);
    }
  }
}

TEST(Shrink, BvhCaseLosesItsHierarchy) {
  // A legacy-wrong leaf pair hidden in a bvh with extra children: the shrunk case keeps the leaves.
  const std::vector<Case> input = readCases(PLUGIN_DATA_DIR "/sheared_obb_legacy.jsonl");
  Case c = input[0];
  c.a = Collider::bvh({Collider::point({50, 50, 50}), Collider::bvh({c.a}), Collider::sphere({-40, 0, 0}, 1.0f)});
  auto legacy = fw::plugin::makeImplementation("legacy");
  const Outcome original = legacy->answer(c).outcome;
  ASSERT_TRUE(wrongByOracle(original, c));
  const auto r = fw::differential::shrinkCase(
      c, [&](const Case& k) { return legacy->answer(k).outcome == original && wrongByOracle(original, k); });
  EXPECT_NE(r.shrunk.a.type, fw::collision::ShapeType::Bvh);
  EXPECT_NE(r.shrunk.b.type, fw::collision::ShapeType::Bvh);
  EXPECT_TRUE(wrongByOracle(legacy->answer(r.shrunk).outcome, r.shrunk));
}

TEST(Shrink, DeepChainGoesToItsLeafInOneStep) {
  // The legacy failure at the bottom of 2000 nested single-child bvhs (identity matrices).
  const std::vector<Case> input = readCases(PLUGIN_DATA_DIR "/sheared_obb_legacy.jsonl");
  Case c = input[0];
  for (int i = 0; i < 2000; ++i) {
    Collider parent = Collider::bvh({});
    parent.children.push_back(std::move(c.a));
    c.a = std::move(parent);
  }
  auto legacy = fw::plugin::makeImplementation("legacy");
  const Outcome original = legacy->answer(c).outcome;
  ASSERT_TRUE(wrongByOracle(original, c));
  std::size_t calls = 0;
  const auto r = fw::differential::shrinkCase(c, [&](const Case& k) {
    ++calls;
    return legacy->answer(k).outcome == original && wrongByOracle(original, k);
  });
  EXPECT_EQ(fw::differential::measure(r.shrunk).shapes, 2u);
  EXPECT_TRUE(wrongByOracle(legacy->answer(r.shrunk).outcome, r.shrunk));
  EXPECT_LT(calls, 2000u);  // not one level at a time
}

// ---- regression files ----

TEST(Regression, ShrunkCasesReplayRightForRobustAndStillWrongForTheirImplementation) {
  std::size_t replayed = 0;
  std::map<std::string, std::unique_ptr<fw::differential::Implementation>> impls;
  impls["robust"] = fw::plugin::makeImplementation("robust");
  impls["legacy"] = fw::plugin::makeImplementation("legacy");
  impls["plugin:corner_sat"] = fw::plugin::makeImplementation(std::string("plugin:") + CORNER_SAT_PLUGIN);
  impls["plugin:ericson_sat"] = fw::plugin::makeImplementation(std::string("plugin:") + ERICSON_SAT_PLUGIN);
  impls["plugin:cutoff_sat"] = fw::plugin::makeImplementation(std::string("plugin:") + CUTOFF_SAT_PLUGIN);
  for (const auto& entry : std::filesystem::directory_iterator(PLUGIN_DATA_DIR)) {
    if (entry.path().extension() != ".jsonl" || !entry.path().filename().string().starts_with("regress")) continue;
    std::ifstream in(entry.path());
    std::string line;
    for (std::size_t lineNo = 1; std::getline(in, line); ++lineNo) {
      if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
      SCOPED_TRACE(entry.path().string() + ":" + std::to_string(lineNo));
      const Case c = fw::cases::parseCase(line);
      EXPECT_FALSE(wrongByOracle(impls["robust"]->answer(c).outcome, c));
      // The "impl" key names who was wrong on it: an example plug-in or legacy must still be. A case
      // with a "scale" is answered at that scale and judged at unit scale (answer() applies it).
      const auto key = line.find("\"impl\": \"");
      if (key != std::string::npos) {
        const std::string name = line.substr(key + 9, line.find('"', key + 9) - key - 9);
        if (impls.count(name)) {
          EXPECT_TRUE(wrongByOracle(impls[name]->answer(c).outcome, c)) << name;
        }
      }
      ++replayed;
    }
  }
  EXPECT_GT(replayed, 0u);
}

}  // namespace
