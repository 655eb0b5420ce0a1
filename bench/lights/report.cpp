#include "report.hpp"

#include <cstdio>
#include <cstdlib>
#include <fstream>

#include "fw/base/error.hpp"

namespace bench::lights {

namespace fs = std::filesystem;

void writeMarkdown(const fs::path& file, const std::vector<Row>& rows, const std::vector<std::string>& modes,
                   const std::vector<std::string>& sweeps, const std::vector<Size>& sizes) {
  std::ofstream out(file);
  const auto find = [&](const std::string& mode, const std::string& sweep, Size size, std::uint32_t lights) -> const Row* {
    for (const Row& r : rows) {
      if (r.mode == mode && r.sweep == sweep && r.size == size && r.lights == lights) return &r;
    }
    return nullptr;
  };
  for (const std::string& sweep : sweeps) {
    for (const Size size : sizes) {
      std::vector<std::uint32_t> counts;
      std::string device;
      for (const Row& r : rows) {
        if (r.sweep == sweep && r.size == size) addOnce(counts, r.lights), device = r.device;
      }
      if (counts.empty()) continue;
      std::sort(counts.begin(), counts.end());
      out << "#### " << sweep << ", " << sizeName(size) << ", " << device << "\n";
      for (const bool nanoseconds : {false, true}) {
        out << (nanoseconds ? "\nns per light-pixel: per light reaching a pixel (lighting ms / (covered pixels × "
                              "lights/px)) / per pixel × light (lighting ms / (W × H × lights), = ms per light per megapixel):"
                            : "\nLighting ms (frame minus G-buffer pass; median), in parentheses ÷ kernel at the same point:")
            << "\n\n| lights | radius (m) | lights/px |";
        for (const std::string& mode : modes) out << ' ' << mode << " |";
        out << "\n| ---: | ---: | ---: |";
        for (std::size_t m = 0; m < modes.size(); ++m) out << " ---: |";
        out << '\n';
        for (const std::uint32_t n : counts) {
          const Row* any = nullptr;
          std::string cells;
          for (const std::string& mode : modes) {
            const Row* r = find(mode, sweep, size, n);
            if (r == nullptr) {
              cells += " |";
              continue;
            }
            any = r;
            const Row* k = kernelRow(rows, *r);
            if (nanoseconds) {
              cells += ' ' + (r->lightsPerPixel > 0.0 ? number(r->nsPerLightPixel(), 3) : std::string("–")) + " / " +
                       number(r->nsPerPixelLight(), 3);
            } else {
              cells += ' ' + number(r->shadingMs(), 4);
            }
            if (!nanoseconds && k != nullptr && k != r && k->shadingMs() > 0.0) cells += " (" + number(r->shadingMs() / k->shadingMs(), 3) + ")";
            cells += " |";
          }
          out << "| " << n << " | " << number(any->radius, 3) << " | " << number(any->lightsPerPixel, 3) << " |" << cells << '\n';
        }
      }
      out << '\n';
    }
  }
}

std::vector<fs::path> writePlots(const fs::path& dir, const std::vector<Row>& rows, const std::vector<std::string>& modes,
                                 const std::vector<std::string>& sweeps, const std::vector<Size>& sizes) {
  const bool haveGnuplot = std::system("command -v gnuplot >/dev/null 2>&1") == 0;
  std::vector<fs::path> pngs;
  for (const std::string& sweep : sweeps) {
    for (const Size size : sizes) {
      const std::string stem = "lights-" + sweep + "-" + sizeName(size);
      std::ofstream data(dir / (stem + ".dat"));
      std::string plot;
      int block = 0;
      std::string device;
      for (const std::string& mode : modes) {
        data << "# " << mode << "\n";
        for (const Row& r : rows) {
          if (r.mode != mode || r.sweep != sweep || !(r.size == size)) continue;
          data << r.lights << ' ' << number(r.shadingMs()) << ' ' << number(r.lightsPerPixel) << '\n';
          device = r.device;
        }
        data << "\n\n";
        plot += std::string(plot.empty() ? "plot " : ", \\\n     ") + "'" + stem + ".dat' index " +
                std::to_string(block++) + " using 1:2 with linespoints title '" + mode + "'";
      }
      data.close();
      std::ofstream gp(dir / (stem + ".gp"));
      gp << "set terminal pngcairo size 900,600 noenhanced\nset output '" << stem << ".png'\n"
         << "set title 'lighting cost, " << sweep << ", " << sizeName(size) << ", " << device << "'\n"
         << "set logscale xy\nset xlabel 'lights'\nset ylabel 'lighting ms (frame minus G-buffer pass), median'\n"
         << "set key top left\nset grid\n"
         << plot << '\n';
      gp.close();
      if (haveGnuplot) {
        const std::string command = "cd '" + dir.string() + "' && gnuplot '" + stem + ".gp'";
        if (std::system(command.c_str()) != 0) throw fw::Error("bench-lights: gnuplot failed on " + (dir / (stem + ".gp")).string());
        pngs.push_back(dir / (stem + ".png"));
      }
    }
  }
  if (!haveGnuplot) std::fprintf(stderr, "bench-lights: gnuplot not found: wrote the .gp scripts, no PNGs\n");
  return pngs;
}

}  // namespace bench::lights
