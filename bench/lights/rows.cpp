#include "rows.hpp"

#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "fw/base/error.hpp"

namespace bench::lights {

namespace fs = std::filesystem;

std::string sizeName(Size s) { return std::to_string(s.width) + "x" + std::to_string(s.height); }

std::optional<double> Row::pass(const std::string& name) const {
  for (const auto& [pass, ms] : timing.passes) {
    if (pass == name) return ms;
  }
  return std::nullopt;
}

double Row::nsPerLightPixel() const {
  const double lightPixels = double(covered) * lightsPerPixel;
  return lightPixels > 0.0 ? shadingMs() * 1e6 / lightPixels : 0.0;
}

double Row::nsPerPixelLight() const { return shadingMs() * 1e6 / (double(size.width) * size.height * lights); }

std::optional<double> Row::vsFloor() const {
  if (!floorMs || *floorMs <= 0.0) return std::nullopt;
  return shadingMs() / *floorMs;
}

std::string number(double v, int digits) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*g", digits, v);
  return buffer;
}

const Row* kernelRow(const std::vector<Row>& rows, const Row& row) {
  for (const Row& k : rows) {
    if (k.mode == kKernel && k.sweep == row.sweep && k.size == row.size && k.lights == row.lights) {
      return &k;
    }
  }
  return nullptr;
}

bool samePoint(const Row& a, const Row& b) {
  return a.mode == b.mode && a.sweep == b.sweep && a.size == b.size && a.lights == b.lights;
}

void writeCsv(const fs::path& file, const std::vector<Row>& rows) {
  std::ofstream out(file);
  out << "device,mode,sweep,width,height,lights,radius,avg_lights_per_pixel,covered_pixels,frames,gbuffer_ms,"
         "lighting_ms,total_ms,shading_ms,ns_per_light_pixel,ns_per_pixel_light,vs_kernel,wall_ms,passes,floor_ms,"
         "vs_floor\n";
  for (const Row& r : rows) {
    const Row* k = kernelRow(rows, r);
    std::string passes;
    for (const auto& [name, ms] : r.timing.passes) passes += (passes.empty() ? "" : " ") + name + "=" + number(ms);
    const auto opt = [](std::optional<double> v) { return v ? number(*v) : std::string(); };
    out << '"' << r.device << "\"," << r.mode << ',' << r.sweep << ',' << r.size.width << ',' << r.size.height << ','
        << r.lights << ',' << number(r.radius) << ',' << number(r.lightsPerPixel) << ',' << r.covered << ','
        << r.timing.frames << ',' << opt(r.pass("gbuffer")) << ',' << opt(r.pass("lighting")) << ','
        << number(r.timing.totalMs) << ',' << number(r.shadingMs()) << ',' << number(r.nsPerLightPixel()) << ','
        << number(r.nsPerPixelLight()) << ','
        << (k != nullptr && k->shadingMs() > 0.0 ? number(r.shadingMs() / k->shadingMs(), 4) : std::string()) << ','
        << number(r.timing.wallMs) << ',' << passes << ',' << opt(r.floorMs) << ',' << opt(r.vsFloor()) << '\n';
  }
  if (!out) throw fw::Error("bench-lights: could not write " + file.string());
}

std::vector<Row> readCsv(const fs::path& file) {
  std::vector<Row> rows;
  std::ifstream in(file);
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (number == 1) continue;  // the header
    const auto bad = [&] {
      return fw::Error(file.string() + ":" + std::to_string(number) + ": not a bench-lights row");
    };
    Row r;
    const std::size_t close = line.find("\",", 1);
    if (line.empty() || line[0] != '"' || close == std::string::npos) throw bad();
    r.device = line.substr(1, close - 1);
    std::vector<std::string> f;
    std::size_t start = close + 2;
    for (std::size_t comma; (comma = line.find(',', start)) != std::string::npos; start = comma + 1) {
      f.push_back(line.substr(start, comma - start));
    }
    f.push_back(line.substr(start));
    if (f.size() != 18 && f.size() != 20) throw bad();  // 18: written before the floor columns
    try {
      r.mode = f[0];
      r.sweep = f[1];
      r.size = {static_cast<std::uint32_t>(std::stoul(f[2])), static_cast<std::uint32_t>(std::stoul(f[3]))};
      r.lights = static_cast<std::uint32_t>(std::stoul(f[4]));
      r.radius = std::stod(f[5]);
      r.lightsPerPixel = std::stod(f[6]);
      r.covered = std::stoul(f[7]);
      r.timing.frames = static_cast<std::uint32_t>(std::stoul(f[8]));
      r.timing.totalMs = std::stod(f[11]);
      r.timing.wallMs = std::stod(f[16]);
      if (f.size() == 20 && !f[18].empty()) r.floorMs = std::stod(f[18]);
      std::istringstream passes(f[17]);  // "name=ms name=ms ..."
      for (std::string pass; passes >> pass;) {
        const std::size_t eq = pass.find('=');
        if (eq == std::string::npos) throw bad();
        r.timing.passes.emplace_back(pass.substr(0, eq), std::stod(pass.substr(eq + 1)));
      }
    } catch (const std::logic_error&) {
      throw bad();
    }
    rows.push_back(std::move(r));
  }
  return rows;
}

void writeJson(const fs::path& file, const std::vector<Row>& rows, const nlohmann::json& settings) {
  nlohmann::json doc = {{"settings", settings}, {"rows", nlohmann::json::array()}};
  for (const Row& r : rows) {
    nlohmann::json passes = nlohmann::json::object();
    for (const auto& [name, ms] : r.timing.passes) passes[name] = ms;
    nlohmann::json row = {{"device", r.device},
                          {"mode", r.mode},
                          {"sweep", r.sweep},
                          {"width", r.size.width},
                          {"height", r.size.height},
                          {"lights", r.lights},
                          {"radius", r.radius},
                          {"avg_lights_per_pixel", r.lightsPerPixel},
                          {"covered_pixels", r.covered},
                          {"frames", r.timing.frames},
                          {"passes_ms", passes},
                          {"total_ms", r.timing.totalMs},
                          {"wall_ms", r.timing.wallMs},
                          {"shading_ms", r.shadingMs()},
                          {"ns_per_light_pixel", r.nsPerLightPixel()},
                          {"ns_per_pixel_light", r.nsPerPixelLight()}};
    if (const Row* k = kernelRow(rows, r); k != nullptr && k->shadingMs() > 0.0)
      row["vs_kernel"] = r.shadingMs() / k->shadingMs();
    if (r.kernelMaxError) row["kernel_max_error"] = *r.kernelMaxError;
    if (r.floorMs) row["floor_ms"] = *r.floorMs;
    if (r.tileCandidates) row["tile_candidates_per_pixel"] = *r.tileCandidates;
    if (r.clusterCandidates) row["cluster_candidates_per_pixel"] = *r.clusterCandidates;
    if (const std::optional<double> v = r.vsFloor()) row["vs_floor"] = *v;
    doc["rows"].push_back(row);
  }
  std::ofstream(file) << doc.dump(1) << '\n';
}

}  // namespace bench::lights
