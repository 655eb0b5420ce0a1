// The report's BVH section: what `testbed bvh-check --objects N --rays R --seed S` does, in process
// (oracle::embree::checkBvh: our BroadPhase's pairs and closest hits against Embree and the exact
// oracle, differences inside the band of docs/collision.md accepted).
#include <string>

#include "fw/cases/random_scene.hpp"
#include "oracle/embree/bvh_check.hpp"
#include "report_model.hpp"

namespace testbed::report {
namespace {

/// Objects of the random scene: --objects, else 20000 (2000 with --quick).
std::size_t objectCount(const Settings& s) { return s.objects.value_or(s.quick ? 2000 : 20000); }
/// Rays: --rays, else 100000 (5000 with --quick).
std::size_t rayCount(const Settings& s) { return s.rays.value_or(s.quick ? 5000 : 100000); }

/// A row of the section's table.
std::vector<Cell> row(const std::string& what, std::size_t value, bool bad = false) {
  return {{what, "", ""}, {std::to_string(value), bad && value ? "bad" : "", ""}};
}

/// Progress units: about one per 200 objects (the exact oracle's judging dominates).
std::size_t bvhUnits(const Settings& s) { return 1 + objectCount(s) / 200; }

Section runBvh(const Settings& settings, Progress& progress) {
  Section section;
  const std::size_t n = objectCount(settings), r = rayCount(settings);
  const auto objects = fw::cases::randomScene(n, settings.seed);
  const auto rays = fw::cases::randomRays(r, settings.seed, objects);
  const oracle::embree::BvhCheckReport rep = oracle::embree::checkBvh(objects, rays);
  progress.step("bvh-check", bvhUnits(settings));
  section.note = std::to_string(n) + " random objects and " + std::to_string(r) + " rays, seed " +
                 std::to_string(settings.seed) +
                 (settings.quick ? " (--quick; the full report: 20000 and 100000)" : "");
  Card card;
  card.id = "bvh/pairs-and-rays";
  card.title = "BroadPhase pairs and closest hits against Embree + the exact oracle";
  card.status = rep.mismatches() == 0 ? Status::Pass : Status::Fail;
  card.badness = static_cast<double>(rep.mismatches());
  card.summary = std::to_string(rep.mismatches()) +
                 " mismatches outside the band: " + std::to_string(rep.pairsMissing) + " pairs missing, " +
                 std::to_string(rep.pairsExtra) + " extra, " + std::to_string(rep.rayMismatches) +
                 " ray answers differing";
  card.command = settings.testbed.string() + " bvh-check --objects " + std::to_string(n) + " --rays " +
                 std::to_string(r) + " --seed " + std::to_string(settings.seed);
  for (const std::string& e : rep.examples) card.facts.emplace_back("example", e);
  card.facts.emplace_back("our timings", "build " + number(rep.buildSeconds * 1e3) + " ms, self pairs " +
                                             number(rep.pairSeconds * 1e3) + " ms, rays " +
                                             number(rep.raySeconds * 1e3) + " ms");
  card.metrics = {{"objects", rep.objects},
                  {"rays", rep.rays},
                  {"our_pairs", rep.ourPairs},
                  {"true_pairs", rep.truePairs},
                  {"pairs_missing", rep.pairsMissing},
                  {"pairs_extra", rep.pairsExtra},
                  {"pairs_in_band", rep.pairsInBand},
                  {"ray_mismatches", rep.rayMismatches},
                  {"rays_in_band", rep.raysInBand}};
  section.cards.push_back(std::move(card));
  Table table{"Pairs and rays", {"what", "count"}, {}, "red: a mismatch outside the band"};
  table.rows = {row("our pairs", rep.ourPairs),
                row("true pairs (exact)", rep.truePairs),
                row("Embree candidates", rep.candidates),
                row("pairs missing (outside the band)", rep.pairsMissing, true),
                row("pairs extra (outside the band)", rep.pairsExtra, true),
                row("pair disagreements in band", rep.pairsInBand),
                row("true pairs Embree did not propose", rep.embreeMissed),
                row("rays hitting", rep.raysHit),
                row("ray answers differing (outside the band)", rep.rayMismatches, true),
                row("ray answers differing in band", rep.raysInBand)};
  section.tables.push_back(std::move(table));
  return section;
}

}  // namespace

SectionRunner bvhSection() { return {"bvh", "Broad phase: the BVH against Embree", &bvhUnits, &runBvh}; }

}  // namespace testbed::report
