// Prints the C++ interference colours as CSV so tests/colour/test_colour_tools.py can compare the
// numpy pipeline of tools/interference_colour.py with them.
// Usage: colour_dump START_NM STOP_NM STEP_NM [exposure=E] [clipping=colorpy|clamp] [n_film=N]
//        [n_out=N] [incidence_angle=DEG]
#include <cstdio>
#include <cstdlib>
#include <string>

#include "core/error.hpp"
#include "io/interference_colour.hpp"

int main(int argc, char** argv) {
  try {
    if (argc < 4) tfsph::fail("usage: colour_dump START_NM STOP_NM STEP_NM [key=value ...]");
    const double start = std::stod(argv[1]), stop = std::stod(argv[2]), step = std::stod(argv[3]);
    if (!(step > 0)) tfsph::fail("colour_dump: STEP_NM must be positive");
    tfsph::ColourSettings s;
    for (int i = 4; i < argc; ++i) {
      const std::string arg = argv[i];
      const auto eq = arg.find('=');
      if (eq == std::string::npos) tfsph::fail("colour_dump: expected key=value, got '" + arg + "'");
      const std::string key = arg.substr(0, eq), value = arg.substr(eq + 1);
      if (key == "exposure") s.exposure = std::stod(value);
      else if (key == "clipping") s.clip = tfsph::parse_clip_mode(value);
      else if (key == "n_film") s.n_film = std::stod(value);
      else if (key == "n_out") s.n_out = std::stod(value);
      else if (key == "incidence_angle") s.incidence_deg = std::stod(value);
      else tfsph::fail("colour_dump: unknown key '" + key + "'");
    }
    tfsph::validate_colour_settings(s);
    std::printf("thickness_nm,r,g,b,X,Y,Z\n");
    for (long k = 0;; ++k) {
      const double d = start + static_cast<double>(k) * step;
      if (d > stop) break;
      const auto rgb = tfsph::film_colour_rgb(d, s);
      const auto xyz = tfsph::film_reflectance_xyz(d, s);
      std::printf("%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", d, rgb[0], rgb[1], rgb[2], xyz.X, xyz.Y, xyz.Z);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
  return 0;
}
