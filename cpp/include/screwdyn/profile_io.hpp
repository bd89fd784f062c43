// Plain-text profile and seal tables (format documented in docs/geometry.md):
//
//   # any comment line
//   screwdyn-profile 1          <- magic and version, first non-comment line
//   lobes 6
//   units m rad                 <- optional; "mm deg" converts on reading
//   # theta   radius   [seal_angle]
//   -0.3154   0.0301   0.0
//   ...
//
// Two columns (theta, radius) or three (theta, radius, male rotation angle at which the
// point is on the interlobe seal; "nan" or "none" where it never is) on every data line.
// Every error is an InvalidArgument "source:line: what is wrong".  The parser works on a
// string so that it can be fuzzed without files.
#pragma once

#include <string>
#include <vector>

#include "screwdyn/profile.hpp"

namespace screwdyn {

struct ProfileTable {
  Profile profile;
  std::vector<double> seal_angle;  // empty when the file has no third column
};

ProfileTable parse_profile_text(const std::string& text, const std::string& source = "<string>");
ProfileTable read_profile_file(const std::string& path);
std::string format_profile_text(const Profile& p, const std::vector<double>& seal_angle = {});
void write_profile_file(const std::string& path, const Profile& p,
                        const std::vector<double>& seal_angle = {});

}  // namespace screwdyn
