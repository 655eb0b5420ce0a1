// libFuzzer target fuzz/sat: the bytes choose a generator family and drive every random choice of
// the case generator (shape types, transforms with shear, parallel faces, near-parallel edges at
// large offsets, touching, nested, flat, singular, bvh, and the extreme families: magnitudes up to
// the float limit, bvh chains thousands of levels deep), then a few raw bytes may overwrite
// parameters or matrix entries with arbitrary floats. Aborts when robust disagrees with the exact
// oracle outside the band, or when the placed path (collides, collideBatch) differs from
// collidesWith; invalid inputs must throw fw::Error (never be answered), and valid ones
// (by an independent check of the input contract) must never be rejected. The upper bits of the
// second byte scale the pair by an exact power of two (world coordinates ~1e-37 .. ~1e37 and
// beyond): the scaled pair must get the unit-scale oracle's verdict.
// An input that is a case line (JSON starting with '{', as `testbed collide` reads them, "scale"
// included) is judged as that case instead, so case files and the corpus feed each other.
// Contacts too (docs/collision.md, "Contacts"): the contact of the implementation under test (robust's
// fw::collision::contact, or a plug-in's testbed_contact when it exports one), answered at the
// case's scale, must be right by the contact band of the exact contact oracle; robust's overlap
// flag must be its verdict and contact(b, a) the bit-exact mirror of contact(a, b). As for verdicts,
// only pairs outside the verdict band are judged by default; FUZZ_CONTACT_IN_BAND=1 judges the
// in-band ones too (where fuzz/corpus/sat holds robust contacts still wrong: docs/collision.md,
// "Plug-in contacts (ABI version 2)").
// Every finding is reported with its case line (fuzz/finding.hpp): the unit-scale case plus the
// "scale": k it failed at, which `testbed collide --cases` judges by the same rule
// (docs/collision.md, "Scale invariance").
// TESTBED_FUZZ_PLUGIN=PATH.so puts a collider plug-in (include/testbed/collider_plugin.h) under test
// instead of robust: loaded in this process (fw::plugin::Library), so its crash or hang is the
// fuzzer's finding (libFuzzer's -timeout); its wrong answers and asymmetries are findings as robust's are.
#include "../finding.hpp"
#include "fw/cases/cases.hpp"
#include "fw/cases/exact_scale.hpp"

#include "fw/base/error.hpp"
#include "fw/collision/collider.hpp"
#include "fw/collision/contact.hpp"
#include "fw/collision/placed.hpp"
#include "fw/plugin/plugin.hpp"
#include "oracle/cgal/contact.hpp"
#include "oracle/cgal/oracle.hpp"

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <string>
#include <vector>

namespace {

/// The input contract of docs/collision.md ("Valid input"), checked here independently of
/// fw::collision::validate: finite numbers, affine matrices, radii >= 0, min <= max, children only
/// in a bvh. Explicit stack (generated trees are shallow, but the rule holds everywhere).
bool validInput(const fw::collision::Collider& root) {
  using fw::collision::ShapeType;
  std::vector<const fw::collision::Collider*> stack{&root};
  while (!stack.empty()) {
    const fw::collision::Collider& c = *stack.back();
    stack.pop_back();
    for (int i = 0; i < fw::collision::paramCount(c.type); ++i) {
      if (!std::isfinite(c.params[static_cast<std::size_t>(i)])) return false;
    }
    for (int col = 0; col < 4; ++col) {
      for (int row = 0; row < 4; ++row) {
        if (!std::isfinite(c.world[col][row])) return false;
      }
    }
    if (c.world[0][3] != 0.0f || c.world[1][3] != 0.0f || c.world[2][3] != 0.0f || c.world[3][3] != 1.0f) return false;
    if (c.type == ShapeType::Sphere && c.params[3] < 0.0f) return false;
    if (c.type == ShapeType::Capsule && c.params[6] < 0.0f) return false;
    if (c.type == ShapeType::Cylinder &&
        (!(c.params[6] > 0.0f) ||
         (c.params[0] == c.params[3] && c.params[1] == c.params[4] && c.params[2] == c.params[5])))
      return false;  // a cylinder needs a radius > 0 and two distinct ends
    if (c.type == ShapeType::Aabb || c.type == ShapeType::Obb) {
      for (std::size_t i = 0; i < 3; ++i) {
        if (c.params[i] > c.params[i + 3]) return false;
      }
    }
    if (c.type != ShapeType::Bvh && !c.children.empty()) return false;
    for (const auto& child : c.children) stack.push_back(&child);
  }
  return true;
}

/// The plug-in named by TESTBED_FUZZ_PLUGIN, loaded once (nullptr: robust is under test).
const fw::plugin::Library* pluginUnderTest() {
  static const std::optional<fw::plugin::Library> lib = []() -> std::optional<fw::plugin::Library> {
    const char* path = std::getenv("TESTBED_FUZZ_PLUGIN");
    if (!path || !*path) return std::nullopt;
    try {
      return fw::plugin::Library::open(path);
    } catch (const fw::Error& e) {
      std::fprintf(stderr, "TESTBED_FUZZ_PLUGIN: %s\n", e.what());
      std::exit(2);
    }
  }();
  return lib ? &*lib : nullptr;
}

/// "robust", or "plug-in NAME" when TESTBED_FUZZ_PLUGIN names one: how messages name what is under test.
std::string underTestName() {
  const fw::plugin::Library* lib = pluginUnderTest();
  return lib ? "plug-in " + lib->name() : "robust";
}

/// The answer of the implementation under test: 0 / 1, or -1 when a plug-in does not support the pair.
int underTest(const fw::collision::Collider& a, const fw::collision::Collider& b) {
  const fw::plugin::Library* lib = pluginUnderTest();
  if (!lib) return fw::collision::collidesWith(a, b) ? 1 : 0;
  fw::collision::validate(a);  // invalid input is rejected before the plug-in sees it
  fw::collision::validate(b);
  const int r = lib->collide(a, b);
  if (r != 0 && r != 1 && r != TESTBED_COLLIDE_UNSUPPORTED) {
    fuzz::report(
        {"plug-in " + lib->name() + " returned " + std::to_string(r) + " (not 0, 1 or TESTBED_COLLIDE_UNSUPPORTED)",
         fw::cases::formatCase({a, b, {}, 0}),
         {}});
  }
  return r;
}

/// An input as the case it is judged as: `c` at unit scale with c.scale the exponent of the scaled
/// check (0: none); `valid` by the independent input contract.
struct Decoded {
  fw::cases::Case c;
  bool valid = false;
};

/// The input's case: a case line (JSON) if it is one, else the generator driven by the bytes.
std::optional<Decoded> decode(const std::uint8_t* data, std::size_t size) {
  if (size < 2) return std::nullopt;
  if (data[0] == '{') {
    try {
      return Decoded{fw::cases::parseCase(std::string_view(reinterpret_cast<const char*>(data), size)), true};
    } catch (const fw::Error&) {
      // not a case line: generator bytes like any other input
    }
  }
  // data[0] picks the family: below 224 one of the standard families, 224 .. 237 a hull family,
  // 238 .. 251 a cylinder family, 252 .. 255 the extreme ones (huge magnitudes, deep nesting;
  // fw/cases/cases.hpp numbers them: standard, extreme, scaled, hull, cylinder).
  const int standard = static_cast<int>(fw::cases::familyNames().size());
  const int extreme = static_cast<int>(fw::cases::extremeFamilyNames().size());
  const int firstHull = standard + extreme + static_cast<int>(fw::cases::scaledFamilyNames().size());
  const int hulls = static_cast<int>(fw::cases::hullFamilyNames().size());
  const int cylinders = static_cast<int>(fw::cases::cylinderFamilyNames().size());
  const int family = data[0] < 224   ? data[0] % standard
                     : data[0] < 238 ? firstHull + (data[0] - 224) % hulls
                     : data[0] < 252 ? firstHull + hulls + (data[0] - 238) % cylinders
                                     : standard + (data[0] - 252) % extreme;
  const int overwrites = data[1] % 4;
  fw::cases::RandomSource draw(std::span<const std::uint8_t>(data + 2, size - 2));
  Decoded d{fw::cases::generateCase(draw, family), false};
  // Raw overwrites from the tail of the input: any float, in a param or a world entry of a leaf.
  std::size_t tail = size;
  for (int k = 0; k < overwrites && tail >= 2 + 6; ++k) {
    tail -= 6;
    float value;
    std::memcpy(&value, data + tail, 4);
    fw::collision::Collider& target = (data[tail + 4] & 1) ? d.c.b : d.c.a;
    if (target.type == fw::collision::ShapeType::Bvh) continue;
    const int slot = data[tail + 5] % 19;
    if (slot < 7)
      target.params[static_cast<std::size_t>(slot)] = value;
    else
      target.world[(slot - 7) / 3][(slot - 7) % 3] = value;
  }
  d.valid = validInput(d.c.a) && validInput(d.c.b);
  // The upper bits of data[1] ask for the scaled check: every world coordinate times 2^e, e in
  // [-124, 124] in steps of 4 (0: none); kept only where that scaling is exact.
  const int code = (data[1] >> 2) & 63;
  d.c.scale = code == 0 ? 0 : (code - 32) * 4;
  if (!d.valid || !fw::cases::tryApplyScale(d.c)) d.c.scale = 0;
  return d;
}

/// The case line of a finding at unit scale (the scaled check's findings carry the scale).
std::string unitLine(const fw::cases::Case& c) {
  fw::cases::Case unit = c;
  unit.scale = 0;
  return fw::cases::formatCase(unit);
}

/// The placed path (PlacedCollider, collides, collideBatch) must give collidesWith's verdict on
/// every valid pair, extreme magnitudes included, in both orders.
void checkPlacedPath(const fw::cases::Case& c, bool verdict) {
  const fw::collision::PlacedCollider pa = fw::collision::PlacedCollider::place(c.a);
  const fw::collision::PlacedCollider pb = fw::collision::PlacedCollider::place(c.b);
  const std::array<fw::collision::PlacedPair, 2> pairs = {{{&pa, &pb}, {&pb, &pa}}};
  std::array<bool, 2> batch{};
  fw::collision::collideBatch(pairs, batch);
  if (fw::collision::collides(pa, pb) != verdict || fw::collision::collides(pb, pa) != verdict || batch[0] != verdict ||
      batch[1] != verdict) {
    fuzz::report({"placed path differs from collidesWith (" + std::to_string(verdict) + ")", unitLine(c), {}});
  }
}

/// Keep the exact oracle on sane magnitudes (it is exact for any float, but slow for huge spans);
/// beyond them (the huge_magnitudes family) only crashes, hangs, UB and asymmetry are caught by
/// default; FUZZ_EXTREME_CHECKS=1 judges those too. World bounds beyond the float range are refused
/// by worldBounds (fw::Error): such pairs are skipped as well.
bool oracleGateOpen(const fw::cases::Case& c) {
  static const bool extremeChecks = std::getenv("FUZZ_EXTREME_CHECKS") != nullptr;
  if (extremeChecks) return true;
  try {
    const fw::collision::Aabb ba = fw::collision::worldBounds(c.a), bb = fw::collision::worldBounds(c.b);
    for (const fw::collision::Aabb* b : {&ba, &bb}) {
      if (!b->isEmpty() && (glm::any(glm::greaterThan(glm::abs(b->min), glm::vec3(1e6f))) ||
                            glm::any(glm::greaterThan(glm::abs(b->max), glm::vec3(1e6f))))) {
        return false;
      }
    }
  } catch (const fw::Error&) {
    return false;
  }
  return true;
}

/// The scaled check: the pair times 2^d.c.scale must get the unit-scale oracle verdict `v`
/// (docs/collision.md, "Scale invariance"); its finding's case line carries the scale.
void checkScaled(const fw::cases::Case& c, const oracle::cgal::Verdict& v) {
  if (c.scale == 0 || v.inBand) return;
  const fw::cases::Case scaled = fw::cases::applyScale(c);
  bool far = false;
  try {
    const int r = underTest(scaled.a, scaled.b);
    if (r == TESTBED_COLLIDE_UNSUPPORTED) return;
    far = r == 1;
  } catch (const fw::Error& e) {
    fuzz::report({underTestName() + " rejected a valid scaled pair (" + e.what() + ")", fw::cases::formatCase(c), {}});
  }
  if (far != v.collides) {
    fuzz::report({underTestName() + " " + std::to_string(far) + " at scale 2^" + std::to_string(c.scale) + ", oracle " +
                      std::to_string(v.collides) + " outside the band",
                  fw::cases::formatCase(c),
                  {}});
  }
}

/// The contact of the implementation under test for c, answered at c's scale and brought back to unit
/// scale; nullopt when a plug-in has no testbed_contact or does not support the pair.
std::optional<fw::collision::Contact> contactUnderTest(const fw::cases::Case& c) {
  const fw::plugin::Library* lib = pluginUnderTest();
  if (!lib) return fw::cases::contactAtScale(c);
  if (!lib->hasContact()) return std::nullopt;
  const fw::cases::Case scaled = fw::cases::applyScale(c);
  const fw::plugin::CShapeTree ta(scaled.a), tb(scaled.b);
  testbed_contact_result result{};
  const int r = lib->contact(ta.root(), tb.root(), &result);
  const fw::differential::ContactAnswer a = fw::plugin::fromContactValue(r, result);
  if (a.answer.outcome == fw::differential::Outcome::Unsupported) return std::nullopt;
  if (a.answer.outcome == fw::differential::Outcome::Garbage)
    fuzz::report({"plug-in " + lib->name() + ": " + a.answer.detail, fw::cases::formatCase(c), {}});
  return fw::cases::atUnitScale(a.contact, c.scale);
}

bool sameContact(const fw::collision::Contact& x, const fw::collision::Contact& y) {
  return x.overlap == y.overlap && x.depth == y.depth && x.distance == y.distance && x.normal == y.normal &&
         x.pointA == y.pointA && x.pointB == y.pointB;
}

/// The contact checks of a valid pair inside the oracle's gate; `verdict` is the implementation's,
/// `v` the oracle's (pairs in its band only with FUZZ_CONTACT_IN_BAND).
void checkContacts(const fw::cases::Case& c, bool verdict, const oracle::cgal::Verdict& v) {
  static const bool inBandChecks = std::getenv("FUZZ_CONTACT_IN_BAND") != nullptr;
  if (v.inBand && !inBandChecks) return;
  std::optional<fw::collision::Contact> found;
  try {
    found = contactUnderTest(c);
    if (!found) return;
    if (pluginUnderTest() == nullptr) {
      const fw::collision::Contact unit = fw::collision::contact(c.a, c.b);
      if (unit.overlap != verdict) fuzz::report({"robust's contact overlap differs from its verdict", unitLine(c), {}});
      if (!sameContact(fw::collision::contact(c.b, c.a), fw::collision::mirrored(unit)))
        fuzz::report({"contact(b, a) is not the mirror of contact(a, b)", unitLine(c), {}});
    }
  } catch (const fw::Error& e) {
    fuzz::report(
        {underTestName() + "'s contact rejected a valid pair (" + e.what() + ")", fw::cases::formatCase(c), {}});
  }
  const oracle::cgal::ContactJudgement j = oracle::cgal::judgeContact(c.a, c.b, *found);
  if (!j.wrong) return;
  char numbers[160];
  std::snprintf(numbers, sizeof numbers, "separation error %g delta, normal excess %g delta, delta %g",
                j.separationError / j.exact.verdict.delta, j.normalExcess / j.exact.verdict.delta,
                j.exact.verdict.delta);
  fuzz::report({underTestName() + "'s contact is wrong outside the contact band" +
                    (j.verdictWrong ? std::string(" (its overlap flag)") : std::string()) + ": " + numbers +
                    (c.scale ? " at scale 2^" + std::to_string(c.scale) : std::string()),
                fw::cases::formatCase(c),
                {}});
}

/// Every check of one decoded input (each failure is a fuzz::report).
void checkCase(const Decoded& d) {
  const fw::cases::Case& c = d.c;
  bool robust = false;  // the answer of the implementation under test (robust or the plug-in)
  try {
    const int r = underTest(c.a, c.b);
    if (r == TESTBED_COLLIDE_UNSUPPORTED) return;
    robust = r == 1;
  } catch (const fw::Error& e) {
    // A valid pair must be answered: rejecting what the contract (and the oracle) accepts is a bug.
    if (d.valid) fuzz::report({underTestName() + " rejected a valid pair (" + e.what() + ")", unitLine(c), {}});
    return;  // rejected invalid input (NaN, Inf, min > max, negative radius): right
  }
  if (!d.valid) fuzz::report({underTestName() + " answered an invalid pair", {}, fw::cases::formatCase(c)});
  if (pluginUnderTest() == nullptr) checkPlacedPath(c, robust);
  if (!oracleGateOpen(c)) return;
  oracle::cgal::Verdict v;
  try {
    v = oracle::cgal::judge(c.a, c.b);
  } catch (const fw::Error& e) {
    fuzz::report({std::string("the oracle rejected a pair robust answered (") + e.what() + ")", unitLine(c), {}});
  }
  if (robust != v.collides && !v.inBand) {
    char delta[32];
    std::snprintf(delta, sizeof delta, "%g", v.delta);
    fuzz::report({underTestName() + " " + std::to_string(robust) + ", oracle " + std::to_string(v.collides) +
                      " outside the band (delta " + delta + ")",
                  unitLine(c),
                  {}});
  }
  if (underTest(c.b, c.a) != static_cast<int>(robust)) fuzz::report({"asymmetric answer", unitLine(c), {}});
  checkScaled(c, v);
  checkContacts(c, robust, v);
}

/// The case line an input decodes to (for `fuzz_sat_replay --print-cases`).
std::optional<std::string> caseOf(std::span<const std::uint8_t> input) {
  const std::optional<Decoded> d = decode(input.data(), input.size());
  if (!d || !d->valid) return std::nullopt;
  return fw::cases::formatCase(d->c);
}

}  // namespace

const fuzz::TargetInfo& fuzz::targetInfo() {
  static const TargetInfo kInfo{"fuzz_sat",
                                "the SAT target: bytes (or a case line) -> a pair of shapes, its verdict and contact "
                                "judged against the exact oracles outside the band, at unit scale and scaled by 2^k",
                                &caseOf};
  return kInfo;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::optional<Decoded> d = decode(data, size);
  if (d) checkCase(*d);
  return 0;
}
