// `testbed report`'s small helpers: HTML escaping, base64, PNG data URIs (fw::scene::encodePng, stb),
// downscaling, running the built programs, the status names, the totals and the progress bar.
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "fw/base/error.hpp"
#include "fw/scene/png.hpp"
#include "report_model.hpp"

namespace testbed::report {

const char* statusName(Status status) {
  switch (status) {
    case Status::Pass: return "pass";
    case Status::Fail: return "fail";
    case Status::Skipped: return "skipped";
    case Status::Known: return "known";
  }
  return "fail";
}

Status parseStatus(const std::string& name) {
  for (const Status s : {Status::Pass, Status::Fail, Status::Skipped, Status::Known})
    if (name == statusName(s)) return s;
  throw fw::Error("unknown check status '" + name + "': expected pass, fail, skipped or known");
}

std::size_t Section::count(Status status) const {
  std::size_t n = 0;
  for (const Card& c : cards) n += c.status == status;
  return n;
}

Totals totals(const Report& report) {
  Totals t;
  for (const Section& s : report.sections) {
    t.pass += s.count(Status::Pass);
    t.fail += s.count(Status::Fail);
    t.skipped += s.count(Status::Skipped);
    t.known += s.count(Status::Known);
    t.errors += !s.error.empty();
  }
  return t;
}

std::string escapeHtml(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string base64(const std::vector<std::uint8_t>& bytes) {
  static constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const std::size_t left = bytes.size() - i;
    const std::uint32_t v = (std::uint32_t{bytes[i]} << 16) | (left > 1 ? std::uint32_t{bytes[i + 1]} << 8 : 0u) |
                            (left > 2 ? std::uint32_t{bytes[i + 2]} : 0u);
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += left > 1 ? kAlphabet[(v >> 6) & 63] : '=';
    out += left > 2 ? kAlphabet[v & 63] : '=';
  }
  return out;
}

fw::scene::Image8 downscale(const fw::scene::Image8& image, std::uint32_t factor) {
  if (factor <= 1) return image;
  fw::scene::Image8 out;
  out.width = std::max(1u, image.width / factor);
  out.height = std::max(1u, image.height / factor);
  out.rgba.resize(std::size_t{out.width} * out.height * 4);
  for (std::uint32_t y = 0; y < out.height; ++y) {
    for (std::uint32_t x = 0; x < out.width; ++x) {
      std::array<std::uint32_t, 4> sum{};
      std::uint32_t n = 0;
      for (std::uint32_t dy = 0; dy < factor && y * factor + dy < image.height; ++dy) {
        for (std::uint32_t dx = 0; dx < factor && x * factor + dx < image.width; ++dx, ++n) {
          const std::size_t at = (std::size_t{y * factor + dy} * image.width + x * factor + dx) * 4;
          for (int c = 0; c < 4; ++c) sum[c] += image.rgba[at + c];
        }
      }
      const std::size_t to = (std::size_t{y} * out.width + x) * 4;
      for (int c = 0; c < 4; ++c) out.rgba[to + c] = static_cast<std::uint8_t>((sum[c] + n / 2) / std::max(n, 1u));
    }
  }
  return out;
}

std::string pngDataUri(const fw::scene::Image8& image, std::uint32_t factor) {
  const fw::scene::Image8 small = downscale(image, factor);
  return "data:image/png;base64," +
         base64(fw::scene::encodePng(static_cast<int>(small.width), static_cast<int>(small.height), small.rgba));
}

std::string shellQuote(const std::string& text) {
  std::string out = "'";
  for (const char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

ProgramRun runProgram(const std::string& command) {
  ProgramRun run;
  /// Closes the pipe and keeps the child's wait status.
  struct Pipe {
    FILE* file;
    int status = -1;
    ~Pipe() {
      if (file != nullptr) pclose(file);
    }
    int close() {
      status = pclose(file);
      file = nullptr;
      return status;
    }
  } pipe{popen(command.c_str(), "r")};
  if (pipe.file == nullptr) return run;
  std::array<char, 4096> buffer{};
  std::size_t n = 0;
  while ((n = std::fread(buffer.data(), 1, buffer.size(), pipe.file)) > 0) run.output.append(buffer.data(), n);
  const int status = pipe.close();
  run.status = status >= 0 && WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return run;
}

std::vector<std::filesystem::path> jsonFilesIn(const std::filesystem::path& dir) {
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(dir))
    if (entry.is_regular_file() && entry.path().extension() == ".json") files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  return files;
}

std::string number(double value, int digits) {
  std::array<char, 64> text{};
  std::snprintf(text.data(), text.size(), "%.*g", digits, value);
  return text.data();
}

Progress::Progress(std::size_t total) : total_(std::max<std::size_t>(total, 1)), tty_(isatty(STDERR_FILENO) != 0) {}

double Progress::elapsed() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

double Progress::share() const { return std::min(1.0, static_cast<double>(done_) / static_cast<double>(total_)); }

void Progress::step(const std::string& what, std::size_t units) {
  done_ += units;
  const auto now = std::chrono::steady_clock::now();
  // On a terminal the bar redraws in place; in a log, a line every 5 s at most.
  if (!tty_ && now - last_ < std::chrono::seconds(5) && done_ < total_) return;
  last_ = now;
  constexpr int kWidth = 30;
  const double share = this->share();
  const int filled = static_cast<int>(share * kWidth + 0.5);
  const double left = done_ > 0 ? elapsed() * static_cast<double>(total_ - std::min(done_, total_)) / done_ : 0.0;
  std::string bar(static_cast<std::size_t>(filled), '#');
  bar.resize(kWidth, '.');
  std::fprintf(stderr, "%sreport [%s] %3d%% %zu/%zu, %.0f s, about %.0f s left: %-40.40s%s", tty_ ? "\r" : "",
               bar.c_str(), static_cast<int>(share * 100), done_, total_, elapsed(), left, what.c_str(),
               tty_ ? "" : "\n");
}

void Progress::finish() const {
  if (tty_) std::fputc('\n', stderr);
}

}  // namespace testbed::report
