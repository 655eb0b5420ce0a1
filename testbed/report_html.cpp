// index.html: one self-contained page (docs/report.md): inline style, images as data URIs, a strict
// Content-Security-Policy (no request leaves the file), complete without JavaScript; the script only
// adds the viewers. Order: verdict banner (counts per section), the failures, the baseline diff, the
// environment, then each section with its tables, plots and cards (failures first and open, then
// the rest worst first, passes folded into thumbnails).
#include <algorithm>
#include <string>
#include <vector>

#include "report_html.hpp"
#include "report_model.hpp"

namespace testbed::report {
namespace {

/// Up to this many passing checks of a section are shown unfolded.
constexpr std::size_t kOpenPasses = 12;

/// Writes the page; `passFactor` further downscales passing checks' images.
class PageWriter {
 public:
  PageWriter(const Report& report, UriCache& cache, std::uint32_t passFactor)
      : report_(report), cache_(cache), passFactor_(passFactor) {}

  std::string page() {
    head();
    banner();
    failures();
    baseline();
    environment();
    for (const Section& s : report_.sections) section(s);
    for (const std::string& title : report_.pending)
      out_ += "<section class=\"section pending\"><h2>" + escapeHtml(title) + "</h2><p>still running…</p></section>";
    out_ += "<footer>Made by <code>" + escapeHtml(report_.command) +
            "</code>. The data behind this page: <code>results.json</code> beside it.</footer>";
    out_ += std::string("<script>") + pageScript() + "</script></body></html>\n";
    return std::move(out_);
  }

 private:
  void head() {
    const Totals t = totals(report_);
    const std::string verdict = !report_.finished ? "RUNNING" : (t.fail || t.errors ? "FAIL" : "PASS");
    out_ +=
        "<!DOCTYPE html><html lang=\"en\"><head><meta charset=\"utf-8\">"
        "<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; img-src data:; style-src "
        "'unsafe-inline'; script-src 'unsafe-inline'\"><meta name=\"viewport\" content=\"width=device-width\">";
    if (!report_.finished) out_ += "<meta http-equiv=\"refresh\" content=\"5\">";
    out_ += "<title>testbed report: " + verdict + "</title><style>" + pageStyle() + "</style></head>";
    out_ += "<body data-verdict=\"" + verdict + "\" data-pass=\"" + std::to_string(t.pass) + "\" data-fail=\"" +
            std::to_string(t.fail) + "\" data-skipped=\"" + std::to_string(t.skipped) + "\" data-known=\"" +
            std::to_string(t.known) + "\">";
  }

  void banner() {
    const Totals t = totals(report_);
    const bool failed = t.fail || t.errors;
    const std::string tone = !report_.finished ? "running" : (failed ? "fail" : "pass");
    out_ += "<header class=\"banner " + tone + "\"><h1>";
    if (!report_.finished)
      out_ += "Running… ";
    else
      out_ += failed ? "FAIL: " + std::to_string(t.fail) + " of " + std::to_string(t.pass + t.fail) + " checks failed"
                     : "PASS: all " + std::to_string(t.pass) + " checks passed";
    if (t.errors) out_ += ", " + std::to_string(t.errors) + " sections could not run";
    out_ += "</h1><p class=\"sub\">" + std::string(report_.quick ? "quick report" : "full report") + " · " +
            escapeHtml(report_.environment.device) + " · " + number(report_.seconds, 3) + " s · commit " +
            escapeHtml(report_.environment.commit) + (report_.environment.dirty ? " (dirty)" : "") + "</p>";
    if (!report_.finished) {
      const std::size_t done = report_.sections.size(), all = done + report_.pending.size();
      out_ += "<div class=\"progress\"><div style=\"width:" + std::to_string(all ? 100 * done / all : 0) +
              "%\"></div></div><p class=\"sub\">" + std::to_string(done) + " of " + std::to_string(all) +
              " sections done; this page reloads itself every 5 s</p>";
    }
    out_ +=
        "<table class=\"counts\"><tr><th>section</th><th>pass</th><th>fail</th><th>known</th><th>skipped</th>"
        "<th>time</th></tr>";
    for (const Section& s : report_.sections) {
      const std::size_t fail = s.count(Status::Fail);
      out_ += "<tr><td><a href=\"#sec-" + s.id + "\">" + escapeHtml(s.title) + "</a></td><td>" +
              std::to_string(s.count(Status::Pass)) + "</td><td class=\"" + (fail ? "bad" : "") + "\">" +
              std::to_string(fail) + "</td><td>" + std::to_string(s.count(Status::Known)) + "</td><td>" +
              std::to_string(s.count(Status::Skipped)) + "</td><td>" + number(s.seconds, 3) + " s</td></tr>";
    }
    out_ +=
        "</table></header><nav><span>Zoom <select id=\"zoom\"><option>1</option><option>2</option><option>4"
        "</option><option>8</option></select>×</span></nav>";
  }

  void failures() {
    std::string items;
    for (const Section& s : report_.sections) {
      if (!s.error.empty())
        items += "<li><b>" + escapeHtml(s.title) + "</b> could not run: " + escapeHtml(s.error) + "</li>";
      for (const Card& c : s.cards)
        if (c.status == Status::Fail)
          items +=
              "<li><a href=\"#" + anchor(c.id) + "\">" + escapeHtml(c.id) + "</a>: " + escapeHtml(c.summary) + "</li>";
    }
    if (!items.empty())
      out_ += "<section id=\"failures\" class=\"failures\"><h2>Failures</h2><ul>" + items + "</ul></section>";
  }

  void baseline() {
    if (!report_.baseline) return;
    const BaselineDiff& b = *report_.baseline;
    out_ += "<section id=\"baseline\" class=\"section\"><h2>Against " + escapeHtml(b.file) + "</h2>";
    const auto list = [&](const char* title, const std::vector<std::string>& ids, const char* cls) {
      out_ += "<h3 class=\"" + std::string(cls) + "\">" + title + " (" + std::to_string(ids.size()) +
              ")</h3><ul data-diff=\"" + cls + "\">";
      for (const std::string& id : ids) out_ += "<li>" + escapeHtml(id) + "</li>";
      out_ += "</ul>";
    };
    list("Regressions", b.regressions, "regressions");
    list("Fixes", b.fixes, "fixes");
    list("New checks", b.added, "new");
    list("Removed checks", b.removed, "removed");
    out_ += "</section>";
  }

  void environment() {
    const Environment& e = report_.environment;
    out_ += "<section id=\"environment\" class=\"section\"><h2>Environment</h2><table class=\"facts\">";
    const std::vector<std::pair<std::string, std::string>> rows = {
        {"device", e.device},
        {"driver", e.driver},
        {"CPU", e.cpu + ", " + std::to_string(e.cores) + " cores, load " + number(e.loadAverage, 3) + " at the start"},
        {"host", e.host},
        {"commit", e.commit + (e.dirty ? " (the tree had uncommitted changes)" : " (clean)")},
        {"build type", e.buildType},
        {"started", e.started},
        {"duration", number(report_.seconds, 4) + " s"}};
    for (const auto& [k, v] : rows) out_ += "<tr><th>" + escapeHtml(k) + "</th><td>" + escapeHtml(v) + "</td></tr>";
    out_ += "</table></section>";
  }

  void table(const Table& t) {
    out_ += "<table class=\"data\"><caption>" + escapeHtml(t.title) + "</caption><tr>";
    for (const std::string& h : t.header) out_ += "<th>" + escapeHtml(h) + "</th>";
    out_ += "</tr>";
    for (const auto& row : t.rows) {
      out_ += "<tr>";
      for (const Cell& c : row)
        out_ += "<td" + (c.tone.empty() ? "" : " class=\"" + c.tone + "\"") +
                (c.title.empty() ? "" : " title=\"" + escapeHtml(c.title) + "\"") + ">" + escapeHtml(c.text) + "</td>";
      out_ += "</tr>";
    }
    out_ += "</table>";
    if (!t.note.empty()) out_ += "<p class=\"note\">" + escapeHtml(t.note) + "</p>";
  }

  void section(const Section& s) {
    out_ += "<section id=\"sec-" + s.id + "\" class=\"section\" data-section=\"" + s.id + "\"><h2>" +
            escapeHtml(s.title) + " <small>" + std::to_string(s.count(Status::Pass)) + " pass, " +
            std::to_string(s.count(Status::Fail)) + " fail · " + number(s.seconds, 3) + " s</small></h2>";
    if (!s.note.empty()) out_ += "<p class=\"note\">" + escapeHtml(s.note) + "</p>";
    if (!s.error.empty()) out_ += "<p class=\"error\">Could not run: " + escapeHtml(s.error) + "</p>";
    for (const Table& t : s.tables) table(t);
    for (const Plot& p : s.plots) out_ += "<figure class=\"plotbox\">" + plotSvg(p) + "</figure>";
    std::vector<const Card*> cards;
    for (const Card& c : s.cards) cards.push_back(&c);
    // Failures first, then known, then the rest; worst first within each.
    const auto rank = [](const Card* c) {
      return c->status == Status::Fail ? 0 : c->status == Status::Known ? 1 : c->status == Status::Skipped ? 2 : 3;
    };
    std::stable_sort(cards.begin(), cards.end(), [&](const Card* a, const Card* b) {
      return rank(a) != rank(b) ? rank(a) < rank(b) : a->badness > b->badness;
    });
    // Failures, known failures and skipped checks as full-width cards; passes as a grid of tiles.
    out_ += "<div class=\"cards\">";
    for (const Card* c : cards)
      if (c->status != Status::Pass) card(*c);
    out_ += "</div>";
    const std::size_t passes = s.count(Status::Pass);
    if (passes > 0) {
      // Many passes fold into one group (open it for the thumbnails); a few stay in view.
      out_ += "<details class=\"passes\"" + std::string(passes <= kOpenPasses ? " open" : "") + "><summary>" +
              std::to_string(passes) + " passing checks</summary><div class=\"tiles\">";
      for (const Card* c : cards)
        if (c->status == Status::Pass) card(*c);
      out_ += "</div></details>";
    }
    out_ += "</section>";
  }

  static std::string anchor(const std::string& id) {
    std::string a = "check-" + id;
    std::replace_if(
        a.begin(), a.end(), [](char ch) { return !std::isalnum(static_cast<unsigned char>(ch)) && ch != '-'; }, '_');
    return a;
  }

  /// The data URI of `image` for card `id` and role `role`, stored downscaled by `factor`.
  const std::string& uri(const std::string& id, const std::string& role, const fw::scene::Image8& image,
                         std::uint32_t factor) {
    std::string& slot = cache_[id + "|" + role + "|" + std::to_string(factor)];
    if (slot.empty()) slot = pngDataUri(image, factor);
    return slot;
  }

  void figure(const Card& c, const std::string& role, const std::string& caption, const fw::scene::Image8& image,
              std::uint32_t factor, std::uint32_t shownWidth) {
    out_ += "<figure data-role=\"" + role + "\"><img alt=\"" + escapeHtml(caption) + "\" width=\"" +
            std::to_string(shownWidth) + "\" src=\"" + uri(c.id, role, image, factor) + "\"><figcaption>" +
            escapeHtml(caption) + "</figcaption></figure>";
  }

  void images(const Card& c, const ImageSet& set) {
    const std::uint32_t factor = c.status == Status::Pass ? passFactor_ : 1;
    const std::uint32_t scale = set.scale * factor, fullWidth = set.result.width * set.scale;
    out_ += "<div class=\"viewer\" data-steps=\"" + std::to_string(set.steps) + "\" data-clear=\"" +
            std::to_string(set.clear.r) + "," + std::to_string(set.clear.g) + "," + std::to_string(set.clear.b) +
            "\" data-scale=\"" + std::to_string(scale) + "\" data-width=\"" + std::to_string(fullWidth) + "\">";
    figure(c, "reference", "CPU reference", set.reference, factor, fullWidth);
    figure(c, "result", "Vulkan", set.result, factor, fullWidth);
    figure(c, "heat", "heat map", set.heat, factor, fullWidth);
    if (scale == 1) {
      if (set.alternative) figure(c, "alternative", "reference, snapped interpolation", *set.alternative, 1, fullWidth);
      if (!set.coverage.rgba.empty()) figure(c, "coverage", "reference coverage", set.coverage, 1, fullWidth);
    }
    out_ +=
        "</div><p class=\"heatscale\"><span class=\"swatch\" style=\"background:#000\"></span>equal "
        "<span class=\"swatch\" style=\"background:#00006e\"></span>1–" +
        std::to_string(set.steps) +
        " steps (within) <span class=\"ramp\"></span>3 → 32+ steps <span class=\"swatch\" "
        "style=\"background:#f0f\"></span>covered in one image only" +
        (scale > 1 ? " · stored downscaled ×" + std::to_string(scale) + " (a passing check: the size budget)" : "") +
        "</p>";
  }

  void card(const Card& c) {
    const std::string status = statusName(c.status);
    out_ += "<details class=\"card " + status + "\" id=\"" + anchor(c.id) + "\" data-check=\"" + escapeHtml(c.id) +
            "\" data-status=\"" + status + "\"" + (c.status == Status::Fail ? " open" : "") + "><summary title=\"" +
            escapeHtml(c.summary) + "\">";
    if (c.status != Status::Fail && (c.images || c.picture))
      out_ += "<img class=\"thumb\" alt=\"\" src=\"" +
              uri(c.id, "thumb", c.images ? c.images->result : *c.picture, std::max(2u, passFactor_ * 2)) + "\">";
    out_ += "<span class=\"badge " + status + "\">" + status + "</span> <b>" + escapeHtml(c.title) +
            "</b> <span class=\"line\">" + escapeHtml(c.summary) + "</span></summary><div class=\"body\">";
    if (!c.command.empty()) out_ += "<pre class=\"cmd\">" + escapeHtml(c.command) + "</pre>";
    if (!c.facts.empty()) {
      out_ += "<table class=\"facts\">";
      for (const auto& [k, v] : c.facts)
        out_ += "<tr><th>" + escapeHtml(k) + "</th><td><code>" + escapeHtml(v) + "</code></td></tr>";
      out_ += "</table>";
    }
    if (c.images) images(c, *c.images);
    if (!c.svg.empty()) out_ += "<div class=\"wireframe\">" + c.svg + "</div>";
    if (c.picture) {
      out_ += "<figure class=\"shot\"><img alt=\"" + escapeHtml(c.pictureCaption) + "\" src=\"" +
              uri(c.id, "picture", *c.picture, 1) + "\"><figcaption>" + escapeHtml(c.pictureCaption) +
              "</figcaption></figure>";
    }
    out_ += "</div></details>";
  }

  const Report& report_;
  UriCache& cache_;
  std::uint32_t passFactor_;
  std::string out_;
};

}  // namespace

std::string renderPage(const Report& report, std::size_t budget, UriCache& cache) {
  std::string page;
  for (std::uint32_t factor = 1; factor <= 16; factor *= 2) {
    page = PageWriter(report, cache, factor).page();
    if (page.size() <= budget) break;
  }
  return page;
}

}  // namespace testbed::report
