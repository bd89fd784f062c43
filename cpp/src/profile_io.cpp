#include "screwdyn/profile_io.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "screwdyn/errors.hpp"
#include "screwdyn/types.hpp"

namespace screwdyn {

namespace {

[[noreturn]] void fail(const std::string& src, int line, const std::string& what) {
  throw InvalidArgument(src + ":" + std::to_string(line) + ": " + what);
}

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : s) {
    if (c == ' ' || c == '\t' || c == '\r' || c == ',') {
      if (!cur.empty()) out.push_back(cur), cur.clear();
    } else {
      cur.push_back(c);
    }
  }
  if (!cur.empty()) out.push_back(cur);
  return out;
}

bool parse_double(const std::string& tok, double* v, bool allow_nan) {
  if (allow_nan && (tok == "nan" || tok == "NaN" || tok == "none" || tok == "-")) {
    *v = std::nan("");
    return true;
  }
  if (tok.empty() || tok.size() > 64) return false;
  char* end = nullptr;
  errno = 0;
  const double x = std::strtod(tok.c_str(), &end);
  // ERANGE with a finite result is an underflow to a subnormal (or zero): the value is exact
  // enough and is what format_profile_text writes for such numbers, so accept it; an overflow
  // gives +-HUGE_VAL and fails the finiteness test.
  if (end != tok.c_str() + tok.size() || !std::isfinite(x)) return false;
  if (errno == ERANGE && std::abs(x) >= 1.0) return false;
  *v = x;
  return true;
}

std::string shorten(const std::string& s) {
  std::string t = s.substr(0, 40);
  for (char& c : t)
    if (static_cast<unsigned char>(c) < 32 || static_cast<unsigned char>(c) > 126) c = '?';
  return s.size() > 40 ? t + "..." : t;
}

}  // namespace

ProfileTable parse_profile_text(const std::string& text, const std::string& src) {
  std::istringstream in(text);
  std::string raw;
  int line = 0, lobes = -1, columns = 0, header_line = 0;
  bool magic = false;
  double len_scale = 1.0, ang_scale = 1.0;
  std::vector<double> th, r, seal;
  while (std::getline(in, raw)) {
    ++line;
    if (raw.size() > 4096) fail(src, line, "line longer than 4096 characters");
    const auto hash = raw.find('#');
    const std::string body = hash == std::string::npos ? raw : raw.substr(0, hash);
    const auto tok = split(body);
    if (tok.empty()) continue;
    if (!magic) {
      if (tok[0] != "screwdyn-profile")
        fail(src, line, "expected the header 'screwdyn-profile 1', got '" + shorten(tok[0]) + "'");
      if (tok.size() != 2 || tok[1] != "1")
        fail(src, line, "unsupported format version (expected 'screwdyn-profile 1')");
      magic = true;
      continue;
    }
    if (tok[0] == "lobes") {
      if (lobes != -1) fail(src, line, "'lobes' given twice");
      if (!th.empty()) fail(src, line, "'lobes' must come before the data lines");
      double v;
      if (tok.size() != 2 || !parse_double(tok[1], &v, false) || v != std::floor(v) || v < 1 ||
          v > 64)
        fail(src, line, "'lobes' needs one integer between 1 and 64");
      lobes = static_cast<int>(v);
      header_line = line;
      continue;
    }
    if (tok[0] == "units") {
      if (!th.empty()) fail(src, line, "'units' must come before the data lines");
      if (tok.size() != 3) fail(src, line, "'units' needs a length and an angle unit, e.g. 'units m rad'");
      if (tok[1] == "m") len_scale = 1.0;
      else if (tok[1] == "mm") len_scale = 1e-3;
      else fail(src, line, "unknown length unit '" + shorten(tok[1]) + "' (m or mm)");
      if (tok[2] == "rad") ang_scale = 1.0;
      else if (tok[2] == "deg") ang_scale = kPi / 180.0;
      else fail(src, line, "unknown angle unit '" + shorten(tok[2]) + "' (rad or deg)");
      continue;
    }
    if (tok.size() != 2 && tok.size() != 3)
      fail(src, line, "expected 2 or 3 numbers (theta radius [seal_angle]), got " +
                          std::to_string(tok.size()) + " fields");
    if (columns == 0) columns = static_cast<int>(tok.size());
    if (static_cast<int>(tok.size()) != columns)
      fail(src, line, "expected " + std::to_string(columns) +
                          " columns like the first data line, got " + std::to_string(tok.size()));
    double t, rr, s = 0.0;
    if (!parse_double(tok[0], &t, false)) fail(src, line, "theta is not a finite number: '" + shorten(tok[0]) + "'");
    if (!parse_double(tok[1], &rr, false)) fail(src, line, "radius is not a finite number: '" + shorten(tok[1]) + "'");
    if (columns == 3 && !parse_double(tok[2], &s, true))
      fail(src, line, "seal_angle is not a number or 'nan': '" + shorten(tok[2]) + "'");
    t *= ang_scale;
    rr *= len_scale;
    if (!(rr > 0)) fail(src, line, "radius must be positive, got " + detail::fmt(rr));
    if (!th.empty() && !(t > th.back()))
      fail(src, line, "theta must be strictly increasing, got " + detail::fmt(t) + " after " +
                          detail::fmt(th.back()));
    if (th.size() >= 2000000) fail(src, line, "more than 2000000 points");
    th.push_back(t);
    r.push_back(rr);
    if (columns == 3) seal.push_back(std::isfinite(s) ? s * ang_scale : s);
  }
  if (!magic) fail(src, line, "empty file: expected the header 'screwdyn-profile 1'");
  if (lobes < 0) fail(src, line, "missing 'lobes N' line");
  if (th.size() < 3) fail(src, line, "a profile needs at least 3 data lines, got " + std::to_string(th.size()));
  try {
    return ProfileTable{Profile(std::move(th), std::move(r), lobes), std::move(seal)};
  } catch (const InvalidArgument& e) {
    fail(src, header_line, e.what());
  }
}

ProfileTable read_profile_file(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw InvalidArgument("cannot open profile file '" + path + "'");
  std::ostringstream ss;
  ss << f.rdbuf();
  return parse_profile_text(ss.str(), path);
}

std::string format_profile_text(const Profile& p, const std::vector<double>& seal) {
  if (!seal.empty() && static_cast<int>(seal.size()) != p.size())
    throw InvalidArgument("seal_angle must have one value per profile point (" +
                          std::to_string(p.size()) + "), got " + std::to_string(seal.size()));
  std::ostringstream os;
  os.precision(17);
  os << "# screwdyn rotor profile: one lobe in polar coordinates, rotor frame\n";
  os << "screwdyn-profile 1\nlobes " << p.lobes() << "\nunits m rad\n";
  os << (seal.empty() ? "# theta radius\n" : "# theta radius seal_angle\n");
  for (int i = 0; i < p.size(); ++i) {
    os << p.theta()[i] << ' ' << p.radius()[i];
    if (!seal.empty()) {
      if (std::isfinite(seal[i])) os << ' ' << seal[i];
      else os << " nan";
    }
    os << '\n';
  }
  return os.str();
}

void write_profile_file(const std::string& path, const Profile& p,
                        const std::vector<double>& seal) {
  const std::string s = format_profile_text(p, seal);
  std::ofstream f(path, std::ios::binary);
  if (!f) throw InvalidArgument("cannot write profile file '" + path + "'");
  f << s;
  if (!f) throw InvalidArgument("failed writing profile file '" + path + "'");
}

}  // namespace screwdyn
