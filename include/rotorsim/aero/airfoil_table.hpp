// Static aerofoil table: cl, cd, cm (quarter chord) over alpha in [-pi, pi] and Mach rows, with
// bilinear lookup, alpha periodic and Mach held at the end rows. Built at set-up; lookups allocate nothing.
#pragma once

#include "rotorsim/aero/table_grid.hpp"

#include <string>
#include <vector>

namespace rotorsim::aero {

struct StaticCoefficients {
  double cl;
  double cd;
  double cm;  // about the quarter chord, positive nose up
};

class AirfoilTable {
 public:
  // alpha_rad must run strictly increasing from -pi to pi; mach_rows strictly increasing (>= 2);
  // values row-major by Mach: index = j * alpha_rad.size() + i. Throws std::invalid_argument (the
  // file readers turn bad files into located InputErrors before this).
  AirfoilTable(std::string name, std::vector<double> alpha_rad, std::vector<double> mach_rows,
               std::vector<double> cl, std::vector<double> cd, std::vector<double> cm);

  // Analytic thin flat plate in potential flow with Prandtl-Glauert scaling, for tests:
  // cl = 2 pi sin(alpha) / beta, cd = cd0 (friction only), cm = 0, beta = sqrt(1 - M^2).
  static AirfoilTable flat_plate(double cd0, std::vector<double> mach_rows, double alpha_step_rad);

  StaticCoefficients lookup(double alpha_rad, double mach) const noexcept;

  const std::string& name() const { return name_; }
  const std::vector<double>& alpha_rad() const { return alpha_.nodes(); }
  const AlphaGrid& alpha_grid() const { return alpha_; }
  const std::vector<double>& mach_rows() const { return mach_; }
  // Node values (row j of Mach, column i of alpha).
  StaticCoefficients node(std::size_t j, std::size_t i) const {
    const std::size_t k = j * alpha_.nodes().size() + i;
    return {cl_[k], cd_[k], cm_[k]};
  }

 private:
  std::string name_;
  AlphaGrid alpha_;
  std::vector<double> mach_, cl_, cd_, cm_;
};

}  // namespace rotorsim::aero
