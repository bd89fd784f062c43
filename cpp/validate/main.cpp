// screwdyn_validate: the engine's validation report, without Python.
#include <cstdio>

#include "report.hpp"

int main() {
  Report r;
  std::printf("screwdyn engine validation report\n");
  validate_bearings(r);
  validate_dynamics(r);
  validate_geometry(r);
  std::printf("\n%d checks, %d passed, %d failed\n", r.checks, r.checks - r.failures,
              r.failures);
  return r.failures == 0 ? 0 : 1;
}
