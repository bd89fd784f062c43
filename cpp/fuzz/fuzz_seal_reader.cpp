// libFuzzer target for the seal-data path: two profile tables with a seal_angle column (what
// screwdyn.load_seal_line reads) turned into a tabulated SealLine and its 3-D contact curve.
//
// Input layout: "<center_distance>\n<male table>\n%%\n<female table>".  Without the "%%"
// separator the same table is used for both rotors.  Documented rejections are
// screwdyn::InvalidArgument; a crash, a sanitizer report, a hang, a leak, another exception
// type or a non-finite contact point is a bug.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>

#include "screwdyn/errors.hpp"
#include "screwdyn/profile_io.hpp"
#include "screwdyn/rotor_pair.hpp"
#include "screwdyn/seal_line.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string in(reinterpret_cast<const char*>(data), size);
  const auto nl = in.find('\n');
  if (nl == std::string::npos || nl > 64) return 0;
  const std::string head = in.substr(0, nl);
  char* end = nullptr;
  const double a = std::strtod(head.c_str(), &end);
  if (end == head.c_str()) return 0;
  const std::string rest = in.substr(nl + 1);
  const auto sep = rest.find("\n%%\n");
  const std::string mtext = sep == std::string::npos ? rest : rest.substr(0, sep);
  const std::string ftext = sep == std::string::npos ? rest : rest.substr(sep + 4);
  try {
    const screwdyn::ProfileTable m = screwdyn::parse_profile_text(mtext, "male");
    const screwdyn::ProfileTable f = screwdyn::parse_profile_text(ftext, "female");
    if (m.seal_angle.empty() || f.seal_angle.empty()) return 0;
    const screwdyn::MeshGeometry g{m.profile.lobes(), f.profile.lobes(), a};
    const screwdyn::SealLine s(m.profile, f.profile, g, m.seal_angle, f.seal_angle);
    const double r = m.profile.max_radius();
    for (int side = 0; side < 2; ++side) {
      const auto c = s.curve(0.1, 10 * r, 1.0, side);
      for (Eigen::Index i = 0; i < c.size(); ++i)
        if (!std::isfinite(c.data()[i])) {
          std::fprintf(stderr, "fuzz_seal_reader: non-finite contact point\n");
          std::abort();
        }
    }
  } catch (const screwdyn::InvalidArgument&) {
    return 0;
  }
  return 0;
}
