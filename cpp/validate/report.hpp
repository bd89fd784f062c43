// A tiny validation report: each check prints our number, the oracle's and pass/fail.
#pragma once

#include <cmath>
#include <cstdio>
#include <string>

struct Report {
  int failures = 0;
  int checks = 0;
  void section(const std::string& title) { std::printf("\n== %s ==\n", title.c_str()); }
  // Passes when |ours - reference| <= rel_tol * |reference| (+ abs_tol).
  void check(const std::string& what, double ours, double reference, double rel_tol,
             const std::string& oracle, double abs_tol = 0.0) {
    ++checks;
    const bool ok = std::isfinite(ours) &&
                    std::abs(ours - reference) <= rel_tol * std::abs(reference) + abs_tol;
    if (!ok) ++failures;
    std::printf("  [%s] %-52s ours %-14.6g ref %-14.6g (%s)\n", ok ? "ok  " : "FAIL", what.c_str(),
                ours, reference, oracle.c_str());
  }
  // A number reported for information (e.g. against a paper value we do not claim to match).
  void info(const std::string& what, double ours, const std::string& note) {
    std::printf("  [info] %-52s ours %-14.6g (%s)\n", what.c_str(), ours, note.c_str());
  }
};

void validate_bearings(Report& r);
void validate_dynamics(Report& r);
void validate_geometry(Report& r);
